/* Defuzzification of an output's aggregate: the integral defuzzifiers of fuzzylite 6.0 (midpoint
 * samples over the whole range, same sample points and summation order, so results agree bit for
 * bit), the weighted ones (Takagi-Sugeno, Tsukamoto), and our extension "Centroid exact", which
 * integrates the piecewise-linear aggregate analytically.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"
#include "base/base.h"

#include <math.h>
#include <stdlib.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

/* The aggregate at x: aggregation folded from 0 over implication(term(x), degree), in the order
 * the rules fired (fuzzylite's Aggregated::membership). */
double rules_aggregate_membership(const rules_var *out, const rules_activated *act, size_t nact, double x,
                                  const double *inputs, size_t ninputs)
{
    if (isnan(x))
        return NAN;
    double mu = 0.0;
    for (size_t i = 0; i < nact; i++) {
        double m = rules_term_membership(&out->terms[act[i].term], x, inputs, ninputs);
        mu = rules_norm(out->aggregation, mu, rules_norm(act[i].implication, m, act[i].degree));
    }
    return mu;
}

typedef struct aggregate {
    const rules_var *out;
    const rules_activated *act;
    size_t nact;
    const double *inputs;
    size_t ninputs;
} aggregate;

static double agg_at(const aggregate *g, double x)
{
    return rules_aggregate_membership(g->out, g->act, g->nact, x, g->inputs, g->ninputs);
}

/* ---- precomputed sample grids ------------------------------------------------------------ */

#define GRID_MAX_VALUES 2000000

void rules_grid_free(rules_var *out)
{
    BASE_FREE(out->grid_x, out->grid_mu, out->grid_lo, out->grid_hi);
    out->grid_x = out->grid_mu = NULL;
    out->grid_lo = out->grid_hi = NULL;
}

int rules_grid_build(rules_var *out)
{
    defuzz_kind k = out->defuzz;
    if (k != DEFUZZ_CENTROID && k != DEFUZZ_MEAN_OF_MAXIMUM && k != DEFUZZ_SMALLEST_OF_MAXIMUM &&
        k != DEFUZZ_LARGEST_OF_MAXIMUM)
        return FFACE_OK;
    size_t n = (size_t)out->resolution, nt = out->nterms;
    for (size_t t = 0; t < nt; t++)
        if (out->terms[t].kind == TERM_LINEAR)
            return FFACE_OK;
    if (nt == 0 || n * (nt + 1) > GRID_MAX_VALUES)
        return FFACE_OK;
    out->grid_x = malloc(n * sizeof *out->grid_x);
    out->grid_mu = malloc(n * nt * sizeof *out->grid_mu);
    out->grid_lo = malloc(nt * sizeof *out->grid_lo);
    out->grid_hi = malloc(nt * sizeof *out->grid_hi);
    if (!out->grid_x || !out->grid_mu || !out->grid_lo || !out->grid_hi) {
        rules_grid_free(out);
        return FFACE_ENOMEM;
    }
    /* the same sample points as the sampling loops below, hence the same memberships */
    const double dx = (out->max - out->min) / out->resolution;
    for (size_t i = 0; i < n; i++)
        out->grid_x[i] = out->min + ((int)i + 0.5) * dx;
    out->grid_finite = true;
    for (size_t t = 0; t < nt; t++) {
        double *mu = out->grid_mu + t * n;
        size_t lo = n, hi = 0;
        for (size_t i = 0; i < n; i++) {
            mu[i] = rules_term_membership(&out->terms[t], out->grid_x[i], NULL, 0);
            out->grid_finite = out->grid_finite && isfinite(mu[i]);
            if (mu[i] != 0.0) {
                lo = lo < i ? lo : i;
                hi = i + 1;
            }
        }
        out->grid_lo[t] = lo < hi ? lo : 0;
        out->grid_hi[t] = hi;
    }
    return FFACE_OK;
}

