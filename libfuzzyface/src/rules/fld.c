/* FLD, fuzzylite's data format: rows of input values in, rows of inputs and outputs out. Reading
 * follows fuzzylite's FldExporter (comments, a header on the first line, blank lines kept) but is
 * strict where fuzzylite is lax: every row must hold exactly one finite number per input.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"
#include "base/number.h"
#include "base/text.h"
#include "fuzzyface/number.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Room for one number in a row: the exact form takes at most 24 bytes, fixed decimals of a huge
 * value up to 400 (rules_format_fixed's bound). */
#define FLD_NUMBER_ROOM 400
#define FLD_MEMO 16         /* slots of the row's memo: a power of two */
#define FLD_BATCH 65536     /* rows are written in batches of about this many bytes */

/* Rows being written: a batch of them, written by one fwrite when it exceeds FLD_BATCH bytes (one
 * stream lock and, past stdio's buffer, one system call a batch), and a memo of the exact forms
 * the current row holds: a magnitude met again in the same row (outputs that copy an input's
 * intensity, with or without a sign) is copied, not formatted again. The same double always has
 * the same text, and -x's text is "-" then x's (fface_number_format), so the row is unchanged. */
typedef struct fld_row {
    FILE *out;
    char *text;
    size_t len;                   /* bytes of the batch */
    uint64_t row;                 /* the current row's number: slots of other rows are stale */
    uint64_t slot_row[FLD_MEMO];
    double mag[FLD_MEMO];
    size_t off[FLD_MEMO], n[FLD_MEMO];   /* the unsigned text of mag within text */
} fld_row;

/* Append x's exact form to r; look it up in the row's memo when lookup is set (the outputs: the
 * inputs, met first, are only stored, as they seldom repeat one another). The tests of a lookup
 * and the sign are combined without branches: which slot holds what, and the sign, are data. */
static void put_exact(fld_row *r, double x, int lookup)
{
    char *dst = r->text + r->len;
    double a = fabs(x);
    if (!(a > 0 && a <= DBL_MAX)) {   /* 0, nan, inf: nothing to save */
        r->len += (size_t)fface_number_format(x, 0, dst, FLD_NUMBER_ROOM);
        return;
    }
    uint64_t b;
    memcpy(&b, &a, sizeof b);
    size_t k = (size_t)((b ^ (b >> 17) ^ (b >> 35)) & (FLD_MEMO - 1));
    size_t sign = x < 0;
    if (lookup & (r->slot_row[k] == r->row) & (r->mag[k] == a)) {
        *dst = '-';   /* written over when there is no sign */
        /* a fixed 32 bytes (an exact form takes at most 24; the batch has FLD_NUMBER_ROOM free and
         * the text's buffer as much after it): moves inlined, not a call; memmove, as the copy may
         * overlap its source (the value just before) */
        memmove(dst + sign, r->text + r->off[k], 32);
        r->len += sign + r->n[k];
        return;
    }
    size_t len = (size_t)base_number_exact(x, dst);   /* a finite x other than 0 */
    r->slot_row[k] = r->row;
    r->mag[k] = a;
    r->off[k] = r->len + sign;
    r->n[k] = len - sign;
    r->len += len;
}

/* Write the batch. */
static void flush_rows(fld_row *r)
{
    if (r->len)
        fwrite(r->text, 1, r->len, r->out);
    r->len = 0;
}

/* Append x and a separator to r (FLD_NUMBER_ROOM + 1 bytes free); lookup: put_exact's. */
static void put_value(fld_row *r, double x, int decimals, char sep, int lookup)
{
    if (decimals < 0) {
        put_exact(r, x, lookup);
    } else {
        rules_format_fixed(x, decimals, r->text + r->len, FLD_NUMBER_ROOM);
        size_t len = strlen(r->text + r->len);
        r->len += len < FLD_NUMBER_ROOM ? len : FLD_NUMBER_ROOM - 1;
    }
    r->text[r->len++] = sep;
}

static void write_header(const fface_engine *e, FILE *out)
{
    for (size_t i = 0; i < e->ninputs; i++)
        fprintf(out, "%s%s", i ? " " : "", e->inputs[i].name);
    for (size_t j = 0; j < e->noutputs; j++)
        fprintf(out, "%s%s", e->ninputs + j ? " " : "", e->outputs[j].name);
    fputc('\n', out);
}

/* Read the numbers of one row into values (n of them). Returns -1 when a token is not a number
 * (*bad_col set), else the count found (which may differ from n; at most n are stored). */
static long read_row(const char *line, double *values, size_t n, long *bad_col)
{
    long count = 0;
    const char *s = line;
    while (*s) {
        if (isspace((unsigned char)*s)) {
            s++;
            continue;
        }
        char *end;
        errno = 0;
        double v = base_strtod(s, &end);   /* strtod's double, faster on plain decimals */
        if (end == s || (*end && !isspace((unsigned char)*end)) || errno == ERANGE) {
            *bad_col = (long)(s - line) + 1;
            return -1;
        }
        if ((size_t)count < n)
            values[count] = v;
        count++;
        s = end;
    }
    return count;
}

