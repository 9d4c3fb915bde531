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
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Room for one number in a row: the exact form takes at most 24 bytes, fixed decimals of a huge
 * value up to 400 (rules_format_fixed's bound). */
#define FLD_NUMBER_ROOM 400

/* Append x and a separator to row (at least FLD_NUMBER_ROOM + 1 bytes free); returns the bytes added. */
static size_t put_value(char *row, double x, int decimals, char sep)
{
    size_t len;
    if (decimals < 0)
        len = (size_t)fface_number_format(x, 0, row, FLD_NUMBER_ROOM);
    else {
        rules_format_fixed(x, decimals, row, FLD_NUMBER_ROOM);
        len = strlen(row);
    }
    if (len > FLD_NUMBER_ROOM - 1)
        len = FLD_NUMBER_ROOM - 1;
    row[len++] = sep;
    return len;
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

/* Evaluate one row and write it through row (one write a row: one stream lock, no per-number calls). */
static int eval_row(const fface_engine *e, const double *values, double *outputs, FILE *out, int decimals,
                    char *row, fface_engine_workspace *ws, fface_error *err)
{
    int rc = fface_engine_eval(e, values, outputs, ws, err);
    if (rc)
        return rc;
    size_t len = 0, total = e->ninputs + e->noutputs;
    for (size_t i = 0; i < e->ninputs; i++)
        len += put_value(row + len, values[i], decimals, i + 1 < total ? ' ' : '\n');
    for (size_t j = 0; j < e->noutputs; j++)
        len += put_value(row + len, outputs[j], decimals, e->ninputs + j + 1 < total ? ' ' : '\n');
    if (len == 0)
        row[len++] = '\n';
    fwrite(row, 1, len, out);
    return FFACE_OK;
}

static int process_line(const fface_engine *e, char *line, long lineno, const char *name, double *values,
                        double *outputs, FILE *out, int decimals, char *row, fface_engine_workspace *ws,
                        size_t *rows, fface_error *err)
{
    size_t len = strlen(line);
    while (len > 0 && isspace((unsigned char)line[len - 1]))
        line[--len] = '\0';
    char *s = line;
    while (isspace((unsigned char)*s))
        s++;
    if (*s == '#')
        return FFACE_OK;
    if (*s == '\0') {
        fputc('\n', out);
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
    int rc = eval_row(e, values, outputs, out, decimals, row, ws, err);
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
    char *row = malloc((e->ninputs + e->noutputs) * FLD_NUMBER_ROOM + 1);
    if (!values || !row) {
        free(values);
        free(row);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    write_header(e, out);
    /* A bounded reader: an endless line (or /dev/zero) is an error, not a buffer growing without
     * end (issue #16: 370 MB/s until the machine ran out). */
    base_linereader lr;
    base_lr_init(&lr, in, name);
    int rc = FFACE_OK, got;
    while (!rc && (got = base_lr_next(&lr, err)) == 1)
        rc = process_line(e, lr.buf, lr.line, name, values, values + e->ninputs, out, decimals, row, ws, &count,
                          err);
    if (!rc && got != 0)   /* an error code of the reader (never 1: that is "a line") */
        rc = got;
    if (!rc && ferror(out))
        rc = fface_error_set(err, FFACE_EIO, name, 0, 0, "write error");
    base_lr_free(&lr);
    free(row);
    free(values);
    if (rows)
        *rows = count;
    return rc;
}
