/* The rules module's arithmetic: fuzzylite's comparisons, norms, membership functions and
 * inverses, inline because they sit in every inner loop of the evaluation, and the out-of-line
 * term functions of terms.c they call. Written with fuzzylite's operation order, so results agree
 * bit for bit. Never installed. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_RULES_TERM_MATH_H
#define FFACE_RULES_TERM_MATH_H

#include "rules/types.h"

/* ---- fuzzylite's comparisons and norms, inline: they sit in every inner loop ---------------- */

/* fuzzylite's Op::isEq and friends: equal when within macheps; NaN equals NaN. */
static inline bool rules_is_eq(double a, double b)
{
    return a == b || fabs(a - b) < RULES_MACHEPS || (isnan(a) && isnan(b));
}
static inline bool rules_is_lt(double a, double b) { return !rules_is_eq(a, b) && a < b; }
static inline bool rules_is_le(double a, double b) { return rules_is_eq(a, b) || a < b; }
static inline bool rules_is_gt(double a, double b) { return !rules_is_eq(a, b) && a > b; }
static inline bool rules_is_ge(double a, double b) { return rules_is_eq(a, b) || a > b; }

/* rules_is_gt(d, 0.0), the test of every activation degree, in one comparison: NaN and d <= 0
 * fail both; for d > 0 (not NaN, not 0) rules_is_eq(d, 0) is d < macheps. */
static inline bool rules_is_positive(double d) { return d >= RULES_MACHEPS; }

/* rules_is_ge(a, b) for a not NaN: a == b is then within a >= b, and the NaN clause is false. */
static inline bool rules_is_ge_num(double a, double b) { return (a >= b) | (fabs(a - b) < RULES_MACHEPS); }

/* rules_is_eq and friends for operands known not to be NaN (a membership function's x after its
 * NaN test, a term's parameters, sums of them): the NaN clause is then false, and the tolerance
 * test is made first, as it decides most cases (a == b remains for two equal infinities). */
static inline bool rules_num_eq(double a, double b) { return fabs(a - b) < RULES_MACHEPS || a == b; }
static inline bool rules_num_lt(double a, double b) { return a < b && !rules_num_eq(a, b); }
static inline bool rules_num_le(double a, double b) { return a < b || rules_num_eq(a, b); }
static inline bool rules_num_gt(double a, double b) { return a > b && !rules_num_eq(a, b); }
static inline bool rules_num_ge(double a, double b) { return a > b || rules_num_eq(a, b); }

/* Op::min / Op::max ignore a NaN operand. */
static inline double rules_op_min(double a, double b)
{
    if (isnan(a))
        return b;
    if (isnan(b))
        return a;
    return a < b ? a : b;
}

static inline double rules_op_max(double a, double b)
{
    if (isnan(a))
        return b;
    if (isnan(b))
        return a;
    return a > b ? a : b;
}

/* Every T-norm and S-norm, written with fuzzylite's operation order (so results agree bit for bit). */
static inline double rules_norm(norm_kind k, double a, double b)
{
    switch (k) {
    case TNORM_MINIMUM: return rules_op_min(a, b);
    case TNORM_ALGEBRAIC_PRODUCT: return a * b;
    case TNORM_BOUNDED_DIFFERENCE: return rules_op_max(0.0, a + b - 1.0);
    case TNORM_DRASTIC_PRODUCT:
        return rules_is_eq(rules_op_max(a, b), 1.0) ? rules_op_min(a, b) : 0.0;
    case TNORM_EINSTEIN_PRODUCT: return (a * b) / (2.0 - (a + b - a * b));
    case TNORM_HAMACHER_PRODUCT:
        return rules_is_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case TNORM_NILPOTENT_MINIMUM:
        return rules_is_gt(a + b, 1.0) ? rules_op_min(a, b) : 0.0;
    case SNORM_MAXIMUM: return rules_op_max(a, b);
    case SNORM_ALGEBRAIC_SUM: return a + b - (a * b);
    case SNORM_BOUNDED_SUM: return rules_op_min(1.0, a + b);
    case SNORM_DRASTIC_SUM:
        return rules_is_eq(rules_op_min(a, b), 0.0) ? rules_op_max(a, b) : 1.0;
    case SNORM_EINSTEIN_SUM: return (a + b) / (1.0 + a * b);
    case SNORM_HAMACHER_SUM:
        return rules_is_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNORM_NILPOTENT_MAXIMUM:
        return rules_is_lt(a + b, 1.0) ? rules_op_max(a, b) : 1.0;
    case SNORM_NORMALIZED_SUM: return (a + b) / rules_op_max(1.0, a + b);
    case SNORM_UNBOUNDED_SUM: return a + b;
    default: return NAN;
    }
}