/* The usual pairs of aggregation and implication when every membership of the grid is finite
 * and every activated degree is positive (not NaN). Then, outside a term's support (where its
 * membership is +0 or -0), its implication is a zero and aggregating it changes no non-zero
 * value (max(y, 0) = y, y + 0 - y*0 = y for y > 0) and at most the sign of a zero, which no
 * sum (all start at +0, and adding a zero to them changes nothing) and no comparison (-0 == +0)
 * can see: each term is aggregated over its support only. And since no operand is NaN, Op::min
 * and Op::max are the plain comparisons, which the compiler can turn into SIMD min/max. */
typedef enum { FAST_NONE, FAST_MAX_MIN, FAST_MAX_PROD, FAST_ASUM_MIN } fast_pair;

static fast_pair fast_pair_of(const aggregate *g, size_t k)
{
    norm_kind s = g->out->aggregation, t = g->act[k].implication;
    if (s == SNORM_MAXIMUM)
        return t == TNORM_MINIMUM ? FAST_MAX_MIN : t == TNORM_ALGEBRAIC_PRODUCT ? FAST_MAX_PROD : FAST_NONE;
    return s == SNORM_ALGEBRAIC_SUM && t == TNORM_MINIMUM ? FAST_ASUM_MIN : FAST_NONE;
}

static bool grid_fast(const aggregate *g)
{
    if (!g->out->grid_finite)
        return false;
    for (size_t k = 0; k < g->nact; k++)
        if (!(g->act[k].degree > 0.0) || fast_pair_of(g, k) == FAST_NONE)
            return false;
    return true;
}

/* One activated term folded into agg over [a, b): agg = max(agg, min(mu, d)) (MAX_MIN),
 * max(agg, mu * d) (MAX_PROD) or agg + m - agg * m with m = min(mu, d) (ASUM_MIN). With SSE2
 * two samples at a time: minpd and maxpd return their first operand when it compares less
 * (greater), which are the expressions of the scalar loop, so the results are the same bits. */
static inline void fold_fast(fast_pair pair, const double *restrict mu, double d, size_t a, size_t b,
                             double *restrict agg)
{
    size_t i = a;
#ifdef __SSE2__
    const __m128d dv = _mm_set1_pd(d);
    for (; i + 2 <= b; i += 2) {
        __m128d y = _mm_loadu_pd(agg + i), u = _mm_loadu_pd(mu + i);
        __m128d m = pair == FAST_MAX_PROD ? _mm_mul_pd(u, dv) : _mm_min_pd(u, dv);
        y = pair == FAST_ASUM_MIN ? _mm_sub_pd(_mm_add_pd(y, m), _mm_mul_pd(y, m)) : _mm_max_pd(y, m);
        _mm_storeu_pd(agg + i, y);
    }
#endif
    for (; i < b; i++) {
        double m = pair == FAST_MAX_PROD ? mu[i] * d : mu[i] < d ? mu[i] : d;
        agg[i] = pair == FAST_ASUM_MIN ? agg[i] + m - (agg[i] * m) : agg[i] > m ? agg[i] : m;
    }
}

static void grid_aggregate_fast(const aggregate *g, size_t lo, size_t hi, double *restrict agg)
{
    const rules_var *out = g->out;
    const size_t n = (size_t)out->resolution;
    for (size_t i = lo; i < hi; i++)
        agg[i] = 0.0;
    for (size_t k = 0; k < g->nact; k++) {
        size_t t = g->act[k].term;
        size_t a = out->grid_lo[t] > lo ? out->grid_lo[t] : lo, b = out->grid_hi[t] < hi ? out->grid_hi[t] : hi;
        const double *restrict mu = out->grid_mu + t * n;
        const double d = g->act[k].degree;
        switch (fast_pair_of(g, k)) {
        case FAST_MAX_MIN: fold_fast(FAST_MAX_MIN, mu, d, a, b, agg); break;
        case FAST_MAX_PROD: fold_fast(FAST_MAX_PROD, mu, d, a, b, agg); break;
        default: fold_fast(FAST_ASUM_MIN, mu, d, a, b, agg); break;
        }
    }
}

