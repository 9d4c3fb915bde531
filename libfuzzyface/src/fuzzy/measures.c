/* Measures of comparison of two fuzzy sets, built on the exact areas of fuzzy.c, and the table that
 * selects them by name (a new measure is one function and one table entry).
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * Zero-area convention: a ratio whose denominator is 0 (both sets, or the reference set, of zero
 * area: singletons and spikes) is replaced by its limit when each spike is replaced by a narrow
 * triangle of the same height and width: with c = sup min(muA, muB), resemblance c / max(hA, hB),
 * hamming 2c / (hA + hB), satisfiability c / hB, inclusion c / hA. This keeps every measure in
 * [0, 1] and S(A, A) = 1, and gives 0 for spikes at different places. */
#include "fuzzyface/fuzzy.h"
#include "fuzzy/trapezoid.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stddef.h>

static double clamp_unit(double x)
{
    return x < 0 ? 0 : (x > 1 ? 1 : x);
}

double fface_consistency(const fface_set *a, const fface_set *b)
{
    return fface_set_height_min(a, b);
}

/* An area below this lost bits in the products of a tiny width and a tiny height (subnormals). */
#define TINY_AREA 0x1p-900

static void grow_limits(const fface_set *s, double *xmax, double *hmax)
{
    for (unsigned i = 0; i < s->n; i++) {
        *xmax = fmax(*xmax, fabs(s->p[i].x));
        *hmax = fmax(*hmax, s->p[i].mu);
    }
}

static void scale_points(const fface_set *s, int ex, int eh, fface_set *out)
{
    out->n = s->n;
    for (unsigned i = 0; i < s->n; i++)
        out->p[i] = (fface_point){ldexp(s->p[i].x, ex), ldexp(s->p[i].mu, eh)};
}

/* 1 when the higher of the two heights is a subnormal number: its few bits make the areas' products
 * inexact even when the areas themselves are not small (a width of 1e300), so the pair is rescaled. */
static int subnormal_height(const fface_set *a, const fface_set *b)
{
    double h = fmax(fface_set_height(a), fface_set_height(b));
    return h > 0 && h < DBL_MIN;
}

/* The ratio measures are unchanged when the abscissae, and the memberships, of both sets are
 * multiplied by one factor, and a power of two multiplies exactly: copies of a and b whose largest
 * |x| and largest height are in [1, 2), so that their areas are normal numbers again. 0 if there is
 * nothing to gain (the sets are not small). */
static int rescale_pair(const fface_set *a, const fface_set *b, fface_set *sa, fface_set *sb)
{
    double xmax = 0, hmax = 0;
    grow_limits(a, &xmax, &hmax);
    grow_limits(b, &xmax, &hmax);
    int ex = xmax > 0 && xmax < 1 ? -ilogb(xmax) : 0, eh = hmax > 0 && hmax < 1 ? -ilogb(hmax) : 0;
    if (ex == 0 && eh == 0)
        return 0;
    scale_points(a, ex, eh, sa);
    scale_points(b, ex, eh, sb);
    return 1;
}

double fface_resemblance(const fface_set *a, const fface_set *b)
{
    double inter, uni;
    if (is_trapezoid(a) & is_trapezoid(b))   /* the hot path, inlined */
        trapezoid_areas(a->p, b->p, &inter, &uni);
    else
        fface_set_areas(a, b, &inter, &uni);
    fface_set sa, sb;
    if (uni > 0 && (uni < TINY_AREA || subnormal_height(a, b)) && rescale_pair(a, b, &sa, &sb))
        return fface_resemblance(&sa, &sb);
    if (uni > 0)
        return clamp_unit(inter / uni);
    return clamp_unit(fface_consistency(a, b) / fmax(fface_set_height(a), fface_set_height(b)));
}

/* M(A∩B)/M(R), R the reference set (B for satisfiability, A for inclusion). */
static double ratio_to(const fface_set *a, const fface_set *b, const fface_set *ref)
{
    double m = fface_set_area(ref);
    fface_set sa, sb;
    if (m > 0 && (m < TINY_AREA || subnormal_height(a, b)) && rescale_pair(a, b, &sa, &sb))
        return ratio_to(&sa, &sb, ref == a ? &sa : &sb);
    if (m > 0)
        return clamp_unit(fface_set_area_min(a, b) / m);
    return clamp_unit(fface_consistency(a, b) / fface_set_height(ref));
}

double fface_satisfiability(const fface_set *a, const fface_set *b)
{
    return ratio_to(a, b, b);
}