/* terms.c */
double rules_term_membership(const rules_term *t, double x, const double *inputs, size_t ninputs);

/* rules_is_eq(x, v) and friends for a value x that is not NaN (the membership functions test x
 * first) against a term parameter v, which the parser guarantees is not NaN: then the NaN clause
 * is false and x == v implies |x - v| < macheps unless both are the same infinity, so the
 * tests reduce to these (same results, fewer branches). With v finite, x == v is implied too. */
static inline bool rules_x_eq(double x, double v) { return fabs(x - v) < RULES_MACHEPS || x == v; }
static inline bool rules_x_eq_finite(double x, double v) { return fabs(x - v) < RULES_MACHEPS; }

/* The piecewise-linear membership functions (inline: rule bases evaluate them most), with
 * fuzzylite's tests (comparisons within macheps) and expressions. */

/* A triangle's sides once x is known to be inside (a, c) and not at b: fuzzylite's expressions. */
static inline double rules_triangle_side(double a, double b, double c, double h, double x)
{
    if (x < b) {
        if (a == -INFINITY)
            return h * 1.0;
        return h * (x - a) / (b - a);
    }
    if (c == INFINITY)
        return h * 1.0;
    return h * (c - x) / (c - b);
}

static inline double rules_triangle(const rules_term *t, double x)
{
    double a = t->p[0], b = t->p[1], c = t->p[2], h = t->height;
    if ((!rules_x_eq(x, a) && x < a) || (!rules_x_eq(x, c) && x > c))
        return h * 0.0;
    if (rules_x_eq(x, b))
        return h * 1.0;
    return rules_triangle_side(a, b, c, h, x); /* not within macheps of b: tested above */
}

/* A trapezoid past its plateau (x > c): on the falling side when before_d (x < d, tolerantly), 0
 * beyond it; an infinite d keeps the plateau's height. */
static inline double rules_trapezoid_fall(double c, double d, double h, double x, bool before_d)
{
    if (d == INFINITY)
        return h * 1.0;
    return before_d ? h * (d - x) / (d - c) : h * 0.0;
}

static inline double rules_trapezoid(const rules_term *t, double x)
{
    double a = t->p[0], b = t->p[1], c = t->p[2], d = t->p[3], h = t->height;
    bool eq_d = rules_x_eq(x, d);
    if ((!rules_x_eq(x, a) && x < a) || (!eq_d && x > d))
        return h * 0.0;
    if (!rules_x_eq(x, b) && x < b) {
        if (a == -INFINITY)
            return h * 1.0;
        return h * rules_op_min(1.0, (x - a) / (b - a));
    }
    if (x < c || rules_x_eq(x, c))
        return h * 1.0;
    return rules_trapezoid_fall(c, d, h, x, !eq_d && x < d);
}

/* The smallest double x for which x > v or |x - v| < macheps (fuzzylite's tolerant x >= v), for
 * v finite: that test is monotone in x (x - v rounds monotonically), so it holds exactly on
 * [rules_tol_bound(v), +inf]. By symmetry the tolerant x <= v holds exactly on
 * [-inf, -rules_tol_bound(-v)]. Computed once per term parameter (terms.c). */
double rules_tol_bound(double v);

/* Ramp and Rectangle compare x with their (finite) parameters through tol_ge and tol_le, which
 * give the results of fuzzylite's tolerant tests for every x, infinities included. */
static inline double rules_ramp(const rules_term *t, double x)
{
    double s = t->p[0], e = t->p[1], h = t->height;
    if (t->ramp_dir == 0)
        return h * 0.0;
    if (t->ramp_dir > 0) {
        if (x <= t->tol_le[0]) /* x < s or x == s within macheps */
            return h * 0.0;
        if (x >= t->tol_ge[1]) /* x > e or x == e within macheps */
            return h * 1.0;
        return h * (x - s) / (e - s);
    }
    if (x >= t->tol_ge[0])
        return h * 0.0;
    if (x <= t->tol_le[1])
        return h * 1.0;
    return h * (s - x) / (s - e);
}