/* The aggregate on grid points [lo, hi) into agg: for each activated term in firing order,
 * agg = aggregation(agg, implication(membership, degree)), the fold of rules_aggregate_membership
 * taken term by term (the same operations on the same values per point, hence bit-identical), so
 * that the choice of norms is made once per term, not once per point. */
static void grid_aggregate(const aggregate *g, size_t lo, size_t hi, double *agg)
{
    const rules_var *out = g->out;
    const size_t n = (size_t)out->resolution;
    const norm_kind s = out->aggregation;
    for (size_t i = lo; i < hi; i++)
        agg[i] = 0.0;
    for (size_t k = 0; k < g->nact; k++) {
        const double *mu = out->grid_mu + g->act[k].term * n, d = g->act[k].degree;
        const norm_kind t = g->act[k].implication;
        if (s == SNORM_MAXIMUM && t == TNORM_MINIMUM) {
            for (size_t i = lo; i < hi; i++)
                agg[i] = rules_op_max(agg[i], rules_op_min(mu[i], d));
        } else if (s == SNORM_MAXIMUM && t == TNORM_ALGEBRAIC_PRODUCT) {
            for (size_t i = lo; i < hi; i++)
                agg[i] = rules_op_max(agg[i], mu[i] * d);
        } else if (s == SNORM_ALGEBRAIC_SUM && t == TNORM_MINIMUM) {
            for (size_t i = lo; i < hi; i++) {
                double m = rules_op_min(mu[i], d);
                agg[i] = agg[i] + m - (agg[i] * m);
            }
        } else {
            for (size_t i = lo; i < hi; i++)
                agg[i] = rules_norm(s, agg[i], rules_norm(t, mu[i], d));
        }
    }
}

/* Where the aggregate can be non-zero: the hull of the activated terms' supports, provided every
 * implication of 0 is exactly 0 (then the aggregate is 0 outside, every S-norm giving S(0, 0) = 0),
 * else the whole grid. Adding a zero leaves a sum unchanged bit for bit (the sums start at +0 and
 * x + (-x) is +0), so the Centroid may skip the samples outside. */
static void grid_hull(const aggregate *g, size_t *lo, size_t *hi)
{
    const rules_var *out = g->out;
    size_t n = (size_t)out->resolution, a = n, b = 0;
    for (size_t k = 0; k < g->nact; k++) {
        if (rules_norm(g->act[k].implication, 0.0, g->act[k].degree) != 0.0) {
            *lo = 0;
            *hi = n;
            return;
        }
        size_t t = g->act[k].term;
        if (out->grid_hi[t] > out->grid_lo[t]) {
            a = out->grid_lo[t] < a ? out->grid_lo[t] : a;
            b = out->grid_hi[t] > b ? out->grid_hi[t] : b;
        }
    }
    *lo = a < b ? a : 0;
    *hi = a < b ? b : 0;
}

static double centroid_grid(const aggregate *g, double *agg)
{
    const rules_var *out = g->out;
    const double *x = out->grid_x;
    size_t lo, hi;
    grid_hull(g, &lo, &hi);
    if (grid_fast(g))
        grid_aggregate_fast(g, lo, hi, agg);
    else
        grid_aggregate(g, lo, hi, agg);
    /* fuzzylite's two running sums, in its order: each addition waits for the previous one */
    double area = 0, xcentroid = 0;
    for (size_t i = lo; i < hi; i++) {
        xcentroid += agg[i] * x[i];
        area += agg[i];
    }
    return xcentroid / area;
}

/* fuzzylite's SmallestOfMaximum / LargestOfMaximum / MeanOfMaximum over samples (x, y) in
 * increasing x: one scan shared by the grid and the direct sampling paths. */
typedef struct maximum_scan {
    defuzz_kind kind;
    double ymax, xsmallest, xlargest;
    bool same_plateau;
} maximum_scan;

static void maximum_scan_init(maximum_scan *m, defuzz_kind k, double min, double max)
{
    *m = (maximum_scan){.kind = k, .ymax = -1.0, .xsmallest = min, .xlargest = max, .same_plateau = false};
}