double fface_inclusion(const fface_set *a, const fface_set *b)
{
    return ratio_to(a, b, a);
}

/* Since |a - b| = max(a, b) - min(a, b), M(|A-B|) = M(A) + M(B) - 2 M(A∩B). */
double fface_hamming(const fface_set *a, const fface_set *b)
{
    /* Areas are below 2e300 (abscissae within +-1e300): the sum cannot overflow, and doubling and
     * adding keep every bit even for subnormal areas. */
    double total = fface_set_area(a) + fface_set_area(b);
    fface_set sa, sb;
    if (total > 0 && (total < TINY_AREA || subnormal_height(a, b)) && rescale_pair(a, b, &sa, &sb))
        return fface_hamming(&sa, &sb);
    if (total > 0)
        return clamp_unit(2 * fface_set_area_min(a, b) / total);
    return clamp_unit(2 * fface_consistency(a, b) / (fface_set_height(a) + fface_set_height(b)));
}

/* ---- Alpha-cut (slice) similarity ----
 * Between two consecutive membership values of the breakpoints of both sets, each end of each cut
 * hull follows one fixed segment, so it is linear in alpha. Inside such a piece the orders of the
 * four ends change only where two of them meet; between those points |A∩B| and |A∪B| are linear and
 * their ratio integrates in closed form. */

/* One end of a cut hull: the segment it follows at the levels of a piece (or a fixed x). */
typedef struct {
    fface_point p, q;
    int fixed;
} cut_end;

static double end_at(const cut_end *e, double alpha)
{
    if (e->fixed || alpha == e->p.mu)
        return e->p.x;
    if (alpha == e->q.mu)
        return e->q.x;
    return e->p.x + (alpha - e->p.mu) / (e->q.mu - e->p.mu) * (e->q.x - e->p.x);
}

/* The ends of the cut hull of s at level alpha (alpha strictly between breakpoint levels); 0 if the
 * cut is empty. */
static int cut_ends(const fface_set *s, double alpha, cut_end *lo, cut_end *hi)
{
    const fface_point *p = s->p;
    unsigned n = s->n, i = 0, k = n - 1;
    while (i < n && p[i].mu < alpha)
        i++;
    if (i == n)
        return 0;
    while (p[k].mu < alpha)
        k--;
    lo->fixed = i == 0 || p[i - 1].x == p[i].x;
    lo->p = lo->fixed ? p[i] : p[i - 1];
    lo->q = p[i];
    hi->fixed = k + 1 == n || p[k + 1].x == p[k].x;
    hi->p = hi->fixed ? p[k] : p[k + 1];
    hi->q = p[k];
    return 1;
}

/* Integral over t in [0, 1] of (i0 + di t) / (u0 + du t), where 0 <= i <= u and u > 0 inside. */
static double ratio_integral(double i0, double i1, double u0, double u1)
{
    double di = i1 - i0, du = u1 - u0;
    if (u0 == 0 || u1 == 0)   /* both vanish at that end: the ratio is constant */
        return u0 == 0 ? i1 / u1 : i0 / u0;
    double e = du / u0;
    if (fabs(e) < 1e-3)   /* series in e: the closed form below would cancel */
        return (i0 * (1 - e / 2 + e * e / 3 - e * e * e / 4 + e * e * e * e / 5) +
                di * (0.5 - e / 3 + e * e / 4 - e * e * e / 5 + e * e * e * e / 6)) / u0;
    /* Divisions before products: lengths near DBL_MAX must not overflow. k = 0 when the ratio is
     * constant (A against itself): skip the logarithm then, which may be infinite. */
    double k = i0 - di * (u0 / du);
    if (k == 0)
        return di / du;
    double q = u1 / u0, ln = q > 0 && isfinite(q) ? log(q) : log(u1) - log(u0);   /* q under/overflows */
    return di / du + k * (ln / du);
}

struct cuts {
    cut_end la, ha, lb, hb;
};

static void lengths(const struct cuts *c, double alpha, double *inter, double *uni)
{
    double la = end_at(&c->la, alpha), ha = end_at(&c->ha, alpha);
    double lb = end_at(&c->lb, alpha), hb = end_at(&c->hb, alpha);
    /* At the top of a piece between two levels an ulp apart the ends can cross by rounding. */
    ha = fmax(ha, la);
    hb = fmax(hb, lb);
    *inter = fmax(0, fmin(ha, hb) - fmax(la, lb));
    /* The hull of overlapping cuts, else both lengths: never a sum that could overflow needlessly. */
    *uni = *inter > 0 ? fmax(ha, hb) - fmin(la, lb) : (ha - la) + (hb - lb);
}