static inline double rules_rectangle(const rules_term *t, double x)
{
    /* h * 1.0 or h * 0.0 as a product by the test's value: no branch on where x falls */
    bool in = (x >= t->tol_ge[0]) & (x <= t->tol_le[1]);
    return t->height * (double)in;
}

/* rules_triangle and rules_trapezoid for a finite x, their tolerant tests made through the
 * bounds tol_ge and tol_le (as Ramp and Rectangle do): the same branches are taken, hence the
 * same expressions evaluated. An infinite parameter is its own bound for a finite x (no finite
 * x is within macheps of it), which rules_tol_bound returns for it. */
static inline double rules_triangle_finite(const rules_term *t, double x)
{
    double a = t->p[0], b = t->p[1], c = t->p[2], h = t->height;
    if (x < t->tol_ge[0] || x > t->tol_le[2])
        return h * 0.0;
    if (x >= t->tol_ge[1] && x <= t->tol_le[1]) /* within macheps of b */
        return h * 1.0;
    return rules_triangle_side(a, b, c, h, x);
}

static inline double rules_trapezoid_finite(const rules_term *t, double x)
{
    double a = t->p[0], b = t->p[1], c = t->p[2], d = t->p[3], h = t->height;
    if (x < t->tol_ge[0] || x > t->tol_le[3])
        return h * 0.0;
    if (x < t->tol_ge[1]) {
        if (a == -INFINITY)
            return h * 1.0;
        return h * rules_op_min(1.0, (x - a) / (b - a));
    }
    if (x <= t->tol_le[2])
        return h * 1.0;
    return rules_trapezoid_fall(c, d, h, x, x < t->tol_ge[3]);
}

/* Gaussian and Bell, inline for the evaluation's loops of one class (terms.c uses them too). */
static inline double rules_gaussian(const rules_term *t, double x)
{
    const double *p = t->p;
    return t->height * exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
}

/* pow(u, n) for an integer n in [1, 64], bit for bit (terms.c). */
double rules_pow_int(double u, int n);

static inline double rules_bell(const rules_term *t, double x)
{
    const double *p = t->p;
    double u = fabs((x - p[0]) / p[1]);
    return t->height * (1.0 / (1.0 + (t->pow_n ? rules_pow_int(u, t->pow_n) : pow(u, 2.0 * p[2]))));
}

/* rules_term_membership with the piecewise-linear classes inline (the hot ones in rule bases). */
static inline double rules_membership_fast(const rules_term *t, double x, const double *inputs, size_t ninputs)
{
    if (!isnan(x)) {
        switch (t->kind) {
        case TERM_TRIANGLE: return rules_triangle(t, x);
        case TERM_TRAPEZOID: return rules_trapezoid(t, x);
        case TERM_RECTANGLE: return rules_rectangle(t, x);
        case TERM_RAMP: return rules_ramp(t, x);
        case TERM_CONSTANT: return t->p[0];
        default: break;
        }
    }
    return rules_term_membership(t, x, inputs, ninputs);
}


double rules_term_tsukamoto(const rules_term *t, double w, double min, double max, const double *inputs,
                            size_t ninputs);
/* The values a term's evaluation reads besides its parameters (tolerance bounds, pow_n, k,
 * rising), from its kind and parameters; the parser calls it once per term. */
void rules_term_prepare(rules_term *t);
double rules_hedge(hedge_kind h, double x);
/* Whether the term is piecewise linear (the exact centroid handles it), and its breakpoints. */
bool rules_term_piecewise_linear(const rules_term *t);
size_t rules_term_vertex_count(const rules_term *t);
size_t rules_term_vertices(const rules_term *t, double *out);

/* SShape's and ZShape's memberships for x not NaN through the values of rules_term's k and
 * bounds: the tests and expressions of terms.c's s_shape and z_shape. */
static inline double rules_s_shape_k(const rules_term *t, double x)
{
    double h = t->height;
    if (x <= t->tol_le[0])
        return h * 0.0;
    if (x <= t->tol_le[1])
        return h * (2.0 * pow((x - t->p[0]) / t->k[0], 2));
    if (x < t->tol_ge[2])
        return h * (1.0 - 2.0 * pow((x - t->p[1]) / t->k[0], 2));
    return h * 1.0;
}

