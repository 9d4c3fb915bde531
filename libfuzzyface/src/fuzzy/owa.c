/* OWA aggregation (Yager 1988): weights given or generated (mean, max, min, RIM quantifier r^alpha,
 * O'Hagan's maximum-entropy weights of a given orness), orness and dispersion, plain and weighted
 * (Torra's WOWA) aggregation into a caller-allocated workspace.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/fuzzy.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sort.h>

#include "base/base.h"

/* Explicit weights must sum to 1 within this. */
#define FFACE_OWA_SUM_TOL 1e-9

struct fface_owa_workspace {
    size_t nmax;
    double *values;       /* nmax: the values, sorted */
    double *importance;   /* nmax: their importances, permuted along */
    double *weights;      /* nmax: the cached weights */
    gsl_root_fsolver *solver;
    /* The weights in `weights` are those of (kind, param, n), so repeated calls skip recomputing them. */
    int cached;
    fface_owa_kind kind;
    double param;
    size_t n;
};

/* ---- Orness and dispersion ---- */

double fface_owa_orness(const double *w, size_t n)
{
    if (n == 1)
        return 0.5;
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += (double)(n - 1 - i) * w[i];
    return s / (double)(n - 1);
}

double fface_owa_dispersion(const double *w, size_t n)
{
    double h = 0;
    for (size_t i = 0; i < n; i++)
        if (w[i] > 0)
            h -= w[i] * log(w[i]);
    return h;
}

/* ---- Maximum-entropy weights ----
 * Maximising -sum w ln w under sum w = 1 and orness(w) = theta gives (Lagrange) w_i proportional to
 * exp(s (n-i)/(n-1)): a geometric sequence whose orness grows monotonically with s from 0 to 1. So
 * s is the root of one monotone equation, bracketed and solved with Brent's method. */

struct maxent_problem {
    size_t n;
    double theta;
};

/* Weights for the parameter s, computed with the largest exponent factored out (no overflow). */
static void maxent_fill(size_t n, double s, double *w)
{
    double top = s > 0 ? s : 0, sum = 0;
    for (size_t i = 0; i < n; i++) {
        double r = (double)(n - 1 - i) / (double)(n - 1);
        w[i] = exp(s * r - top);
        sum += w[i];
    }
    for (size_t i = 0; i < n; i++)
        w[i] /= sum;
}

static double maxent_residual(double s, void *params)
{
    const struct maxent_problem *pb = params;
    double top = s > 0 ? s : 0, num = 0, den = 0;
    for (size_t i = 0; i < pb->n; i++) {
        double r = (double)(pb->n - 1 - i) / (double)(pb->n - 1);
        double e = exp(s * r - top);
        num += r * e;
        den += e;
    }
    return num / den - pb->theta;
}

static int maxent_solve(gsl_root_fsolver *solver, size_t n, double theta, double *w, fface_error *err)
{
    if (n == 0 || !(theta >= 0 && theta <= 1))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "orness must be in [0, 1] and n >= 1 (got %.17g, n = %zu)", theta, n);
    memset(w, 0, n * sizeof *w);
    if (n == 1) {
        w[0] = 1;
        return FFACE_OK;
    }
    if (theta == 0 || theta == 1) {   /* the limits s -> -inf, +inf: min and max */
        w[theta == 1 ? 0 : n - 1] = 1;
        return FFACE_OK;
    }
    struct maxent_problem pb = {n, theta};
    gsl_function f = {maxent_residual, &pb};
    /* Expand a bracket around 0 (the mean, orness 1/2) until the residual changes sign. */
    double lo = -1, hi = 1;
    while (maxent_residual(lo, &pb) > 0 && lo > -1e4)
        lo *= 2;
    while (maxent_residual(hi, &pb) < 0 && hi < 1e4)
        hi *= 2;
    /* Checked here rather than by gsl_root_fsolver_set, which would call GSL's error handler. */
    if (maxent_residual(lo, &pb) > 0 || maxent_residual(hi, &pb) < 0 ||
        gsl_root_fsolver_set(solver, &f, lo, hi) != GSL_SUCCESS)
        return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "orness %.17g cannot be bracketed", theta);
    int status = GSL_CONTINUE;
    for (int iter = 0; iter < 200 && status == GSL_CONTINUE; iter++) {
        gsl_root_fsolver_iterate(solver);
        lo = gsl_root_fsolver_x_lower(solver);
        hi = gsl_root_fsolver_x_upper(solver);
        status = gsl_root_test_interval(lo, hi, 0, 1e-15);
        if (fabs(maxent_residual(gsl_root_fsolver_root(solver), &pb)) < 1e-14)
            status = GSL_SUCCESS;
    }
    maxent_fill(n, gsl_root_fsolver_root(solver), w);
    return FFACE_OK;
}

