/* Text input and output shared by the readers and writers of the core and its consumers (.fap, CSV,
 * tables): a bounded line reader that refuses binary data, tokenizing, strict number parsing and
 * exact number printing. Never installed. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_BASE_TEXT_H
#define FFACE_BASE_TEXT_H

#include <stdio.h>
#include <stddef.h>
#include "fuzzyface/error.h"

/* Longest line accepted. A 68-FAP values line is under 1 KiB; the bound keeps a hostile input
 * (a file without newlines, /dev/zero) from growing the buffer without end. */
#define BASE_LINE_MAX 65536

typedef struct base_linereader {
    FILE *fp;
    const char *label;  /* file name for messages */
    char *buf;          /* current line, NUL-terminated, without its line break */
    size_t len;
    long line;          /* number of the current line, 1-based; 0 before the first */
    int newline;        /* 1 when the current line ended with '\n' (0: cut by end of file) */
    size_t used;        /* bytes of buf the last read may have left a NUL in */
} base_linereader;

/* Prepare lr on fp; the buffer is allocated on the first read. */
void base_lr_init(base_linereader *lr, FILE *fp, const char *label);
void base_lr_free(base_linereader *lr);

/* Read the next line (a trailing '\r' is dropped). Returns 1 for a line, 0 at end of file, or an
 * error code: FFACE_EPARSE for binary data (NUL or control bytes) or an over-long line, FFACE_EIO
 * on a read error, FFACE_ENOMEM. */
int base_lr_next(base_linereader *lr, fface_error *err);

/* One whitespace-separated token of a line: start offset and length. */
typedef struct base_token {
    size_t at, len;
} base_token;

/* Split s into tokens (space, tab, CR, VT, FF separate them). Stores at most max of them in tok
 * and returns how many there are in all (which may exceed max). */
size_t base_tokenize(const char *s, base_token *tok, size_t max);

/* Strict parsing of a token of length len. _number accepts an optional sign, digits with an
 * optional decimal point and an optional exponent, and nothing else (no hex, inf, nan, spaces);
 * the value must be finite. _integer accepts an optional sign and digits, within long range.
 * Both return 1 on success, 0 otherwise. */
int base_parse_number(const char *s, size_t len, double *out);
int base_parse_integer(const char *s, size_t len, long *out);


#endif