/* rules_is_gt(y, ymax), rules_is_eq(y, ymax) and rules_is_lt(y, ymax) with ymax never NaN (it
 * starts at -1 and takes only values y above it): the clause for two NaNs is then false, and a
 * NaN y fails all three, as it does in fuzzylite. */
static inline bool scan_eq(double y, double ymax) { return y == ymax || fabs(y - ymax) < RULES_MACHEPS; }
static inline bool scan_gt(double y, double ymax) { return y > ymax && !(fabs(y - ymax) < RULES_MACHEPS); }
static inline bool scan_lt(double y, double ymax) { return y < ymax && !(fabs(y - ymax) < RULES_MACHEPS); }

static inline void maximum_scan_step(maximum_scan *m, double x, double y)
{
    if (m->kind == DEFUZZ_SMALLEST_OF_MAXIMUM) {
        if (scan_gt(y, m->ymax)) {
            m->xsmallest = x;
            m->ymax = y;
        }
    } else if (m->kind == DEFUZZ_LARGEST_OF_MAXIMUM) {
        if (scan_gt(y, m->ymax) || scan_eq(y, m->ymax)) {
            m->xlargest = x;
            m->ymax = y;
        }
    } else if (scan_gt(y, m->ymax)) {
        m->ymax = y;
        m->xsmallest = x;
        m->xlargest = x;
        m->same_plateau = true;
    } else if (m->same_plateau && scan_eq(y, m->ymax)) {
        m->xlargest = x;
    } else if (scan_lt(y, m->ymax)) {
        m->same_plateau = false;
    }
}

/* The scan over n samples with the kind fixed (a constant where inlined: one loop per kind). */
static inline void maximum_scan_run(maximum_scan *m, defuzz_kind k, const double *xs, const double *ys, size_t n)
{
    maximum_scan s = *m;
    s.kind = k;
    for (size_t i = 0; i < n; i++)
        maximum_scan_step(&s, xs[i], ys[i]);
    *m = s;
}

static double maximum_scan_result(const maximum_scan *m)
{
    if (m->kind == DEFUZZ_SMALLEST_OF_MAXIMUM)
        return m->xsmallest;
    if (m->kind == DEFUZZ_LARGEST_OF_MAXIMUM)
        return m->xlargest;
    return 0.5 * (m->xlargest + m->xsmallest);
}

static double maximum_grid(const aggregate *g, defuzz_kind k, double *agg)
{
    const rules_var *out = g->out;
    const size_t n = (size_t)out->resolution;
    const double *xs = out->grid_x;
    if (grid_fast(g))
        grid_aggregate_fast(g, 0, n, agg);
    else
        grid_aggregate(g, 0, n, agg);
    maximum_scan scan;
    maximum_scan_init(&scan, k, out->min, out->max);
    if (k == DEFUZZ_SMALLEST_OF_MAXIMUM)
        maximum_scan_run(&scan, DEFUZZ_SMALLEST_OF_MAXIMUM, xs, agg, n);
    else if (k == DEFUZZ_LARGEST_OF_MAXIMUM)
        maximum_scan_run(&scan, DEFUZZ_LARGEST_OF_MAXIMUM, xs, agg, n);
    else
        maximum_scan_run(&scan, DEFUZZ_MEAN_OF_MAXIMUM, xs, agg, n);
    return maximum_scan_result(&scan);
}

static double centroid(const aggregate *g, double min, double max, int resolution)
{
    const double dx = (max - min) / resolution;
    double area = 0, xcentroid = 0;
    for (int i = 0; i < resolution; ++i) {
        double x = min + (i + 0.5) * dx;
        double y = agg_at(g, x);
        xcentroid += y * x;
        area += y;
    }
    return xcentroid / area;
}

