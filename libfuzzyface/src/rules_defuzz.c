/* Defuzzification of an output's aggregate: the integral defuzzifiers of fuzzylite 6.0 (midpoint
 * samples over the whole range, same sample points and summation order, so results agree bit for
 * bit), the weighted ones (Takagi-Sugeno, Tsukamoto), and our extension "Centroid exact", which
 * integrates the piecewise-linear aggregate analytically.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules_internal.h"

#include <math.h>
#include <stdlib.h>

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
    double ymax = -1.0, xsmallest = min, xlargest = max;
    bool same_plateau = false;
    for (int i = 0; i < resolution; ++i) {
        double x = min + (i + 0.5) * dx;
        double y = agg_at(g, x);
        if (k == DEFUZZ_SMALLEST_OF_MAXIMUM) {
            if (rules_is_gt(y, ymax)) {
                xsmallest = x;
                ymax = y;
            }
        } else if (k == DEFUZZ_LARGEST_OF_MAXIMUM) {
            if (rules_is_ge(y, ymax)) {
                xlargest = x;
                ymax = y;
            }
        } else if (rules_is_gt(y, ymax)) {
            ymax = y;
            xsmallest = x;
            xlargest = x;
            same_plateau = true;
        } else if (same_plateau && rules_is_eq(y, ymax)) {
            xlargest = x;
        } else if (rules_is_lt(y, ymax)) {
            same_plateau = false;
        }
    }
    if (k == DEFUZZ_SMALLEST_OF_MAXIMUM)
        return xsmallest;
    if (k == DEFUZZ_LARGEST_OF_MAXIMUM)
        return xlargest;
    return 0.5 * (xlargest + xsmallest);
}

static double weighted(const aggregate *g, bool average)
{
    const rules_var *out = g->out;
    double sum = 0.0, weights = 0.0;
    for (size_t i = 0; i < g->nact; i++) {
        const rules_term *t = &out->terms[g->act[i].term];
        double w = g->act[i].degree;
        double z = out->wtype == WEIGHTED_TAKAGI_SUGENO
                       ? rules_term_membership(t, w, g->inputs, g->ninputs)
                       : rules_term_tsukamoto(t, w, out->min, out->max, g->inputs, g->ninputs);
        sum += w * z;
        weights += w;
    }
    return average ? sum / weights : sum;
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

size_t rules_exact_scratch_size(const rules_var *out)
{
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
        return weighted(&g, true);
    case DEFUZZ_WEIGHTED_SUM:
        return weighted(&g, false);
    default:
        break;
    }
    if (!isfinite(min + max))
        return NAN;
    switch (out->defuzz) {
    case DEFUZZ_CENTROID: return centroid(&g, min, max, out->resolution);
    case DEFUZZ_BISECTOR: return bisector(&g, min, max, out->resolution);
    case DEFUZZ_CENTROID_EXACT:
        (void)nscratch;
        return centroid_exact(&g, min, max, scratch);
    default: return maximum_defuzz(&g, out->defuzz, min, max, out->resolution);
    }
}
