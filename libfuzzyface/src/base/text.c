/* Text input helpers of the fap module: a bounded line reader that rejects binary data, a
 * tokenizer that remembers columns, and strict number parsing (the formatter of fuzzyface/number.h is base/number.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "base/text.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void base_lr_init(base_linereader *lr, FILE *fp, const char *label)
{
    memset(lr, 0, sizeof *lr);
    lr->fp = fp;
    lr->label = label;
}

void base_lr_free(base_linereader *lr)
{
    free(lr->buf);
    lr->buf = NULL;
}

/* Text files hold printable bytes, tabs, and line breaks; bytes >= 0x80 are allowed so that names
 * in UTF-8 or Latin-1 pass. Anything else means the file is not text. */
static int is_binary_byte(int c)
{
    return (c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') || c == 0x7f;
}

/* The index of the first binary byte of s[0..n), or n. */
static size_t first_binary(const char *s, size_t n)
{
    unsigned char bad = 0;   /* a byte: the loop vectorizes without widening */
    for (size_t i = 0; i < n; i++)   /* no branch a byte: lines are text, almost always */
        bad |= (unsigned char)((unsigned char)s[i] < 0x20) | (unsigned char)((unsigned char)s[i] == 0x7f);
    if (!bad)
        return n;
    for (size_t i = 0; i < n; i++)
        if (is_binary_byte((unsigned char)s[i]))
            return i;
    return n;
}

/* The buffer: a longest line, its '\n' and the NUL fgets adds. */
#define LR_SIZE (BASE_LINE_MAX + 2)

/* base_lr_next with the stream locked by the caller. Lines come through fgets (a memchr in stdio's
 * buffer, not a call a byte). What fgets read ends at the last NUL of the buffer, as the buffer holds
 * no other: it is filled with 1s when allocated, and the bytes of the line before (or the caller's
 * NULs in them) are set to 1 again before each read. strlen finds it at once when the line ends in
 * '\n' (a NUL byte in the line would stop strlen before); else (end of file, an over-long line, a
 * NUL byte) the buffer is searched from its end. */
static int next_line_locked(base_linereader *lr, fface_error *err)
{
    if (!lr->buf) {
        lr->buf = malloc(LR_SIZE);
        if (!lr->buf)
            return fface_error_set(err, FFACE_ENOMEM, lr->label, 0, 0, "out of memory");
        lr->used = LR_SIZE;
    }
    memset(lr->buf, 1, lr->used);
    lr->used = 0;
    lr->newline = 0;
    char *b = lr->buf;
    if (!fgets(b, LR_SIZE, lr->fp)) {
        lr->used = LR_SIZE;   /* after a read error the buffer is indeterminate */
        if (ferror(lr->fp))
            return fface_error_set(err, FFACE_EIO, lr->label, lr->line + 1, 0, "read error");
        return 0;
    }
    size_t k = strlen(b);
    if (k == 0 || b[k - 1] != '\n') {
        k = LR_SIZE - 1;
        while (b[k] != '\0')
            k--;
    }
    lr->used = k + 1;
    size_t n = k;
    if (n > 0 && b[n - 1] == '\n') {
        lr->newline = 1;
        n--;
    }
    size_t bad = first_binary(b, n);
    if (bad < n)
        return fface_error_set(err, FFACE_EPARSE, lr->label, lr->line + 1, (long)bad + 1,
                               "binary data (byte 0x%02x): not a text file", (unsigned)(unsigned char)b[bad]);
    if (n > BASE_LINE_MAX)
        return fface_error_set(err, FFACE_EPARSE, lr->label, lr->line + 1, 0, "line longer than %d bytes",
                               BASE_LINE_MAX);
    if (ferror(lr->fp))
        return fface_error_set(err, FFACE_EIO, lr->label, lr->line + 1, 0, "read error");
    if (n > 0 && b[n - 1] == '\r')
        n--;
    b[n] = '\0';
    lr->len = n;
    lr->line++;
    return 1;
}

int base_lr_next(base_linereader *lr, fface_error *err)
{
    flockfile(lr->fp);
    int rc = next_line_locked(lr, err);
    funlockfile(lr->fp);
    return rc;
}

static int is_sep(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

size_t base_tokenize(const char *s, base_token *tok, size_t max)
{
    size_t n = 0, i = 0;
    for (;;) {
        while (s[i] && is_sep(s[i]))
            i++;
        if (!s[i])
            return n;
        size_t start = i;
        while (s[i] && !is_sep(s[i]))
            i++;
        if (n < max) {
            tok[n].at = start;
            tok[n].len = i - start;
        }
        n++;
    }
}

/* Copy a token into a NUL-terminated buffer for strtod/strtol; 0 if it does not fit (no number
 * needs 64 characters). */
static int copy_token(const char *s, size_t len, char *buf, size_t n)
{
    if (len == 0 || len >= n)
        return 0;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return 1;
}

static size_t skip_digits(const char *s, size_t i, size_t len)
{
    while (i < len && isdigit((unsigned char)s[i]))
        i++;
    return i;
}

/* Check the decimal grammar first: strtod alone would accept hex, inf, nan and leading blanks. */
static int is_decimal(const char *s, size_t len)
{
    size_t i = 0;
    if (i < len && (s[i] == '+' || s[i] == '-'))
        i++;
    size_t int_start = i;
    i = skip_digits(s, i, len);
    size_t ndigits = i - int_start;
    if (i < len && s[i] == '.') {
        size_t frac_start = ++i;
        i = skip_digits(s, i, len);
        ndigits += i - frac_start;
    }
    if (ndigits == 0)
        return 0;
    if (i < len && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < len && (s[i] == '+' || s[i] == '-'))
            i++;
        size_t exp_start = i;
        i = skip_digits(s, i, len);
        if (i == exp_start)
            return 0;
    }
    return i == len;
}

int base_parse_number(const char *s, size_t len, double *out)
{
    char buf[64];
    if (!is_decimal(s, len) || !copy_token(s, len, buf, sizeof buf))
        return 0;
    double v = strtod(buf, NULL);
    if (!isfinite(v))
        return 0;
    *out = v;
    return 1;
}

int base_parse_integer(const char *s, size_t len, long *out)
{
    char buf[64];
    size_t i = (len > 0 && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    if (i == len || skip_digits(s, i, len) != len || !copy_token(s, len, buf, sizeof buf))
        return 0;
    errno = 0;
    long v = strtol(buf, NULL, 10);
    if (errno == ERANGE)
        return 0;
    *out = v;
    return 1;
}