int fface_owa_maxent_weights(size_t n, double orness, double *w, fface_error *err)
{
    gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!solver)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    int status = maxent_solve(solver, n, orness, w, err);
    gsl_root_fsolver_free(solver);
    return status;
}

/* ---- Weights ---- */

static int fill_weights(const fface_owa *owa, size_t n, double *w, gsl_root_fsolver *solver,
                        fface_error *err)
{
    if (n == 0)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "OWA of no values");
    switch (owa->kind) {
    case FFACE_OWA_MEAN:
        for (size_t i = 0; i < n; i++)
            w[i] = 1.0 / (double)n;
        return FFACE_OK;
    case FFACE_OWA_MAX:
    case FFACE_OWA_MIN:
        memset(w, 0, n * sizeof *w);
        w[owa->kind == FFACE_OWA_MAX ? 0 : n - 1] = 1;
        return FFACE_OK;
    case FFACE_OWA_QUANTIFIER: {
        if (!(owa->param > 0) || !isfinite(owa->param))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                                   "quantifier exponent must be finite and > 0, got %.17g", owa->param);
        double prev = 0;
        for (size_t i = 1; i <= n; i++) {
            double q = i == n ? 1.0 : pow((double)i / (double)n, owa->param);
            w[i - 1] = q - prev;
            prev = q;
        }
        return FFACE_OK;
    }
    case FFACE_OWA_ORNESS:
        if (solver)
            return maxent_solve(solver, n, owa->param, w, err);
        return fface_owa_maxent_weights(n, owa->param, w, err);
    case FFACE_OWA_WEIGHTS:
        if (owa->nweights != n)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "%zu explicit weights for %zu values",
                                   owa->nweights, n);
        memcpy(w, owa->weights, n * sizeof *w);
        return FFACE_OK;
    }
    return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "unknown OWA kind %d", (int)owa->kind);
}

int fface_owa_weights(const fface_owa *owa, size_t n, double *w, fface_error *err)
{
    return fill_weights(owa, n, w, NULL, err);
}

/* ---- Specs ---- */

static int prefix_is(const char *s, const char *word, size_t *len)
{
    size_t k = 0;
    for (; word[k]; k++)
        if (tolower((unsigned char)s[k]) != word[k])
            return 0;
    *len = k;
    return 1;
}

/* A strict decimal number at s, ending at one of the characters of `stops`. */
static int spec_number(const char *s, const char *stops, double *v, const char **end)
{
    char *e;
    if (!*s || isspace((unsigned char)*s) || strchr(stops, *s))
        return 0;
    errno = 0;
    *v = strtod(s, &e);
    if (e == s || !strchr(stops, *e) || errno == ERANGE || !isfinite(*v))
        return 0;
    /* strtod also reads hex, inf and nan: insist on decimal digits. */
    for (const char *c = s; c < e; c++)
        if (!strchr("0123456789+-.eE", *c))
            return 0;
    *end = e;
    return 1;
}

static int parse_weights(const char *spec, const char *s, fface_owa *owa, fface_error *err)
{
    double sum = 0;
    owa->nweights = 0;
    for (;;) {
        long col = (long)(s - spec) + 1;
        double v;
        const char *e;
        if (owa->nweights == FFACE_OWA_MAX_WEIGHTS)
            return fface_error_set(err, FFACE_EINVAL, NULL, 1, col, "more than %d weights",
                                   FFACE_OWA_MAX_WEIGHTS);
        if (!spec_number(s, ",", &v, &e))
            return fface_error_set(err, FFACE_EPARSE, NULL, 1, col, "expected a weight (a number)");
        if (v < 0)
            return fface_error_set(err, FFACE_EINVAL, NULL, 1, col, "weight %.17g is negative", v);
        owa->weights[owa->nweights++] = v;
        sum += v;
        if (*e == '\0')
            break;
        s = e + 1;
    }
    if (fabs(sum - 1) > FFACE_OWA_SUM_TOL)
        return fface_error_set(err, FFACE_EINVAL, NULL, 1, (long)(s - spec) + 1,
                               "weights sum to %.17g, not 1", sum);
    return FFACE_OK;
}