static double bisector(const aggregate *g, double min, double max, int resolution)
{
    const double dx = (max - min) / resolution;
    int counter = resolution, left = 0, right = 0;
    double left_area = 0, right_area = 0, x_left = min, x_right = max;
    while (counter-- > 0) {
        if (rules_is_le(left_area, right_area)) {
            x_left = min + (left + 0.5) * dx;
            left_area += agg_at(g, x_left);
            ++left;
        } else {
            x_right = max - (right + 0.5) * dx;
            right_area += agg_at(g, x_right);
            ++right;
        }
    }
    /* fuzzylite's inverse weighted average of the two fronts. */
    return (left_area * x_right + right_area * x_left) / (left_area + right_area);
}

static double maximum_defuzz(const aggregate *g, defuzz_kind k, double min, double max, int resolution)
{
    const double dx = (max - min) / resolution;
    maximum_scan scan;
    maximum_scan_init(&scan, k, min, max);
    for (int i = 0; i < resolution; ++i) {
        double x = min + (i + 0.5) * dx;
        maximum_scan_step(&scan, x, agg_at(g, x));
    }
    return maximum_scan_result(&scan);
}

/* ---- exact centroid ----------------------------------------------------------------------- */

/* Within an interval where every activated term is linear, the aggregate is the maximum of the
 * lines y = a_j + b_j x (implication Minimum or AlgebraicProduct of a linear piece; the Minimum
 * bends are added as breakpoints first). The maximum is convex piecewise linear with breakpoints
 * among the pairwise crossings: sort the crossings, then integrate each piece exactly. */
typedef struct moments {
    double area, moment;
} moments;

