/* Helper of tests/oracle/rules.sh, which checks the rule engine against fuzzylite 6.0:
 *   rules_oracle inputs ENGINE.fll N SEED OUT.fld   N random input rows (GSL mt19937, seeded)
 *   rules_oracle eval ENGINE.fll IN.fld OUT.fld      our outputs, written as fuzzylite writes them
 *                                                    with -decimals 17
 *   rules_oracle compare OURS.fld THEIRS.fld TOL     same rows? prints rows, values, identical
 *                                                    texts and the largest absolute difference;
 *                                                    exit 1 when a difference exceeds TOL
 * Inputs are uniform over each input's range, but one value in ten lies on a grid of 21 points over
 * the range, where term vertices usually are (so the tolerant comparisons there are exercised), and
 * one in twenty copies another input's value (so ties between rules occur, as Highest and Lowest
 * activation must break them the way fuzzylite does).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/rules.h"

static int usage(void)
{
    fprintf(stderr, "usage: rules_oracle inputs ENGINE.fll N SEED OUT.fld | eval ENGINE.fll IN.fld OUT.fld |"
                    " compare OURS.fld THEIRS.fld TOL\n");
    return 2;
}

static fface_engine *load(const char *path)
{
    fface_engine *e = NULL;
    fface_error err;
    if (fface_engine_load(path, &e, &err)) {
        char buf[1200];
        fprintf(stderr, "%s\n", fface_error_format(&err, buf, sizeof buf));
        return NULL;
    }
    return e;
}

/* A value of input i: mostly uniform in its range (or [-10, 10] when it has none). */
static double draw(const fface_engine *e, size_t i, gsl_rng *rng, const double *row)
{
    double lo, hi;
    fface_engine_range(e, false, i, &lo, &hi);
    if (!isfinite(lo) || !isfinite(hi)) {
        lo = -10;
        hi = 10;
    }
    double u = gsl_rng_uniform(rng);
    if (u < 0.05 && i > 0)
        return row[gsl_rng_uniform_int(rng, i)];
    if (u < 0.15) {
        return lo + (hi - lo) * (double)gsl_rng_uniform_int(rng, 21) / 20.0;
    }
    return lo + (hi - lo) * gsl_rng_uniform(rng);
}

static int make_inputs(const char *path, long n, unsigned long seed, const char *out_path)
{
    fface_engine *e = load(path);
    if (!e)
        return 1;
    FILE *out = fopen(out_path, "w");
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    size_t ni = fface_engine_input_count(e);
    double *row = calloc(ni + 1, sizeof *row);
    if (!out || !rng || !row) {
        fprintf(stderr, "%s: cannot write\n", out_path);
        return 1;
    }
    gsl_rng_set(rng, seed);
    for (long r = 0; r < n; r++) {
        for (size_t i = 0; i < ni; i++) {
            row[i] = draw(e, i, rng, row);
            fprintf(out, "%s%.17g", i ? " " : "", row[i]);
        }
        fputc('\n', out);
    }
    free(row);
    gsl_rng_free(rng);
    fface_engine_free(e);
    return fclose(out) ? 1 : 0;
}

static int eval(const char *path, const char *in_path, const char *out_path)
{
    fface_engine *e = load(path);
    if (!e)
        return 1;
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    FILE *in = fopen(in_path, "r"), *out = fopen(out_path, "w");
    if (!ws || !in || !out) {
        fprintf(stderr, "cannot open %s or %s\n", in_path, out_path);
        return 1;
    }
    fface_error err;
    int rc = fface_engine_eval_fld(e, in, in_path, out, 17, ws, NULL, &err);
    if (rc) {
        char buf[1200];
        fprintf(stderr, "%s\n", fface_error_format(&err, buf, sizeof buf));
    }
    fclose(in);
    rc |= fclose(out);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return rc ? 1 : 0;
}

/* Next whitespace-separated word of *s, or NULL. */
static char *word(char **s)
{
    while (**s == ' ' || **s == '\t' || **s == '\n' || **s == '\r')
        (*s)++;
    if (!**s)
        return NULL;
    char *w = *s;
    while (**s && **s != ' ' && **s != '\t' && **s != '\n' && **s != '\r')
        (*s)++;
    if (**s)
        *(*s)++ = '\0';
    return w;
}

static int compare(const char *a_path, const char *b_path, double tol)
{
    FILE *a = fopen(a_path, "r"), *b = fopen(b_path, "r");
    if (!a || !b) {
        fprintf(stderr, "cannot open %s or %s\n", a_path, b_path);
        return 1;
    }
    char *la = NULL, *lb = NULL;
    size_t ca = 0, cb = 0;
    long rows = 0, values = 0, identical = 0, line = 0, worst_line = 0;
    double worst = 0;
    int status = 0;
    for (;;) {
        ssize_t ga = getline(&la, &ca, a), gb = getline(&lb, &cb, b);
        if (ga < 0 || gb < 0) {
            if (ga >= 0 || gb >= 0) {
                fprintf(stderr, "row counts differ after line %ld\n", line);
                status = 1;
            }
            break;
        }
        if (++line == 1)
            continue; /* header */
        rows++;
        char *pa = la, *pb = lb, *wa, *wb;
        while ((wa = word(&pa)), (wb = word(&pb)), wa || wb) {
            if (!wa || !wb) {
                fprintf(stderr, "line %ld: column counts differ\n", line);
                status = 1;
                break;
            }
            values++;
            identical += strcmp(wa, wb) == 0;
            double x = strtod(wa, NULL), y = strtod(wb, NULL);
            double d = (isnan(x) && isnan(y)) ? 0 : fabs(x - y);
            if (isnan(d) || d > worst) {
                worst = isnan(d) ? INFINITY : d;
                worst_line = line;
            }
        }
    }
    free(la);
    free(lb);
    fclose(a);
    fclose(b);
    printf("rows %ld values %ld identical %ld max_abs_diff %.3g", rows, values, identical, worst);
    if (worst > 0)
        printf(" (line %ld)", worst_line);
    printf("\n");
    return status || worst > tol ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc == 6 && strcmp(argv[1], "inputs") == 0)
        return make_inputs(argv[2], strtol(argv[3], NULL, 10), strtoul(argv[4], NULL, 10), argv[5]);
    if (argc == 5 && strcmp(argv[1], "eval") == 0)
        return eval(argv[2], argv[3], argv[4]);
    if (argc == 5 && strcmp(argv[1], "compare") == 0)
        return compare(argv[2], argv[3], strtod(argv[4], NULL));
    return usage();
}