/* Evaluate one row and write it through r. */
static int eval_row(const fface_engine *e, const double *values, double *outputs, int decimals, fld_row *r,
                    fface_engine_workspace *ws, fface_error *err)
{
    int rc = fface_engine_eval(e, values, outputs, ws, err);
    if (rc)
        return rc;
    size_t total = e->ninputs + e->noutputs, start = r->len;
    r->row++;
    for (size_t i = 0; i < e->ninputs; i++)
        put_value(r, values[i], decimals, i + 1 < total ? ' ' : '\n', 0);
    for (size_t j = 0; j < e->noutputs; j++)
        put_value(r, outputs[j], decimals, e->ninputs + j + 1 < total ? ' ' : '\n', 1);
    if (r->len == start)
        r->text[r->len++] = '\n';
    if (r->len > FLD_BATCH)
        flush_rows(r);
    return FFACE_OK;
}

static int process_line(const fface_engine *e, char *line, size_t len, long lineno, const char *name,
                        double *values, double *outputs, int decimals, fld_row *row, fface_engine_workspace *ws,
                        size_t *rows, fface_error *err)
{
    while (len > 0 && isspace((unsigned char)line[len - 1]))
        line[--len] = '\0';
    char *s = line;
    while (isspace((unsigned char)*s))
        s++;
    if (*s == '#')
        return FFACE_OK;
    if (*s == '\0') {
        row->text[row->len++] = '\n';   /* a blank line is kept; the batch has room for a row */
        if (row->len > FLD_BATCH)
            flush_rows(row);
        return FFACE_OK;
    }
    long bad_col = 0;
    long count = read_row(s, values, e->ninputs, &bad_col);
    if (count < 0 && lineno == 1)
        return FFACE_OK; /* a header, as fuzzylite detects it */
    if (count < 0)
        return fface_error_set(err, FFACE_EPARSE, name, lineno, bad_col + (long)(s - line), "expected a number");
    if ((size_t)count != e->ninputs)
        return fface_error_set(err, FFACE_EPARSE, name, lineno, 1, "expected %zu values (one per input), found %ld",
                               e->ninputs, count);
    for (size_t i = 0; i < e->ninputs; i++)
        if (isnan(values[i]) || isinf(values[i]))
            return fface_error_set(err, FFACE_EINVAL, name, lineno, 1, "value %zu ('%s') is not a finite number",
                                   i + 1, e->inputs[i].name);
    int rc = eval_row(e, values, outputs, decimals, row, ws, err);
    if (rc && err && err->line == 0) {
        err->line = lineno;
        snprintf(err->file, sizeof err->file, "%s", name);
    }
    if (!rc)
        (*rows)++;
    return rc;
}

int fface_engine_eval_fld(const fface_engine *e, FILE *in, const char *in_name, FILE *out, int decimals,
                          fface_engine_workspace *ws, size_t *rows, fface_error *err)
{
    fface_error_clear(err);
    const char *name = in_name ? in_name : "<fld>";
    size_t count = 0;
    if (rows)
        *rows = 0;
    if (!e || !in || !out || !ws)
        return fface_error_set(err, FFACE_EINVAL, name, 0, 0, "engine, input, output and workspace are needed");
    double *values = calloc(e->ninputs + e->noutputs + 1, sizeof *values);
    fld_row row;
    memset(&row, 0, sizeof row);
    row.out = out;
    row.text = malloc(FLD_BATCH + (e->ninputs + e->noutputs) * (FLD_NUMBER_ROOM + 1) + 1);
    if (!values || !row.text) {
        free(values);
        free(row.text);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    write_header(e, out);
    /* A bounded reader: an endless line (or /dev/zero) is an error, not a buffer growing without
     * end (issue #16: 370 MB/s until the machine ran out). */
    base_linereader lr;
    base_lr_init(&lr, in, name);
    int rc = FFACE_OK, got;
    while (!rc && (got = base_lr_next(&lr, err)) == 1)
        rc = process_line(e, lr.buf, lr.len, lr.line, name, values, values + e->ninputs, decimals, &row, ws, &count,
                          err);
    if (!rc && got != 0)   /* an error code of the reader (never 1: that is "a line") */
        rc = got;
    flush_rows(&row);   /* the rows before an error too, as they were written before batching */
    if (!rc && ferror(out))
        rc = fface_error_set(err, FFACE_EIO, name, 0, 0, "write error");
    base_lr_free(&lr);
    free(row.text);
    free(values);
    if (rows)
        *rows = count;
    return rc;
}