static void add_linear_piece(moments *m, double u, double w, double yu, double yw)
{
    double h = w - u;
    if (!(h > 0))
        return;
    m->area += 0.5 * (yu + yw) * h;
    m->moment += h / 6.0 * (u * (2.0 * yu + yw) + w * (yu + 2.0 * yw));
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Line of activated term j over (u, w), read from two interior points where it is linear. */
static void activated_line(const aggregate *g, size_t j, double u, double w, double *a, double *b)
{
    const rules_var *out = g->out;
    double x1 = u + (w - u) / 3.0, x2 = u + 2.0 * (w - u) / 3.0;
    double m1 = rules_term_membership(&out->terms[g->act[j].term], x1, g->inputs, g->ninputs);
    double m2 = rules_term_membership(&out->terms[g->act[j].term], x2, g->inputs, g->ninputs);
    double y1 = rules_norm(g->act[j].implication, m1, g->act[j].degree);
    double y2 = rules_norm(g->act[j].implication, m2, g->act[j].degree);
    *b = (y2 - y1) / (x2 - x1);
    *a = y1 - *b * x1;
}

static double envelope(const double *la, const double *lb, size_t n, double x)
{
    double y = 0.0;
    for (size_t j = 0; j < n; j++)
        y = fmax(y, la[j] + lb[j] * x);
    return y;
}

/* Integrate the maximum of the activated lines over (u, w). scratch holds 2n + n(n-1)/2 + 2. */
static void integrate_envelope(const aggregate *g, double u, double w, double *scratch, moments *m)
{
    size_t n = g->nact;
    double *la = scratch, *lb = scratch + n, *pts = scratch + 2 * n;
    for (size_t j = 0; j < n; j++)
        activated_line(g, j, u, w, &la[j], &lb[j]);
    size_t np = 0;
    pts[np++] = u;
    pts[np++] = w;
    for (size_t j = 0; j < n; j++)
        for (size_t k = j + 1; k < n; k++) {
            double db = lb[j] - lb[k];
            if (db == 0)
                continue;
            double x = (la[k] - la[j]) / db;
            if (x > u && x < w)
                pts[np++] = x;
        }
    qsort(pts, np, sizeof *pts, cmp_double);
    for (size_t i = 0; i + 1 < np; i++)
        add_linear_piece(m, pts[i], pts[i + 1], envelope(la, lb, n, pts[i]), envelope(la, lb, n, pts[i + 1]));
}

/* Where activated term j (linear over (u, w)) crosses its Minimum clipping level. */
static bool clip_crossing(const aggregate *g, size_t j, double u, double w, double *x)
{
    if (g->act[j].implication != TNORM_MINIMUM)
        return false;
    const rules_term *t = &g->out->terms[g->act[j].term];
    double x1 = u + (w - u) / 3.0, x2 = u + 2.0 * (w - u) / 3.0;
    double m1 = rules_term_membership(t, x1, g->inputs, g->ninputs);
    double m2 = rules_term_membership(t, x2, g->inputs, g->ninputs);
    if (m1 == m2)
        return false;
    double c = x1 + (g->act[j].degree - m1) * (x2 - x1) / (m2 - m1);
    if (!(c > u && c < w))
        return false;
    *x = c;
    return true;
}

size_t rules_scratch_size(const rules_var *out)
{
    if (out->grid_x)
        return (size_t)out->resolution;
    if (out->defuzz != DEFUZZ_CENTROID_EXACT)
        return 0;
    size_t maxv = 0;
    for (size_t t = 0; t < out->nterms; t++)
        if (rules_term_vertex_count(&out->terms[t]) > maxv)
            maxv = rules_term_vertex_count(&out->terms[t]);
    size_t n = out->max_activated;
    /* vertices + clip points of one interval + envelope scratch */
    return (2 + n * maxv) + (n + 2) + (2 * n + n * (n - 1) / 2 + 2);
}

static double centroid_exact(const aggregate *g, double min, double max, double *scratch)
{
    size_t n = g->nact, nv = 0, maxv = 0;
    const rules_var *out = g->out;
    for (size_t t = 0; t < out->nterms; t++)
        if (rules_term_vertex_count(&out->terms[t]) > maxv)
            maxv = rules_term_vertex_count(&out->terms[t]);
    double *verts = scratch, *clips = scratch + 2 + out->max_activated * maxv;
    double *env = clips + out->max_activated + 2;
    verts[nv++] = min;
    verts[nv++] = max;
    for (size_t j = 0; j < n; j++) {
        size_t k = rules_term_vertices(&out->terms[g->act[j].term], verts + nv), kept = 0;
        for (size_t i = 0; i < k; i++) {
            double v = verts[nv + i];
            if (v > min && v < max)
                verts[nv + kept++] = v;
        }
        nv += kept;
    }
    qsort(verts, nv, sizeof *verts, cmp_double);
    moments m = {0, 0};
    for (size_t i = 0; i + 1 < nv; i++) {
        double u = verts[i], w = verts[i + 1];
        if (!(w > u))
            continue;
        size_t nc = 0;
        clips[nc++] = u;
        clips[nc++] = w;
        for (size_t j = 0; j < n; j++)
            if (clip_crossing(g, j, u, w, &clips[nc]))
                nc++;
        qsort(clips, nc, sizeof *clips, cmp_double);
        for (size_t c = 0; c + 1 < nc; c++)
            if (clips[c + 1] > clips[c])
                integrate_envelope(g, clips[c], clips[c + 1], env, &m);
    }
    return m.moment / m.area;
}

double rules_defuzzify(const rules_var *out, const rules_activated *act, size_t nact, const double *inputs,
                       size_t ninputs, double *scratch, size_t nscratch)
{
    aggregate g = {out, act, nact, inputs, ninputs};
    double min = out->min, max = out->max;
    switch (out->defuzz) {
    case DEFUZZ_WEIGHTED_AVERAGE:
    case DEFUZZ_WEIGHTED_SUM:
        return rules_weighted(out, act, nact, inputs, ninputs);
    default:
        break;
    }
    if (!isfinite(min + max))
        return NAN;
    if (out->grid_x)
        return out->defuzz == DEFUZZ_CENTROID ? centroid_grid(&g, scratch) : maximum_grid(&g, out->defuzz, scratch);
    switch (out->defuzz) {
    case DEFUZZ_CENTROID: return centroid(&g, min, max, out->resolution);
    case DEFUZZ_BISECTOR: return bisector(&g, min, max, out->resolution);
    case DEFUZZ_CENTROID_EXACT:
        (void)nscratch;
        return centroid_exact(&g, min, max, scratch);
    default: return maximum_defuzz(&g, out->defuzz, min, max, out->resolution);
    }
}
