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

/* base_lr_next with the stream locked by the caller: one lock a line, not one a byte. */
static int next_line_locked(base_linereader *lr, fface_error *err)
{
    if (!lr->buf) {
        lr->buf = malloc(BASE_LINE_MAX + 1);
        if (!lr->buf)
            return fface_error_set(err, FFACE_ENOMEM, lr->label, 0, 0, "out of memory");
    }
    size_t len = 0;
    int c;
    lr->newline = 0;
    while ((c = getc_unlocked(lr->fp)) != EOF) {
        if (c == '\n') {
            lr->newline = 1;
            break;
        }
        if (is_binary_byte(c))
            return fface_error_set(err, FFACE_EPARSE, lr->label, lr->line + 1, (long)len + 1,
                                   "binary data (byte 0x%02x): not a text file", (unsigned)c);
        if (len == BASE_LINE_MAX)
            return fface_error_set(err, FFACE_EPARSE, lr->label, lr->line + 1, 0,
                                   "line longer than %d bytes", BASE_LINE_MAX);
        lr->buf[len++] = (char)c;
    }
    if (ferror(lr->fp))
        return fface_error_set(err, FFACE_EIO, lr->label, lr->line + 1, 0, "read error");
    if (c == EOF && len == 0)
        return 0;
    if (len > 0 && lr->buf[len - 1] == '\r')
        len--;
    lr->buf[len] = '\0';
    lr->len = len;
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