/* Integral of |A∩B|/|A∪B| over the levels [s0, s1], where the orders of the four ends are fixed. */
static double slice_integral(const struct cuts *c, double s0, double s1)
{
    double i0, u0, i1, u1;
    lengths(c, s0, &i0, &u0);
    lengths(c, s1, &i1, &u1);
    if (u0 == 0 && u1 == 0) {   /* both cuts are points all along: equal points resemble fully */
        double mid = 0.5 * (s0 + s1);
        return end_at(&c->la, mid) == end_at(&c->lb, mid) ? s1 - s0 : 0;
    }
    return (s1 - s0) * ratio_integral(i0, i1, u0, u1);
}

static void sort_small(double *v, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && v[j] < v[j - 1]; j--) {
            double t = v[j];
            v[j] = v[j - 1];
            v[j - 1] = t;
        }
}

/* Integral over [a0, a1] (a piece where every end follows one segment). */
static double piece_integral(const struct cuts *c, double a0, double a1)
{
    const cut_end *pairs[4][2] = {{&c->la, &c->lb}, {&c->ha, &c->hb}, {&c->ha, &c->lb}, {&c->hb, &c->la}};
    double s[6] = {a0, a1};
    int ns = 2;
    for (int k = 0; k < 4; k++) {
        double f0 = end_at(pairs[k][0], a0) - end_at(pairs[k][1], a0);
        double f1 = end_at(pairs[k][0], a1) - end_at(pairs[k][1], a1);
        if ((f0 < 0 && f1 > 0) || (f0 > 0 && f1 < 0))
            s[ns++] = a0 + (a1 - a0) * (f0 / (f0 - f1));
    }
    sort_small(s, ns);
    double sum = 0;
    for (int k = 0; k + 1 < ns; k++)
        if (s[k + 1] > s[k])
            sum += slice_integral(c, s[k], s[k + 1]);
    return sum;
}

double fface_alphacut_similarity(const fface_set *a, const fface_set *b)
{
    double lv[2 * FFACE_SET_MAX_POINTS + 1];
    int m = 0;
    lv[m++] = 0;
    for (unsigned i = 0; i < a->n; i++)
        lv[m++] = a->p[i].mu;
    for (unsigned i = 0; i < b->n; i++)
        lv[m++] = b->p[i].mu;
    sort_small(lv, m);
    double top = lv[m - 1], sum = 0;
    for (int k = 0; k + 1 < m; k++) {
        if (lv[k + 1] == lv[k])
            continue;
        struct cuts c;
        double mid = 0.5 * (lv[k] + lv[k + 1]);
        /* Above the height of one set its cut is empty and the ratio 0. */
        if (cut_ends(a, mid, &c.la, &c.ha) && cut_ends(b, mid, &c.lb, &c.hb))
            sum += piece_integral(&c, lv[k], lv[k + 1]);
    }
    return clamp_unit(sum / top);
}

/* ---- The table ---- */

static const fface_measure measures[] = {
    {"resemblance", fface_resemblance, 1, "M(A∩B) / M(A∪B) (the paper's M-measure of resemblance)"},
    {"satisfiability", fface_satisfiability, 0, "M(A∩B) / M(B)"},
    {"inclusion", fface_inclusion, 0, "M(A∩B) / M(A)"},
    {"consistency", fface_consistency, 1, "sup_x min(muA(x), muB(x)) (Zadeh)"},
    {"hamming", fface_hamming, 1, "1 - M(|A-B|) / (M(A) + M(B))"},
    {"alphacut", fface_alphacut_similarity, 1, "(1/H) ∫ |A_a ∩ B_a| / |A_a ∪ B_a| da over (0, H]"},
};

enum { NMEASURES = sizeof measures / sizeof measures[0] };

static int same_name(const char *x, const char *y)
{
    for (; *x && *y; x++, y++)
        if (tolower((unsigned char)*x) != tolower((unsigned char)*y))
            return 0;
    return *x == *y;
}

const fface_measure *fface_measure_lookup(const char *name)
{
    for (size_t i = 0; name && i < NMEASURES; i++)
        if (same_name(measures[i].name, name))
            return &measures[i];
    return NULL;
}

size_t fface_measure_count(void)
{
    return NMEASURES;
}

const fface_measure *fface_measure_at(size_t i)
{
    return i < NMEASURES ? &measures[i] : NULL;
}