int fface_owa_parse(const char *spec, fface_owa *owa, fface_error *err)
{
    fface_owa o;
    memset(&o, 0, sizeof o);
    size_t len;
    const char *s = spec ? spec : "";
    double v;
    const char *end;
    int status = FFACE_OK;
    if (strlen(s) == 4 && prefix_is(s, "mean", &len)) {
        o.kind = FFACE_OWA_MEAN;
    } else if (strlen(s) == 3 && prefix_is(s, "max", &len)) {
        o.kind = FFACE_OWA_MAX;
    } else if (strlen(s) == 3 && prefix_is(s, "min", &len)) {
        o.kind = FFACE_OWA_MIN;
    } else if (prefix_is(s, "quantifier:", &len)) {
        o.kind = FFACE_OWA_QUANTIFIER;
        if (!spec_number(s + len, "", &v, &end))
            return fface_error_set(err, FFACE_EPARSE, NULL, 1, (long)len + 1, "expected the exponent ALPHA");
        if (!(v > 0))
            return fface_error_set(err, FFACE_EINVAL, NULL, 1, (long)len + 1,
                                   "quantifier exponent must be > 0, got %.17g", v);
        o.param = v;
    } else if (prefix_is(s, "orness:", &len)) {
        o.kind = FFACE_OWA_ORNESS;
        if (!spec_number(s + len, "", &v, &end))
            return fface_error_set(err, FFACE_EPARSE, NULL, 1, (long)len + 1, "expected the orness X");
        if (!(v >= 0 && v <= 1))
            return fface_error_set(err, FFACE_EINVAL, NULL, 1, (long)len + 1,
                                   "orness must be in [0, 1], got %.17g", v);
        o.param = v;
    } else if (prefix_is(s, "weights:", &len)) {
        o.kind = FFACE_OWA_WEIGHTS;
        status = parse_weights(s, s + len, &o, err);
    } else {
        return fface_error_set(err, FFACE_EPARSE, NULL, 1, 1,
                               "unknown OWA '%.40s' (expected mean, max, min, quantifier:ALPHA, "
                               "orness:X or weights:w1,w2,...)", s);
    }
    if (status == FFACE_OK)
        *owa = o;
    return status;
}

int fface_owa_format(const fface_owa *owa, char *buf, size_t n)
{
    size_t used = 0;
    int k;
    switch (owa->kind) {
    case FFACE_OWA_MEAN: k = snprintf(buf, n, "mean"); break;
    case FFACE_OWA_MAX: k = snprintf(buf, n, "max"); break;
    case FFACE_OWA_MIN: k = snprintf(buf, n, "min"); break;
    case FFACE_OWA_QUANTIFIER: k = snprintf(buf, n, "quantifier:%.17g", owa->param); break;
    case FFACE_OWA_ORNESS: k = snprintf(buf, n, "orness:%.17g", owa->param); break;
    default:
        k = snprintf(buf, n, "weights:");
        for (size_t i = 0; i < owa->nweights && k >= 0; i++) {
            used += (size_t)k;
            k = snprintf(used < n ? buf + used : NULL, used < n ? n - used : 0, "%s%.17g", i ? "," : "",
                         owa->weights[i]);
        }
        break;
    }
    used += (size_t)k;
    return used < n ? FFACE_OK : FFACE_ERANGE;
}

/* ---- Workspace and aggregation ---- */

fface_owa_workspace *fface_owa_workspace_alloc(size_t nmax)
{
    if (nmax == 0 || nmax > SIZE_MAX / (3 * sizeof(double)))
        return NULL;
    fface_owa_workspace *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->nmax = nmax;
    ws->values = malloc(3 * nmax * sizeof(double));
    ws->solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!ws->values || !ws->solver) {
        fface_owa_workspace_free(ws);
        return NULL;
    }
    ws->importance = ws->values + nmax;
    ws->weights = ws->values + 2 * nmax;
    return ws;
}

void fface_owa_workspace_free(fface_owa_workspace *ws)
{
    if (!ws)
        return;
    if (ws->solver)
        gsl_root_fsolver_free(ws->solver);
    BASE_FREE(ws->values, ws);
}

/* The weights of owa for n values, computed once per (kind, param, n) and kept in the workspace.
 * Explicit weights are read from owa itself, never cached (the caller may change them). */
static int workspace_weights(const fface_owa *owa, size_t n, fface_owa_workspace *ws, const double **w)
{
    if (owa->kind == FFACE_OWA_WEIGHTS) {
        if (owa->nweights != n)
            return FFACE_EINVAL;
        *w = owa->weights;
        return FFACE_OK;
    }
    if (!ws->cached || ws->kind != owa->kind || ws->param != owa->param || ws->n != n) {
        ws->cached = 0;
        int status = fill_weights(owa, n, ws->weights, ws->solver, NULL);
        if (status != FFACE_OK)
            return status;
        ws->cached = 1;
        ws->kind = owa->kind;
        ws->param = owa->param;
        ws->n = n;
    }
    *w = ws->weights;
    return FFACE_OK;
}

