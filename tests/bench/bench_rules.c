/* Benchmark of the rule engine: evaluations per second on the rows of an FLD file, timed the way
 * `fuzzylite benchmark` times itself (RUNS passes over all rows, each timed).
 *   bench_rules ENGINE.fll INPUTS.fld RUNS [EXPECTED.fld]
 * prints "engine rows runs fastest_ns_per_pass evals_per_second" on one line (the fastest pass is
 * the one least disturbed by other processes; the script takes fuzzylite's fastest too); with EXPECTED.fld it
 * also writes the rows with our outputs (%.17g), which tests/bench/bench_rules.sh hands to
 * `fuzzylite benchmark` so that fuzzylite checks, in the same run, that its outputs are ours.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fuzzyface/rules.h"

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Read rows of ni numbers (lines that do not parse are skipped, as a header). */
static double *read_rows(const char *path, size_t ni, size_t *nrows)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        return NULL;
    size_t cap = 1024, n = 0;
    double *rows = malloc(cap * ni * sizeof *rows);
    char line[65536];
    while (rows && fgets(line, sizeof line, fp)) {
        char *s = line, *end;
        if (n == cap) {
            double *bigger = realloc(rows, (cap *= 2) * ni * sizeof *rows);
            if (!bigger) {
                free(rows);
                rows = NULL;
                break;
            }
            rows = bigger;
        }
        size_t k = 0;
        for (; k < ni; k++, s = end) {
            rows[n * ni + k] = strtod(s, &end);
            if (end == s)
                break;
        }
        if (k == ni)
            n++;
    }
    fclose(fp);
    *nrows = n;
    return rows;
}

static void write_expected(const char *path, const fface_engine *e, const double *rows, size_t n)
{
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e);
    FILE *fp = fopen(path, "w");
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double *out = calloc(no + 1, sizeof *out);
    if (!fp || !ws || !out)
        exit(1);
    for (size_t i = 0; i < ni + no; i++)
        fprintf(fp, "%s%s", i ? " " : "", i < ni ? fface_engine_input_name(e, i) : fface_engine_output_name(e, i - ni));
    fputc('\n', fp);
    for (size_t r = 0; r < n; r++) {
        fface_engine_eval(e, rows + r * ni, out, ws, NULL);
        for (size_t i = 0; i < ni + no; i++)
            fprintf(fp, "%s%.17g", i ? " " : "", i < ni ? rows[r * ni + i] : out[i - ni]);
        fputc('\n', fp);
    }
    free(out);
    fface_engine_workspace_free(ws);
    fclose(fp);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: bench_rules ENGINE.fll INPUTS.fld RUNS [EXPECTED.fld]\n");
        return 2;
    }
    fface_engine *e = NULL;
    fface_error err;
    if (fface_engine_load(argv[1], &e, &err)) {
        char buf[1200];
        fprintf(stderr, "%s\n", fface_error_format(&err, buf, sizeof buf));
        return 1;
    }
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e), n = 0;
    int runs = atoi(argv[3]);
    double *rows = read_rows(argv[2], ni, &n);
    double *out = calloc(no + 1, sizeof *out), *t = calloc((size_t)runs + 1, sizeof *t);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    if (!rows || !n || !out || !t || !ws || runs < 1) {
        fprintf(stderr, "%s: no rows, or out of memory\n", argv[2]);
        return 1;
    }
    if (argc > 4)
        write_expected(argv[4], e, rows, n);
    volatile double sink = 0;
    for (int k = 0; k < runs; k++) {
        fface_engine_workspace_reset(ws);
        double t0 = now_ns();
        for (size_t r = 0; r < n; r++) {
            fface_engine_eval(e, rows + r * ni, out, ws, NULL);
            sink += out[0];
        }
        t[k] = now_ns() - t0;
    }
    qsort(t, (size_t)runs, sizeof *t, cmp);
    double fastest = t[0];
    printf("%s %zu %d %.0f %.0f\n", fface_engine_name(e), n, runs, fastest, n / (fastest * 1e-9));
    (void)sink;
    free(rows);
    free(out);
    free(t);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return 0;
}
