/* Fuzzy sets on the real line (piecewise linear), their exact measures, and OWA aggregation.
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * A set is a polyline of breakpoints (x_i, mu_i), x non-decreasing; mu is 0 outside [x_0, x_{n-1}].
 * Two consecutive points with the same x form a vertical edge. Every constructor writes explicit
 * points: a trapezoid (a,b,c,d) of height h is (a,0) (b,h) (c,h) (d,0); a crisp interval [a,b] is
 * (a,0) (a,1) (b,1) (b,0). A set is a small value type (no heap memory): copy it with `=`. */
#ifndef FFACE_FUZZY_H
#define FFACE_FUZZY_H

#include <stddef.h>
#include "fuzzyface/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FFACE_SET_MAX_POINTS 12

typedef struct fface_point {
    double x, mu;
} fface_point;

typedef struct fface_set {
    unsigned n;                              /* breakpoints in use, 1..FFACE_SET_MAX_POINTS */
    fface_point p[FFACE_SET_MAX_POINTS];
} fface_set;

/* Constructors: validate their arguments (finite, ordered, 0 < h <= 1) and return FFACE_OK or
 * FFACE_EINVAL with a message in err (err may be NULL). */
int fface_set_trapezoid(fface_set *s, double a, double b, double c, double d, double h, fface_error *err);
int fface_set_triangle(fface_set *s, double a, double b, double c, double h, fface_error *err);
int fface_set_interval(fface_set *s, double a, double b, fface_error *err);
int fface_set_singleton(fface_set *s, double x, fface_error *err);
int fface_set_polyline(fface_set *s, const fface_point *pts, size_t n, fface_error *err);

/* Parse FLL term syntax, case-insensitive: "Trapezoid a b c d [h]", "Triangle a b c [h]",
 * "Rectangle a b [h]", "Singleton x" (alias "Constant"), "Discrete x1 m1 x2 m2 ...". */
int fface_set_parse(const char *text, fface_set *s, fface_error *err);
/* Write the set back in the syntax above (shortest form that reads back exactly). */
int fface_set_format(const fface_set *s, char *buf, size_t n);

/* Membership at x. At a vertical edge the larger one-sided value is returned (upper semicontinuous);
 * fface_set_membership_left/right give the one-sided limits. */
double fface_set_membership(const fface_set *s, double x);
double fface_set_membership_left(const fface_set *s, double x);
double fface_set_membership_right(const fface_set *s, double x);

double fface_set_height(const fface_set *s);
void fface_set_support(const fface_set *s, double *lo, double *hi);
/* Core = {x : mu(x) = height}; for non-convex sets, the hull of those points. */
void fface_set_core(const fface_set *s, double *lo, double *hi);
/* Alpha-cut {x : mu(x) >= alpha} (hull for non-convex sets). FFACE_EINVAL if alpha is not in
 * (0, 1]; FFACE_ENOTFOUND if the cut is empty. */
int fface_set_alpha_cut(const fface_set *s, double alpha, double *lo, double *hi);

/* x -> x * factor (factor > 0 keeps the order; factor < 0 mirrors the set); x -> x + dx. */
void fface_set_scale(fface_set *s, double factor);
void fface_set_shift(fface_set *s, double dx);

/* Exact areas (cardinality M) by piecewise-linear integration, crossings included. */
double fface_set_area(const fface_set *s);
double fface_set_area_min(const fface_set *a, const fface_set *b);   /* M(A ∩ B) */
double fface_set_area_max(const fface_set *a, const fface_set *b);   /* M(A ∪ B) */

/* Measures of comparison, each in [0, 1]. Conventions for zero-area sets are in the README. */
double fface_resemblance(const fface_set *a, const fface_set *b);    /* M(A∩B)/M(A∪B) */
double fface_satisfiability(const fface_set *a, const fface_set *b); /* M(A∩B)/M(B) */
double fface_inclusion(const fface_set *a, const fface_set *b);      /* M(A∩B)/M(A) */
double fface_consistency(const fface_set *a, const fface_set *b);    /* sup min(muA, muB) */
double fface_hamming(const fface_set *a, const fface_set *b);        /* 1 - M(|A-B|)/M(A∪B) */
double fface_alphacut_similarity(const fface_set *a, const fface_set *b);

typedef double (*fface_measure_fn)(const fface_set *a, const fface_set *b);

typedef struct fface_measure {
    const char *name;          /* "resemblance", "satisfiability", ... */
    fface_measure_fn fn;
    int symmetric;             /* 1 if fn(a,b) == fn(b,a) */
    const char *formula;       /* one line for --help */
} fface_measure;

/* The table of measures: lookup by name (NULL if unknown), or iterate i < fface_measure_count(). */
const fface_measure *fface_measure_lookup(const char *name);
size_t fface_measure_count(void);
const fface_measure *fface_measure_at(size_t i);

/* ---- OWA (Yager) ----
 * An OWA operator is a rule for weights of any length n: the values are sorted in decreasing order
 * and the i-th largest gets weight w_i. */
typedef enum {
    FFACE_OWA_MEAN,        /* w_i = 1/n */
    FFACE_OWA_MAX,         /* w = (1, 0, ..., 0) */
    FFACE_OWA_MIN,         /* w = (0, ..., 0, 1) */
    FFACE_OWA_QUANTIFIER,  /* RIM quantifier Q(r) = r^param: w_i = Q(i/n) - Q((i-1)/n) */
    FFACE_OWA_ORNESS,      /* maximum-entropy weights of orness param (O'Hagan) */
    FFACE_OWA_WEIGHTS      /* explicit weights, only for n == nweights */
} fface_owa_kind;

#define FFACE_OWA_MAX_WEIGHTS 128

typedef struct fface_owa {
    fface_owa_kind kind;
    double param;
    size_t nweights;
    double weights[FFACE_OWA_MAX_WEIGHTS];
} fface_owa;

/* Parse "mean", "max", "min", "quantifier:ALPHA", "orness:X", "weights:w1,w2,...". */
int fface_owa_parse(const char *spec, fface_owa *owa, fface_error *err);
/* Write n weights into w (caller-allocated). FFACE_EINVAL when explicit weights have another n. */
int fface_owa_weights(const fface_owa *owa, size_t n, double *w, fface_error *err);
double fface_owa_orness(const double *w, size_t n);
double fface_owa_dispersion(const double *w, size_t n);   /* entropy -sum w ln w */
int fface_owa_maxent_weights(size_t n, double orness, double *w, fface_error *err);

/* Scratch space for aggregation of up to nmax values: no allocation in fface_owa_apply. */
typedef struct fface_owa_workspace fface_owa_workspace;
fface_owa_workspace *fface_owa_workspace_alloc(size_t nmax);
void fface_owa_workspace_free(fface_owa_workspace *ws);

/* Aggregate n values. FFACE_EINVAL when n == 0, n > the workspace size, or weights mismatch. */
int fface_owa_apply(const fface_owa *owa, const double *values, size_t n, fface_owa_workspace *ws,
                    double *result);
/* Weighted OWA (Torra): importance p_j per value (non-negative, not all 0). */
int fface_owa_apply_weighted(const fface_owa *owa, const double *values, const double *importance,
                             size_t n, fface_owa_workspace *ws, double *result);

#ifdef __cplusplus
}
#endif
#endif
