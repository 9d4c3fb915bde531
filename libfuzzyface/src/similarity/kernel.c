/* The pair kernel of similarity matrices: compact views, FAPs as bit masks, the OWA mean over the
 * non-zero degrees only (see kernel.h for why the results are the reference path's, bit for bit).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "similarity/kernel.h"

#include <math.h>
#include <string.h>

/* Lowest set bit of a non-zero word. */
static inline int low_bit(uint64_t m)
{
#if defined(__GNUC__)
    return __builtin_ctzll(m);
#else
    int b = 0;
    while (!(m & 1)) {
        m >>= 1;
        b++;
    }
    return b;
#endif
}

static inline size_t bit_count(uint64_t m)
{
#if defined(__GNUC__)
    return (size_t)__builtin_popcountll(m);
#else
    size_t c = 0;
    for (; m; m &= m - 1)
        c++;
    return c;
#endif
}

static inline int has_bit(const uint64_t *mask, int fap)
{
    return (int)((mask[fap >> 6] >> (fap & 63)) & 1);
}

static inline void set_bit(uint64_t *mask, int fap)
{
    mask[fap >> 6] |= (uint64_t)1 << (fap & 63);
}

int simk_ctx_init(simk_ctx *k, const fface_simopts *opts, fface_measure_fn fn, int zero_when_apart,
                  const double zz[FFACE_NFAPS + 1], int zz_ok, int with_areas)
{
    memset(k, 0, sizeof *k);
    k->fn = fn;
    k->greta2007 = opts->greta2007;
    k->zero_when_apart = zero_when_apart;
    k->skip_neutral = opts->skip_neutral;
    k->one_fap_shortcut = opts->one_fap_shortcut;
    k->truncate_decimals = opts->truncate_decimals;
    k->round_nearest = opts->round_nearest;
    int importances_ok = 1;
    for (int f = FFACE_FAP_FIRST; f <= FFACE_NFAPS; f++) {
        if (opts->skip_unused && opts->unused[f])
            continue;
        set_bit(k->allowed, f);
        k->zz[f] = zz[f];
        if (zz[f] != 0)
            set_bit(k->zz_nz, f);
        k->importance[f] = opts->importance[f];
        importances_ok &= isfinite(opts->importance[f]) && opts->importance[f] >= 0;
    }
    /* The absent-vs-absent degrees only count when neutral FAPs are compared. */
    if (!zz_ok && !opts->skip_neutral)
        return SIMK_REFERENCE;
    k->mode = SIMK_GENERIC;
    if (!with_areas && opts->owa.kind == FFACE_OWA_MEAN)
        k->mode = !opts->weighted ? SIMK_MEAN : importances_ok ? SIMK_WMEAN : SIMK_GENERIC;
    return 0;
}

void simk_view_init(simk_view *v, const simk_ctx *k, const simk_entry *e, const int *fap, const unsigned char *neutral,
                    size_t n, int usable)
{
    memset(v, 0, sizeof *v);
    v->e = e;
    v->ok = usable && n <= FFACE_NFAPS;
    int prev = 0;
    for (size_t i = 0; v->ok && i < n; i++) {
        int f = fap[i];
        if (f < FFACE_FAP_FIRST || f > FFACE_NFAPS || f <= prev || !has_bit(k->allowed, f)) {
            v->ok = 0;
            break;
        }
        set_bit(v->present, f);
        if (!neutral[i])
            set_bit(v->active, f);
        if (e[i].vs_absent != 0)
            set_bit(v->vs_nz, f);
        if (e[i].absent_vs != 0)
            set_bit(v->absent_nz, f);
        v->slot[f] = (unsigned char)i;
        prev = f;
    }
    if (!v->ok)
        memset(v->present, 0, sizeof v->present);
}

simk_entry simk_entry_make(const fface_set *s, double value, double vs_absent, double absent_vs)
{
    simk_entry e;
    memset(&e, 0, sizeof e);
    e.vs_absent = vs_absent;
    e.absent_vs = absent_vs;
    e.lo = s->p[0].x;
    e.hi = s->p[s->n - 1].x;
    e.value = value;
    e.set = s;
    e.n = s->n;
    if (s->n <= SIMK_POINTS)
        memcpy(e.p, s->p, s->n * sizeof *s->p);
    return e;
}

/* The set of e: its own copy (into tmp) when it holds one. */
static inline const fface_set *set_of(const simk_entry *e, fface_set *tmp)
{
    if (e->n > SIMK_POINTS)
        return e->set;
    tmp->n = e->n;
    memcpy(tmp->p, e->p, sizeof e->p);
    return tmp;
}

/* The measure on two carried entries whose supports are not apart (or whose measure is not known to
 * be 0 then), as similarity.c's fap_degree; -1 outside [0,1]. */
static double measure(const simk_ctx *k, const simk_entry *a, const simk_entry *b)
{
    fface_set ta, tb;
    double d = k->greta2007 ? fface_set_membership(set_of(a, &ta), b->value) : k->fn(set_of(a, &ta), set_of(b, &tb));
    return d >= 0.0 && d <= 1.0 ? d : -1.0;
}