/* Sort values into ws->values (and, if imp is given, the importances along) in increasing order:
 * insertion sort for the short vectors of the hot path, GSL's heapsort beyond. */
static void sort_into(fface_owa_workspace *ws, const double *values, const double *imp, size_t n)
{
    double *v = ws->values, *p = ws->importance;
    memcpy(v, values, n * sizeof *v);
    if (imp)
        memcpy(p, imp, n * sizeof *p);
    if (n > 32) {
        if (imp)
            gsl_sort2(v, 1, p, 1, n);
        else
            gsl_sort(v, 1, n);
        return;
    }
    for (size_t i = 1; i < n; i++) {
        double x = v[i], y = imp ? p[i] : 0;
        size_t j = i;
        for (; j > 0 && v[j - 1] > x; j--) {
            v[j] = v[j - 1];
            if (imp)
                p[j] = p[j - 1];
        }
        v[j] = x;
        if (imp)
            p[j] = y;
    }
}

static int check_values(const double *values, size_t n, const fface_owa_workspace *ws)
{
    if (n == 0 || n > ws->nmax)
        return FFACE_EINVAL;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(values[i]))
            return FFACE_EINVAL;
    return FFACE_OK;
}

int fface_owa_apply(const fface_owa *owa, const double *values, size_t n, fface_owa_workspace *ws,
                    double *result)
{
    const double *w;
    int status = check_values(values, n, ws);
    if (status == FFACE_OK && owa->kind == FFACE_OWA_MEAN) {
        /* Equal weights: no order statistic is needed, so no sort (the similarity of two
         * expressions aggregates with it once per pair and area: the sort was most of the time). */
        double s = 0, w1 = 1.0 / (double)n;
        for (size_t i = 0; i < n; i++)
            s += w1 * values[i];
        *result = s;
        return FFACE_OK;
    }
    if (status == FFACE_OK)
        status = workspace_weights(owa, n, ws, &w);
    if (status != FFACE_OK)
        return status;
    sort_into(ws, values, NULL, n);
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += w[i] * ws->values[n - 1 - i];   /* the i-th largest */
    *result = s;
    return FFACE_OK;
}

/* w*(r) for the generating function of the OWA (see fuzzy.h), r in [0, 1]. */
static double interpolate_weights(const fface_owa *owa, const double *w, size_t n, double r)
{
    if (owa->kind == FFACE_OWA_MEAN)
        return r;
    if (owa->kind == FFACE_OWA_QUANTIFIER)
        return pow(r, owa->param);
    /* Piecewise-linear through (k/n, w_1 + ... + w_k). */
    double x = r * (double)n, cum = 0;
    size_t k = (size_t)x;
    if (k >= n)
        return 1;
    for (size_t i = 0; i < k; i++)
        cum += w[i];
    return cum + (x - (double)k) * w[k];
}

int fface_owa_apply_weighted(const fface_owa *owa, const double *values, const double *importance,
                             size_t n, fface_owa_workspace *ws, double *result)
{
    const double *w;
    int status = check_values(values, n, ws);
    if (status != FFACE_OK)
        return status;
    double total = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(importance[i]) || importance[i] < 0)
            return FFACE_EINVAL;
        total += importance[i];
    }
    if (!(total > 0) || !isfinite(total))
        return FFACE_EINVAL;
    if ((status = workspace_weights(owa, n, ws, &w)) != FFACE_OK)
        return status;
    sort_into(ws, values, importance, n);
    const double *v = ws->values, *p = ws->importance;
    if (owa->kind == FFACE_OWA_MAX || owa->kind == FFACE_OWA_MIN) {
        /* The largest (smallest) value that has any importance. */
        size_t i = 0;
        if (owa->kind == FFACE_OWA_MAX)
            for (i = n - 1; p[i] == 0; i--) {}
        else
            for (; p[i] == 0; i++) {}
        *result = v[i];
        return FFACE_OK;
    }
    double cum = 0, prev = 0, s = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = n - 1 - i;   /* the i-th largest */
        cum += p[j];
        double q = i == n - 1 ? 1.0 : interpolate_weights(owa, w, n, cum / total);
        s += (q - prev) * v[j];
        prev = q;
    }
    *result = s;
    return FFACE_OK;
}