static inline double rules_z_shape_k(const rules_term *t, double x)
{
    double h = t->height;
    if (x <= t->tol_le[0])
        return h * 1.0;
    if (x <= t->tol_le[1])
        return h * (1.0 - 2.0 * pow((x - t->p[0]) / t->k[0], 2));
    if (x < t->tol_ge[2])
        return h * (2.0 * pow((x - t->p[1]) / t->k[0], 2));
    return h * 0.0;
}

/* SShape / ZShape: of the two points whose memberships are w, the one whose membership comes
 * closer to w (fuzzylite's SShape::tsukamoto, ZShape::tsukamoto). */
static inline double rules_shape_tsukamoto(const rules_term *t, double w)
{
    const double d = t->k[0];
    bool s = t->kind == TERM_SSHAPE;
    double a = t->p[0] + sqrt((s ? 0.5 * w : -0.5 * (w - 1.0)) * d * d);
    double b = t->p[1] + sqrt((s ? -0.5 * (w - 1.0) : 0.5 * w) * d * d);
    double ma = isnan(a) ? NAN : s ? rules_s_shape_k(t, a) : rules_z_shape_k(t, a);
    double mb = isnan(b) ? NAN : s ? rules_s_shape_k(t, b) : rules_z_shape_k(t, b);
    return fabs(w - ma) < fabs(w - mb) ? a : b;
}

/* Concave's membership for x not NaN (terms.c's concave), and its inverse as fuzzylite 6.0
 * writes it (the membership of the degree itself; see rules_term_tsukamoto). */
static inline double rules_concave_k(const rules_term *t, double x)
{
    if (t->rising) {
        if (x < t->tol_ge[1]) /* x < end, not within macheps */
            return t->k[2] / (t->k[3] - x);
    } else if (x > t->tol_le[1]) {
        return t->k[4] / (t->k[5] + x);
    }
    return t->height * 1.0;
}

static inline double rules_sigmoid_tsukamoto(const rules_term *t, double w, double min, double max)
{
    if (w >= t->tol_ge[2] && w <= t->tol_le[2]) /* w == 1 within macheps (NaN fails) */
        return t->rising ? max : min;
    if (w >= t->tol_ge[3] && w <= t->tol_le[3]) /* w == 0 within macheps */
        return t->rising ? min : max;
    return t->p[0] + (log(1.0 / w - 1.0) / t->k[0]);
}

/* rules_term_tsukamoto with the inverses of the monotonic classes inline, the same results: Ramp
 * is Op::scale(w, 0, 1, start, end). */
static inline double rules_tsukamoto_fast(const rules_term *t, double w, double min, double max,
                                          const double *inputs, size_t ninputs)
{
    switch (t->kind) {
    case TERM_RAMP: return (t->p[1] - t->p[0]) / (1.0 - 0.0) * (w - 0.0) + t->p[0];
    case TERM_SSHAPE: case TERM_ZSHAPE: return rules_shape_tsukamoto(t, w);
    case TERM_SIGMOID: return rules_sigmoid_tsukamoto(t, w, min, max);
    case TERM_CONCAVE: return t->k[0] / (isnan(w) ? NAN : rules_concave_k(t, w)) + t->k[1] - t->p[0];
    default: return rules_term_tsukamoto(t, w, min, max, inputs, ninputs);
    }
}

/* WeightedAverage / WeightedSum over the activated terms (fuzzylite's order): z is the term's
 * membership of the degree (TakagiSugeno) or its Tsukamoto inverse (Tsukamoto, Automatic). */
static inline double rules_weighted(const rules_var *out, const rules_activated *act, size_t nact,
                                    const double *inputs, size_t ninputs)
{
    double sum = 0.0, weights = 0.0;
    for (size_t i = 0; i < nact; i++) {
        const rules_term *t = &out->terms[act[i].term];
        double w = act[i].degree;
        /* a Constant is its value either way (membership and Tsukamoto's inverse alike) */
        double z = t->kind == TERM_CONSTANT ? t->p[0]
                   : out->wtype == WEIGHTED_TAKAGI_SUGENO
                       ? rules_term_membership(t, w, inputs, ninputs)
                       : rules_tsukamoto_fast(t, w, out->min, out->max, inputs, ninputs);
        sum += w * z;
        weights += w;
    }
    return out->defuzz == DEFUZZ_WEIGHTED_AVERAGE ? sum / weights : sum;
}

#endif