/* As fap_degree: 0 when the measure is 0 for supports apart and they are. */
static inline double both_degree(const simk_ctx *k, const simk_entry *a, const simk_entry *b)
{
    if (!k->greta2007 && k->zero_when_apart && (a->hi < b->lo || b->hi < a->lo))
        return 0.0;
    return measure(k, a, b);
}

/* Of the FAPs `both` (word w) carried by a and b, those whose degree is not known to be 0 because
 * the supports are apart. Computed without a branch per FAP: whether two values fall apart is
 * anybody's guess, and a mispredicted branch costs more than the comparison. */
static inline uint64_t not_apart(const simk_ctx *k, const simk_view *a, const simk_view *b, int w, uint64_t both)
{
    if (k->greta2007 || !k->zero_when_apart)
        return both;
    uint64_t keep = 0;
    for (uint64_t m = both; m; m &= m - 1) {
        int f = 64 * w + low_bit(m);
        const simk_entry *x = &a->e[a->slot[f]], *y = &b->e[b->slot[f]];
        uint64_t apart = (uint64_t)(x->hi < y->lo) | (uint64_t)(y->hi < x->lo);
        keep |= (apart ^ 1) << (f & 63);
    }
    return keep;
}

/* The degree of FAP f (bit `bit` of word w) of a pair. */
static inline double degree_of(const simk_ctx *k, const simk_view *a, const simk_view *b, int w, uint64_t bit, int f)
{
    int pa = (a->present[w] & bit) != 0, pb = (b->present[w] & bit) != 0;
    if (pa && pb)
        return both_degree(k, &a->e[a->slot[f]], &b->e[b->slot[f]]);
    if (pa)
        return a->e[a->slot[f]].vs_absent;
    if (pb)
        return b->e[b->slot[f]].absent_vs;
    return k->zz[f];
}

/* The FAPs compared: the non-neutral ones of either (skip_neutral), or every allowed FAP. */
static inline void compared(const simk_ctx *k, const simk_view *a, const simk_view *b, uint64_t *incl)
{
    for (int w = 0; w < SIMK_WORDS; w++)
        incl[w] = k->skip_neutral ? a->active[w] | b->active[w] : k->allowed[w];
}

int simk_degrees(const simk_ctx *k, const simk_view *a, const simk_view *b, double *val, int *fap, size_t *n,
                 size_t *nonzero)
{
    if (!a->ok || !b->ok)
        return SIMK_REFERENCE;
    uint64_t incl[SIMK_WORDS];
    compared(k, a, b, incl);
    size_t m = 0, nz = 0;
    for (int w = 0; w < SIMK_WORDS; w++) {
        nz += bit_count(a->active[w] | b->active[w]);
        for (uint64_t rest = incl[w]; rest; rest &= rest - 1) {
            int f = 64 * w + low_bit(rest);
            double d = degree_of(k, a, b, w, rest & -rest, f);
            if (d < 0)
                return SIMK_REFERENCE;
            val[m] = d;
            fap[m++] = f;
        }
    }
    *n = m;
    *nonzero = nz;
    return 0;
}

/* Sort v[0..m) increasing, p[] along, stably: the order of the OWA's own (insertion) sort. Short
 * vectors (all but the rarest pairs) are sorted by rank: element i goes to the number of elements
 * before it in the stable order (smaller, or equal and earlier), counted without branches, which
 * costs m^2 comparisons but no mispredicted branch (values of a pair come in any order). */
enum { RANK_SORT_MAX = 24 };

static void sort_pairs(double *v, double *p, size_t m)
{
    if (m <= RANK_SORT_MAX) {
        double sv[RANK_SORT_MAX], sp[RANK_SORT_MAX];
        for (size_t i = 0; i < m; i++) {
            size_t r = 0;
            double x = v[i];
            for (size_t j = 0; j < i; j++)
                r += v[j] <= x;
            for (size_t j = i + 1; j < m; j++)
                r += v[j] < x;
            sv[r] = x;
            sp[r] = p[i];
        }
        memcpy(v, sv, m * sizeof *v);
        memcpy(p, sp, m * sizeof *p);
        return;
    }
    for (size_t i = 1; i < m; i++) {
        double x = v[i], y = p[i];
        size_t j = i;
        for (; j > 0 && v[j - 1] > x; j--) {
            v[j] = v[j - 1];
            p[j] = p[j - 1];
        }
        v[j] = x;
        p[j] = y;
    }
}

/* fface_owa_apply_weighted for the mean on n values of which the m non-zero ones are v[] (FAP
 * order), importances p[], total their sum over all n in FAP order. */
static double weighted_mean(double *v, double *p, size_t m, size_t n, double total)
{
    sort_pairs(v, p, m);
    double cum = 0, prev = 0, s = 0;
    for (size_t i = 0; i < m; i++) {
        size_t j = m - 1 - i;   /* the i-th largest */
        cum += p[j];
        double q = i == n - 1 ? 1.0 : cum / total;
        s += (q - prev) * v[j];
        prev = q;
    }
    return s;
}

/* The total importance of the FAPs compared, in FAP order (as the reference sums it), and their
 * number. */
static double total_importance(const simk_ctx *k, const uint64_t *incl, size_t *n)
{
    double total = 0;
    size_t c = 0;
    for (int w = 0; w < SIMK_WORDS; w++)
        for (uint64_t rest = incl[w]; rest; rest &= rest - 1, c++)
            total += k->importance[64 * w + low_bit(rest)];
    *n = c;
    return total;
}

/* The non-zero degrees of a pair in FAP order into v[] (and their importances into p[]); their
 * number, or (size_t)-1 when a measure left [0,1]. The FAPs are taken by kind (carried by one side,
 * by the other, by neither, by both), each kind a loop without branches on the kind, into a table by
 * FAP, then read back in FAP order. */
static size_t nonzero_degrees(const simk_ctx *k, const simk_view *a, const simk_view *b, const uint64_t *incl,
                              double *v, double *p)
{
    double dense[SIMK_WORDS * 64];
    uint64_t keep[SIMK_WORDS];
    for (int w = 0; w < SIMK_WORDS; w++) {
        uint64_t pa = a->present[w], pb = b->present[w], in = incl[w];
        uint64_t only_a = in & pa & ~pb & a->vs_nz[w], only_b = in & ~pa & pb & b->absent_nz[w];
        uint64_t none = in & ~pa & ~pb & k->zz_nz[w], both = in & pa & pb;
        keep[w] = only_a | only_b | none;
        for (uint64_t m = only_a; m; m &= m - 1) {
            int f = 64 * w + low_bit(m);
            dense[f] = a->e[a->slot[f]].vs_absent;
        }
        for (uint64_t m = only_b; m; m &= m - 1) {
            int f = 64 * w + low_bit(m);
            dense[f] = b->e[b->slot[f]].absent_vs;
        }
        for (uint64_t m = none; m; m &= m - 1) {
            int f = 64 * w + low_bit(m);
            dense[f] = k->zz[f];
        }
        for (uint64_t m = not_apart(k, a, b, w, both); m; m &= m - 1) {
            int f = 64 * w + low_bit(m);
            double d = measure(k, &a->e[a->slot[f]], &b->e[b->slot[f]]);
            if (d < 0)
                return (size_t)-1;
            dense[f] = d;
            keep[w] |= (uint64_t)(d != 0) << (f & 63);
        }
    }
    size_t c = 0;
    for (int w = 0; w < SIMK_WORDS; w++)
        for (uint64_t m = keep[w]; m; m &= m - 1, c++) {
            int f = 64 * w + low_bit(m);
            v[c] = dense[f];
            p[c] = k->importance[f];
        }
    return c;
}

int simk_similarity(const simk_ctx *k, const simk_view *a, const simk_view *b, double *result)
{
    if (!a->ok || !b->ok || k->mode == SIMK_GENERIC)
        return SIMK_REFERENCE;
    uint64_t incl[SIMK_WORDS];
    compared(k, a, b, incl);
    double v[FFACE_NFAPS], p[FFACE_NFAPS], r = 1.0;
    if (k->one_fap_shortcut && bit_count(a->active[0] | b->active[0]) + bit_count(a->active[1] | b->active[1]) <= 1) {
        /* The reference computes the degrees before it takes the shortcut: a failing measure fails. */
        if (nonzero_degrees(k, a, b, incl, v, p) == (size_t)-1)
            return SIMK_REFERENCE;
        *result = 1.0;
        return 0;
    }
    size_t m = nonzero_degrees(k, a, b, incl, v, p), n;
    if (m == (size_t)-1)
        return SIMK_REFERENCE;
    if (k->mode == SIMK_MEAN) {
        n = bit_count(incl[0]) + bit_count(incl[1]);
        if (n > 0) {
            double s = 0, w1 = 1.0 / (double)n;
            for (size_t i = 0; i < m; i++)
                s += w1 * v[i];
            r = s;
        }
    } else {
        double total = total_importance(k, incl, &n);
        /* Beyond SIMK_OWA_STABLE_MAX values the OWA sorts with GSL's heapsort, whose order of ties
         * is its own: the reference aggregates those. */
        if (n > SIMK_OWA_STABLE_MAX)
            return SIMK_REFERENCE;
        if (n > 0 && total > 0) {
            if (!isfinite(total))
                return SIMK_REFERENCE;
            r = weighted_mean(v, p, m, n, total);
        }
    }
    r = r < 0 ? 0 : r > 1 ? 1 : r;
    *result = k->round_nearest ? fface_similarity_round(r, k->truncate_decimals)
                               : fface_similarity_truncate(r, k->truncate_decimals);
    return 0;
}
