/* Similarity of facial expressions (paper §5.1, MODEL.md §3): per-FAP measures of comparison on the
 * two expressions' fuzzy sets, aggregated by OWA; per-area restriction; matrices streamed row by row
 * (OpenMP over rows when available); nearest neighbours of a row.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/similarity.h"
#include "base/base.h"
#include "similarity/kernel.h"

#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef FFACE_HAVE_OPENMP
#include <omp.h>
#endif

/* The never-used FAPs of MODEL.md §3 (jaw thrust, eyeballs and pupils, tongue, head, ears, part of
 * the nose and cheeks). The same list is shipped as datasets/unused-faps.txt, which the CLI reads;
 * a unit test keeps the two equal. */
static const char default_unused[] = "14 15 16 23-30 39 40 43-50 63-68";

/* ---- Options ---- */

void fface_simopts_default(fface_simopts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->measure = NULL;
    opts->greta2007 = 0;
    opts->owa.kind = FFACE_OWA_MEAN;
    opts->skip_neutral = 1;
    opts->skip_unused = 1;
    opts->truncate_decimals = 0;
    opts->round_nearest = 0;
    opts->one_fap_shortcut = 0;
    opts->weighted = 0;
    for (int k = 0; k <= FFACE_NFAPS; k++)
        opts->importance[k] = 1.0;
    opts->fuzzifier = NULL;
    /* The built-in table is well formed (a unit test parses it), so this cannot fail. */
    (void)fface_fapset_parse(default_unused, NULL, opts->unused, NULL);
}

int fface_simopts_set_measure(fface_simopts *opts, const char *name, fface_error *err)
{
    if (!opts || !name)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "no measure name given");
    if (strcmp(name, "greta2007") == 0) {
        opts->greta2007 = 1;
        opts->measure = NULL;
        return FFACE_OK;
    }
    const fface_measure *m = fface_measure_lookup(name);
    if (!m) {
        char names[400] = "";
        size_t len = 0;
        for (size_t i = 0; i < fface_measure_count() && len < sizeof names; i++)
            len += (size_t)snprintf(names + len, sizeof names - len, "%s, ", fface_measure_at(i)->name);
        return fface_error_set(err, FFACE_ENOTFOUND, NULL, 0, 0,
                               "unknown measure '%s' (known: %sgreta2007)", name, names);
    }
    opts->greta2007 = 0;
    opts->measure = m;
    return FFACE_OK;
}

/* Read one unsigned decimal number at *p (advancing it); -1 if there is none or it is huge. */
static long read_number(const char **p)
{
    const char *s = *p;
    long v = 0;
    if (*s < '0' || *s > '9')
        return -1;
    while (*s >= '0' && *s <= '9') {
        if (v > 100000)
            return -1;
        v = v * 10 + (*s - '0');
        s++;
    }
    *p = s;
    return v;
}

static int is_separator(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '\n' || c == '#' || c == '\0';
}

int fface_fapset_parse(const char *text, const char *file, unsigned char mask[FFACE_NFAPS + 1],
                       fface_error *err)
{
    unsigned char tmp[FFACE_NFAPS + 1] = {0};
    long line = 1;
    const char *p = text ? text : "";
    while (*p) {
        if (*p == '\n') {
            line++;
            p++;
        } else if (*p == '#') {
            while (*p && *p != '\n')
                p++;
        } else if (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',') {
            p++;
        } else {
            const char *tok = p;
            long lo = read_number(&p), hi = lo;
            if (lo >= 0 && *p == '-') {
                p++;
                hi = read_number(&p);
            }
            if (lo < 0 || hi < 0 || !is_separator(*p)) {
                int len = 0;
                while (!is_separator(tok[len]) && len < 40)
                    len++;
                return fface_error_set(err, FFACE_EPARSE, file, line, 0,
                                       "expected a FAP number or a range A-B, found '%.*s'", len, tok);
            }
            if (lo < 1 || hi > FFACE_NFAPS || hi < lo)
                return fface_error_set(err, FFACE_ERANGE, file, line, 0,
                                       "FAP range %ld-%ld is not within 1..%d in increasing order", lo, hi,
                                       FFACE_NFAPS);
            for (long k = lo; k <= hi; k++)
                tmp[k] = 1;
        }
    }
    memcpy(mask, tmp, sizeof tmp);
    return FFACE_OK;
}

int fface_simopts_load_unused(fface_simopts *opts, const char *path, fface_error *err)
{
    /* A FAP list is a few hundred bytes; 64 KiB is far beyond any sensible one. */
    char *text;
    size_t len;
    int status = base_slurp(path, 65536, &text, &len, err);
    if (status)
        return status;
    if (memchr(text, '\0', len))
        status = fface_error_set(err, FFACE_EPARSE, path, 0, 0, "NUL byte in a FAP list");
    else {
        unsigned char mask[FFACE_NFAPS + 1];
        status = fface_fapset_parse(text, path, mask, err);
        if (status == FFACE_OK)
            memcpy(opts->unused, mask, sizeof mask);
    }
    free(text);
    return status;
}

/* ---- Compared entries ----
 * The pair loop works on a compact view of an expression: per FAP compared, its number, whether it
 * is neutral, its crisp value, the extent of its set and the set itself. For one pair the view is
 * built in the workspace; for a matrix it is built once per expression, so the loop over columns
 * reads one small entry per FAP instead of the library's entries and sets. */

typedef struct entry {
    int fap;
    int neutral;          /* absent or crisp 0 (a given set is never neutral: it is a range) */
    double value;         /* crisp value; the core centre of a given set; 0 for an absent FAP */
    double lo, hi;        /* first and last abscissa of the set: bounds of its support */
    const fface_set *set;
    /* For a matrix, the degrees against the other expression's absent FAP, computed once: this
     * entry as A with the fuzzified 0 as B, and the reverse. Most FAPs of a pair are carried by one
     * expression only, so this spares most measure calls; the values are the same calls' results. */
    int has_absent;
    double d_vs_absent, d_absent_vs;
} entry;

struct fface_sim_workspace {
    fface_owa_workspace *owa;
    int fap[FFACE_NFAPS];          /* FAPs compared by the last collect(), increasing */
    double val[FFACE_NFAPS];       /* their per-FAP degrees */
    size_t nonzero;                /* how many of them are non-zero in either expression */
    double sub[FFACE_NFAPS];       /* the degrees of one area */
    int subfap[FFACE_NFAPS];       /* and their FAPs */
    double imp[FFACE_NFAPS];       /* importances of the values aggregated (weighted options) */
    entry ea[FFACE_NFAPS], eb[FFACE_NFAPS];        /* the views of one pair */
    fface_set sa[FFACE_NFAPS], sb[FFACE_NFAPS];    /* their fuzzified crisp values */
    char msg[256];
};

fface_sim_workspace *fface_sim_workspace_alloc(void)
{
    fface_sim_workspace *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->owa = fface_owa_workspace_alloc(FFACE_NFAPS);
    if (!ws->owa) {
        free(ws);
        return NULL;
    }
    return ws;
}

void fface_sim_workspace_free(fface_sim_workspace *ws)
{
    if (!ws)
        return;
    fface_owa_workspace_free(ws->owa);
    free(ws);
}

const char *fface_sim_workspace_error(const fface_sim_workspace *ws)
{
    return ws ? ws->msg : "";
}

static int ws_fail(fface_sim_workspace *ws, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int ws_fail(fface_sim_workspace *ws, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ws->msg, sizeof ws->msg, fmt, ap);
    va_end(ap);
    return FFACE_EINVAL;
}

static void entry_fill(entry *en, int fap, int neutral, double value, const fface_set *set)
{
    en->fap = fap;
    en->neutral = neutral;
    en->value = value;
    en->lo = set->p[0].x;
    en->hi = set->p[set->n - 1].x;
    en->set = set;
    en->has_absent = 0;
}

/* Whether FAP k can take part at all: a low-level FAP, not left out as never used. */
static int fap_allowed(int k, const fface_simopts *opts)
{
    return k >= FFACE_FAP_FIRST && k <= FFACE_NFAPS && !(opts->skip_unused && opts->unused[k]);
}

/* The view of e into out (FAPs in increasing order); crisp values fuzzified into store. */
static size_t make_entries(const fface_expr *e, const fface_simopts *opts, fface_set *store, entry *out,
                           size_t cap)
{
    size_t n = 0;
    for (size_t k = 0; k < e->n && n < cap; k++) {
        const fface_fapvalue *v = &e->v[k];
        if (!fap_allowed(v->fap, opts))
            continue;
        const fface_set *set = &v->set;
        if (v->kind != FFACE_VALUE_SET) {
            fface_fuzzify(opts->fuzzifier, v->fap, v->value, store);
            set = store++;
        }
        entry_fill(&out[n++], v->fap, v->kind != FFACE_VALUE_SET && v->value == 0.0, v->value, set);
    }
    return n;
}

/* What every pair of one computation shares. */
typedef struct pair_ctx {
    const fface_simopts *opts;
    const entry *zero;          /* NULL, or the entry of an absent FAP for each FAP number */
    fface_measure_fn fn;        /* the per-FAP measure (unused by greta2007) */
    int zero_when_apart;        /* fn is 0 whenever the two supports are apart */
} pair_ctx;

/* Every measure of the fuzzy module's table is built on A∩B (its area, its height or its alpha-cuts),
 * which is empty when the supports are apart: the degree is then exactly 0 and computing it can be
 * skipped. Fuzzified sets are a fifth of a FAP's range wide, so for values uniform over the range
 * (1 - 1/5)^2 = 64 % of pairs are apart. Another measure (one added to the table later, say) is
 * always computed. */
static int zero_when_apart(fface_measure_fn fn)
{
    return fn == fface_resemblance || fn == fface_satisfiability || fn == fface_inclusion ||
           fn == fface_consistency || fn == fface_hamming || fn == fface_alphacut_similarity;
}

static void pair_ctx_init(pair_ctx *c, const fface_simopts *opts, const entry *zero)
{
    c->opts = opts;
    c->zero = zero;
    c->fn = opts->measure ? opts->measure->fn : fface_resemblance;
    c->zero_when_apart = zero_when_apart(c->fn);
}

/* The entry of FAP k for an expression that does not carry it: the fuzzified 0, from the table or
 * built in tmp. */
static const entry *absent(const pair_ctx *c, int k, entry *tmp, fface_set *tmpset)
{
    if (c->zero)
        return &c->zero[k];
    fface_fuzzify(c->opts->fuzzifier, k, 0.0, tmpset);
    entry_fill(tmp, k, 1, 0.0, tmpset);
    return tmp;
}

#if defined(__GNUC__)
#define FFACE_COLD __attribute__((noinline, cold))
#else
#define FFACE_COLD
#endif

/* Failures and rare paths stay out of line, so the hot loop keeps a small frame. */
static FFACE_COLD int out_of_range(const pair_ctx *c, fface_sim_workspace *ws, double d, int k)
{
    return ws_fail(ws, "measure %s gave %g for FAP %d, outside [0,1]",
                   c->opts->greta2007 ? "greta2007" : c->opts->measure ? c->opts->measure->name : "resemblance", d,
                   k);
}

static FFACE_COLD int too_many(fface_sim_workspace *ws)
{
    /* Only a hand-made expression breaking the contract (entries sorted, no FAP twice) gets here. */
    return ws_fail(ws, "more than %d FAPs to compare: an expression's entries are not sorted or repeat a FAP",
                   FFACE_NFAPS);
}

/* The degree of FAP k; FFACE_EINVAL if the measure leaves [0,1]. */
static inline int fap_degree(const entry *a, const entry *b, const pair_ctx *c, fface_sim_workspace *ws,
                             double *out)
{
    double d;
    if (c->opts->greta2007)
        d = fface_set_membership(a->set, b->value);
    else
        d = c->zero_when_apart && (a->hi < b->lo || b->hi < a->lo) ? 0.0 : c->fn(a->set, b->set);
    if (!(d >= 0.0 && d <= 1.0))
        return out_of_range(c, ws, d, a->fap);
    *out = d;
    return FFACE_OK;
}

/* The degree when one side is absent and has no precomputed value: build its entry. */
static FFACE_COLD int degree_with_absent(int k, const entry *a, const entry *b, const pair_ctx *c,
                                         fface_sim_workspace *ws, double *out)
{
    entry ta, tb;
    fface_set sa, sb;
    if (!a)
        a = absent(c, k, &ta, &sa);
    if (!b)
        b = absent(c, k, &tb, &sb);
    return fap_degree(a, b, c, ws, out);
}

/* Compare FAP k given the entries of a and b (NULL = absent) and append the degree. */
static inline int add_fap(int k, const entry *a, const entry *b, const pair_ctx *c, fface_sim_workspace *ws,
                          size_t *n)
{
    int neutral = (!a || a->neutral) && (!b || b->neutral);
    if (c->opts->skip_neutral && neutral)
        return FFACE_OK;
    if (*n == FFACE_NFAPS)
        return too_many(ws);
    ws->nonzero += !neutral;
    int status = FFACE_OK;
    double *d = &ws->val[*n];
    if (a && b)
        status = fap_degree(a, b, c, ws, d);
    else if (a && a->has_absent)
        *d = a->d_vs_absent;
    else if (b && b->has_absent)
        *d = b->d_absent_vs;
    else
        status = degree_with_absent(k, a, b, c, ws, d);
    if (status == FFACE_OK)
        ws->fap[(*n)++] = k;
    return status;
}

/* Fill ws->fap/ws->val with the degrees of the FAPs compared. With skip_neutral the candidates are
 * the union of the two sorted views (a FAP absent in both is neutral in both); without it, every
 * allowed FAP 3..68, the two views being walked alongside. */
static int collect_views(const entry *a, size_t na, const entry *b, size_t nb, const pair_ctx *c,
                         fface_sim_workspace *ws, size_t *n)
{
    ws->msg[0] = '\0';
    *n = 0;
    ws->nonzero = 0;
    size_t i = 0, j = 0;
    int status = FFACE_OK;
    if (c->opts->skip_neutral) {
        while (status == FFACE_OK && (i < na || j < nb)) {
            int ka = i < na ? a[i].fap : FFACE_NFAPS + 1;
            int kb = j < nb ? b[j].fap : FFACE_NFAPS + 1;
            int k = ka < kb ? ka : kb;
            const entry *ea = ka == k ? &a[i++] : NULL;
            const entry *eb = kb == k ? &b[j++] : NULL;
            status = add_fap(k, ea, eb, c, ws, n);
        }
        return status;
    }
    for (int k = FFACE_FAP_FIRST; status == FFACE_OK && k <= FFACE_NFAPS; k++) {
        if (!fap_allowed(k, c->opts))
            continue;
        const entry *ea = i < na && a[i].fap == k ? &a[i++] : NULL;
        const entry *eb = j < nb && b[j].fap == k ? &b[j++] : NULL;
        status = add_fap(k, ea, eb, c, ws, n);
    }
    return status;
}

/* One pair, views built in the workspace, arguments checked. */
static int collect(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                   fface_sim_workspace *ws, size_t *n)
{
    if (!a || !b || !opts || !ws)
        return ws ? ws_fail(ws, "NULL argument") : FFACE_EINVAL;
    if (!opts->fuzzifier)
        return ws_fail(ws, "no fuzzifier in the similarity options");
    pair_ctx c;
    pair_ctx_init(&c, opts, NULL);
    if (a->n > FFACE_NFAPS || b->n > FFACE_NFAPS)
        return ws_fail(ws, "an expression with %zu entries: more than the %d FAPs", a->n > b->n ? a->n : b->n,
                       FFACE_NFAPS);
    size_t na = make_entries(a, opts, ws->sa, ws->ea, FFACE_NFAPS);
    size_t nb = make_entries(b, opts, ws->sb, ws->eb, FFACE_NFAPS);
    return collect_views(ws->ea, na, ws->eb, nb, &c, ws, n);
}

/* The OWA (weighted by the FAPs' importance when the options say so) of n degrees of the FAPs
 * faps[], 1 when there are none (or, weighted, none of any importance); rounded as the options say. */
static int aggregate(const double *values, const int *faps, size_t n, const fface_simopts *opts,
                     fface_sim_workspace *ws, double *result)
{
    double r = 1.0, total = 0;
    int status = FFACE_OK;
    if (opts->weighted)
        for (size_t i = 0; i < n; i++)
            total += ws->imp[i] = opts->importance[faps[i]];
    if (n > 0 && !opts->weighted)
        status = fface_owa_apply(&opts->owa, values, n, ws->owa, &r);
    else if (n > 0 && total > 0)
        status = fface_owa_apply_weighted(&opts->owa, values, ws->imp, n, ws->owa, &r);
    if (status != FFACE_OK)
        return ws_fail(ws, "the OWA cannot aggregate %zu values%s", n,
                       opts->owa.kind == FFACE_OWA_WEIGHTS ? " (its explicit weights are for another number)"
                       : opts->weighted ? " (an importance is negative or not finite)" : "");
    /* A weighted sum with weights 1/n can land an ulp outside [0,1] (n * (1/n) != 1 in binary). */
    r = r < 0 ? 0 : r > 1 ? 1 : r;
    *result = opts->round_nearest ? fface_similarity_round(r, opts->truncate_decimals)
                                  : fface_similarity_truncate(r, opts->truncate_decimals);
    return FFACE_OK;
}

/* The whole face: the aggregate, or 1 by the one-FAP shortcut. */
static int aggregate_face(size_t n, const fface_simopts *opts, fface_sim_workspace *ws, double *result)
{
    if (opts->one_fap_shortcut && ws->nonzero <= 1) {
        *result = 1.0;
        return FFACE_OK;
    }
    return aggregate(ws->val, ws->fap, n, opts, ws, result);
}

int fface_similarity(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                     fface_sim_workspace *ws, double *result)
{
    size_t n;
    int status = collect(a, b, opts, ws, &n);
    if (status != FFACE_OK)
        return status;
    return aggregate_face(n, opts, ws, result);
}

int fface_similarity_faps(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                          fface_sim_workspace *ws, int *faps, double *values, size_t *n)
{
    int status = collect(a, b, opts, ws, n);
    if (status != FFACE_OK)
        return status;
    memcpy(faps, ws->fap, *n * sizeof *faps);
    memcpy(values, ws->val, *n * sizeof *values);
    return FFACE_OK;
}

/* Per-area OWA of the degrees already in ws (from collect). */
static int split_areas(size_t n, const fface_simopts *opts, const fface_areamap *m, fface_sim_workspace *ws,
                       double *per_area)
{
    for (int area = 0; area < m->n_areas; area++) {
        size_t na = 0;
        for (size_t i = 0; i < n; i++)
            if (m->area_of_fap[ws->fap[i]] == area) {
                ws->subfap[na] = ws->fap[i];
                ws->sub[na++] = ws->val[i];
            }
        int status = aggregate(ws->sub, ws->subfap, na, opts, ws, &per_area[area]);
        if (status != FFACE_OK)
            return status;
    }
    return FFACE_OK;
}

int fface_similarity_areas(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                           const fface_areamap *areamap, fface_sim_workspace *ws, double *per_area)
{
    if (!areamap || !per_area || areamap->n_areas < 0 || areamap->n_areas > FFACE_MAX_AREAS)
        return ws ? ws_fail(ws, "no valid area map") : FFACE_EINVAL;
    size_t n;
    int status = collect(a, b, opts, ws, &n);
    if (status != FFACE_OK)
        return status;
    return split_areas(n, opts, areamap, ws, per_area);
}

double fface_similarity_truncate(double x, int decimals)
{
    if (decimals <= 0 || !isfinite(x))
        return x;
    double scale = pow(10.0, decimals);
    double y = x * scale;
    double r = nearbyint(y);
    /* x*scale of a decimal such as 0.3 lands a hair below the integer: that is representation
     * error, not a lower value, so it is not rounded down. */
    if (fabs(y - r) <= 1e-9 * fmax(1.0, fabs(y)))
        return r / scale;
    return floor(y) / scale;
}

double fface_similarity_round(double x, int decimals)
{
    if (decimals <= 0 || !isfinite(x))
        return x;
    double scale = pow(10.0, decimals);
    double y = fabs(x) * scale;
    /* A decimal half such as 0.00005 lands a hair below .5 in binary: count it as the half. */
    double r = floor(y + 0.5 + 1e-9 * fmax(1.0, y));
    return copysign(r / scale, x);
}

/* ---- Formatting ---- */

int fface_similarity_format(double x, int decimals, char *buf, size_t n)
{
    static const double scale[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
    if (decimals < 0)
        decimals = 0;
    double m = fabs(x) * (decimals <= 8 ? scale[decimals] : 0);
    /* Below 1e9 the product is within 2e-7 of the exact |x| * 10^d, so unless the fraction is that
     * close to 1/2 the rounding of the exact value (what printf does) is the rounding of m. */
    if (decimals > 8 || !(m < 1e9) || n < 32 || fabs(m - floor(m) - 0.5) < 1e-6)
        return snprintf(buf, n, "%.*f", decimals, x);
    uint64_t q = (uint64_t)m + (m - floor(m) > 0.5);
    uint64_t unit = (uint64_t)scale[decimals];
    char *p = buf;
    if (signbit(x))
        *p++ = '-';
    char digits[24];
    int nd = 0;
    for (uint64_t ip = q / unit; nd == 0 || ip > 0; ip /= 10)
        digits[nd++] = (char)('0' + ip % 10);
    while (nd > 0)
        *p++ = digits[--nd];
    if (decimals > 0) {
        uint64_t frac = q % unit;
        *p++ = '.';
        for (int i = decimals - 1; i >= 0; i--, frac /= 10)
            p[i] = (char)('0' + frac % 10);
        p += decimals;
    }
    *p = '\0';
    return (int)(p - buf);
}

/* ---- Nearest neighbours ---- */

size_t fface_similarity_nearest(const double *sim, size_t n, size_t k, size_t exclude, size_t *idx)
{
    size_t m = 0;
    for (size_t i = 0; i < n && k > 0; i++) {
        if (i == exclude)
            continue;
        /* Strictly greater to enter or move up: among equal values the earlier index stays ahead. */
        if (m == k && !(sim[i] > sim[idx[m - 1]]))
            continue;
        size_t pos = m < k ? m : k - 1;
        while (pos > 0 && sim[i] > sim[idx[pos - 1]]) {
            idx[pos] = idx[pos - 1];
            pos--;
        }
        idx[pos] = i;
        if (m < k)
            m++;
    }
    return m;
}

/* ---- Matrices ----
 * Rows are handled in blocks: a thread takes a block of rows and runs over the columns once,
 * comparing each column with every row of the block while its view is in cache. The blocks of one
 * chunk are computed in parallel and delivered in order by the calling thread while the next chunk
 * is computed. */

/* Rows per block at most, and blocks per thread in one chunk (computed in parallel, then delivered
 * by the calling thread): enough blocks that dynamic scheduling keeps the threads busy. */
enum { MAX_BLOCK = 16, CHUNK_BLOCKS = 8 };

/* The views of a list of expressions, built once: expression i has count[i] entries from
 * e + offset[i] (offsets count raw entries, so each expression's slots in e and store line up). */
typedef struct views {
    entry *e;
    fface_set *store;
    size_t *offset, *count;
} views;

static void views_free(views *v)
{
    free(v->e);
    free(v->store);
    free(v->offset);
    free(v->count);
    memset(v, 0, sizeof *v);
}

static int views_build(const fface_expr *const *x, size_t n, const fface_simopts *opts, views *v)
{
    size_t total = 0;
    for (size_t i = 0; i < n; i++)
        total += x[i]->n;
    v->e = malloc((total ? total : 1) * sizeof *v->e);
    v->store = malloc((total ? total : 1) * sizeof *v->store);
    v->offset = malloc((n ? n : 1) * sizeof *v->offset);
    v->count = malloc((n ? n : 1) * sizeof *v->count);
    if (!v->e || !v->store || !v->offset || !v->count) {
        views_free(v);
        return FFACE_ENOMEM;
    }
    size_t at = 0;
    for (size_t i = 0; i < n; i++) {
        v->offset[i] = at;
        v->count[i] = make_entries(x[i], opts, v->store + at, v->e + at, x[i]->n);
        at += x[i]->n;
    }
    return FFACE_OK;
}

/* Give every entry of v its degrees against the absent FAP (c->zero). An entry whose measure
 * fails is left without them, so that the pair computes it again and reports the failure. */
static void views_precompute(views *v, size_t n, const pair_ctx *c, fface_sim_workspace *ws)
{
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < v->count[i]; k++) {
            entry *en = v->e + v->offset[i] + k;
            const entry *z = &c->zero[en->fap];
            en->has_absent = fap_degree(en, z, c, ws, &en->d_vs_absent) == FFACE_OK &&
                             fap_degree(z, en, c, ws, &en->d_absent_vs) == FFACE_OK;
        }
}

/* The kernel's views of a list of expressions (kernel.h), built from its reference views. */
typedef struct kviews {
    simk_view *v;
    simk_entry *e;
} kviews;

typedef struct matrix_job {
    const fface_expr *const *rows, *const *cols;
    size_t nrows, ncols, block;
    const fface_simopts *opts;
    const fface_areamap *areamap;
    int n_areas;
    views vr, vc;
    const views *pc;                  /* &vc, or &vr when the columns are the rows */
    pair_ctx ctx;
    entry zero[FFACE_NFAPS + 1];      /* the fuzzified 0 of every FAP */
    fface_set zset[FFACE_NFAPS + 1];
    int kernel;                       /* 1: pairs go through the kernel (the reference when it says so) */
    simk_ctx kctx;
    kviews kr, kc;
    const kviews *kpc;                /* &kc, or &kr when the columns are the rows */
} matrix_job;

static void kviews_free(kviews *k)
{
    free(k->v);
    free(k->e);
    memset(k, 0, sizeof *k);
}

static void job_free(matrix_job *job)
{
    if (!job)
        return;
    views_free(&job->vr);
    views_free(&job->vc);
    kviews_free(&job->kr);
    kviews_free(&job->kc);
    free(job);
}

/* The kernel's view of expression i of v, its entries at out->e + v->offset[i]. */
static void kview_one(const views *v, size_t i, const simk_ctx *k, kviews *out, int *fap, unsigned char *neutral)
{
    const entry *en = v->e + v->offset[i];
    simk_entry *ke = out->e + v->offset[i];
    int usable = 1;
    for (size_t m = 0; m < v->count[i]; m++) {
        ke[m] = simk_entry_make(en[m].set, en[m].value, en[m].d_vs_absent, en[m].d_absent_vs);
        fap[m] = en[m].fap;
        neutral[m] = (unsigned char)en[m].neutral;
        usable &= en[m].has_absent;
    }
    simk_view_init(&out->v[i], k, ke, fap, neutral, v->count[i], usable);
}

/* The kernel's views of the n expressions of v (after views_precompute). */
static int kviews_build(const views *v, size_t n, const simk_ctx *k, kviews *out)
{
    size_t total = 0, most = 1;
    for (size_t i = 0; i < n; i++) {
        total = v->offset[i] + v->count[i] > total ? v->offset[i] + v->count[i] : total;
        most = v->count[i] > most ? v->count[i] : most;
    }
    out->v = malloc((n ? n : 1) * sizeof *out->v);
    out->e = malloc((total ? total : 1) * sizeof *out->e);
    int *fap = malloc(most * sizeof *fap);
    unsigned char *neutral = malloc(most);
    int status = out->v && out->e && fap && neutral ? FFACE_OK : FFACE_ENOMEM;
    for (size_t i = 0; status == FFACE_OK && i < n; i++)
        kview_one(v, i, k, out, fap, neutral);
    free(fap);
    free(neutral);
    if (status != FFACE_OK)
        kviews_free(out);
    return status;
}

/* Turn the kernel on for a job whose views are precomputed: its context (the absent FAPs' degrees
 * against themselves computed here) and the views. Off, silently, when the kernel cannot take the
 * options; FFACE_ENOMEM only when out of memory. */
static int job_kernel(matrix_job *job, fface_sim_workspace *ws)
{
    double zz[FFACE_NFAPS + 1] = {0};
    int zz_ok = 1;
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++)
        if (fap_allowed(k, job->opts))
            zz_ok &= fap_degree(&job->zero[k], &job->zero[k], &job->ctx, ws, &zz[k]) == FFACE_OK;
    ws->msg[0] = '\0';
    if (simk_ctx_init(&job->kctx, job->opts, job->ctx.fn, job->ctx.zero_when_apart, zz, zz_ok, job->n_areas > 0))
        return FFACE_OK;
    int shared = job->pc == &job->vr;
    if (kviews_build(&job->vr, job->nrows, &job->kctx, &job->kr) != FFACE_OK ||
        (!shared && kviews_build(&job->vc, job->ncols, &job->kctx, &job->kc) != FFACE_OK))
        return FFACE_ENOMEM;
    job->kpc = shared ? &job->kr : &job->kc;
    job->kernel = 1;
    return FFACE_OK;
}

/* Pair (i, j) by the kernel: 0 when done (row[j] and its areas written), else the reference must. */
static int kernel_pair(const matrix_job *job, size_t i, size_t j, fface_sim_workspace *ws, double *row)
{
    const simk_view *a = &job->kr.v[i], *b = &job->kpc->v[j];
    if (job->kctx.mode != SIMK_GENERIC && simk_similarity(&job->kctx, a, b, &row[j]) == 0)
        return 0;
    size_t n;
    if (simk_degrees(&job->kctx, a, b, ws->val, ws->fap, &n, &ws->nonzero) != 0)
        return SIMK_REFERENCE;
    ws->msg[0] = '\0';
    int status = aggregate_face(n, job->opts, ws, &row[j]);
    if (status == FFACE_OK && job->n_areas > 0)
        status = split_areas(n, job->opts, job->areamap, ws, row + job->ncols + j * (size_t)job->n_areas);
    return status == FFACE_OK ? 0 : SIMK_REFERENCE;
}

/* Pair (i, j) the reference way (collect_views, aggregate): FFACE_OK or the failure. */
static int reference_pair(const matrix_job *job, size_t i, size_t j, fface_sim_workspace *ws, double *row)
{
    const views *vr = &job->vr, *vc = job->pc;
    size_t n;
    int status = collect_views(vr->e + vr->offset[i], vr->count[i], vc->e + vc->offset[j], vc->count[j], &job->ctx,
                               ws, &n);
    if (status == FFACE_OK)
        status = aggregate_face(n, job->opts, ws, &row[j]);
    if (status == FFACE_OK && job->n_areas > 0)
        status = split_areas(n, job->opts, job->areamap, ws, row + job->ncols + j * (size_t)job->n_areas);
    return status;
}

/* Rows r0 .. r0+nr-1 into buf (row r at buf + r*stride: ncols similarities, then the areas). On
 * failure the failing pair in *bad_row, *bad_col. */
static int compute_block(const matrix_job *job, size_t r0, size_t nr, fface_sim_workspace *ws, double *buf,
                         size_t stride, size_t *bad_row, size_t *bad_col)
{
    for (size_t j = 0; j < job->ncols; j++) {
        for (size_t r = 0; r < nr; r++) {
            size_t i = r0 + r;
            double *row = buf + r * stride;
            if (job->kernel && kernel_pair(job, i, j, ws, row) == 0)
                continue;
            int status = reference_pair(job, i, j, ws, row);
            if (status != FFACE_OK) {
                *bad_row = i;
                *bad_col = j;
                return status;
            }
        }
    }
    return FFACE_OK;
}

static int threads_for(int nthreads, size_t nrows)
{
#ifdef FFACE_HAVE_OPENMP
    int nt = nthreads > 0 ? nthreads : omp_get_max_threads();
#else
    int nt = 1;
    (void)nthreads;
#endif
    if ((size_t)nt > nrows)
        nt = nrows > 0 ? (int)nrows : 1;
    return nt;
}

static int thread_id(void)
{
#ifdef FFACE_HAVE_OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

static int check_matrix_args(const fface_expr *const *rows, size_t nrows, const fface_expr *const *cols,
                             size_t ncols, const fface_simopts *opts, const fface_areamap *areamap,
                             fface_sim_row_fn fn, fface_error *err)
{
    if ((nrows && !rows) || (ncols && !cols) || !opts || !fn)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "similarity matrix: NULL argument");
    if (!opts->fuzzifier)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "no fuzzifier in the similarity options");
    if (areamap && (areamap->n_areas < 0 || areamap->n_areas > FFACE_MAX_AREAS))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "area map with %d areas", areamap->n_areas);
    return FFACE_OK;
}

/* Runs on the calling thread, after the parallel region: report a failed block, or hand its rows to
 * the callback until one returns non-zero. Returns the new overall status. */
static int deliver_block(const matrix_job *job, size_t r0, size_t nr, int block_status, size_t bad_row,
                         size_t bad_col, const char *msg, const double *buf, size_t stride,
                         fface_sim_row_fn fn, void *user, fface_error *err)
{
    if (block_status != FFACE_OK)
        return fface_error_set(err, block_status, NULL, 0, 0, "similarity of '%s' and '%s': %s",
                               job->rows[bad_row]->name ? job->rows[bad_row]->name : "?",
                               job->cols[bad_col]->name ? job->cols[bad_col]->name : "?", msg);
    for (size_t r = 0; r < nr; r++) {
        const double *row = buf + r * stride;
        fface_sim_row out = {r0 + r, job->ncols, row, job->n_areas, job->n_areas ? row + job->ncols : NULL};
        int status = fn(&out, user);
        if (status != 0)
            return status;
    }
    return FFACE_OK;
}

/* How one block of a chunk ended: its status, the failing pair and the workspace's message. */
typedef struct block_result {
    int status;
    size_t bad_row, bad_col;
    char msg[sizeof ((fface_sim_workspace *)0)->msg];
} block_result;

/* Block b0 + k of the chunk at b0 into buf + k * block * stride, its result in res[k]. */
static void compute_one(const matrix_job *job, long long b0, long long k, double *buf, size_t stride,
                        fface_sim_workspace *w, block_result *res)
{
    size_t r0 = (size_t)(b0 + k) * job->block, nr = job->nrows - r0 < job->block ? job->nrows - r0 : job->block;
    block_result *br = &res[k];
    br->status = compute_block(job, r0, nr, w, buf + (size_t)k * job->block * stride, stride, &br->bad_row,
                               &br->bad_col);
    if (br->status != FFACE_OK)
        snprintf(br->msg, sizeof br->msg, "%s", w->msg);
}

/* One chunk of rows: nb blocks from block b0, their values in buf, their results in res. */
typedef struct chunk {
    long long b0, nb;
    double *buf;
    block_result *res;
} chunk;

/* Hand the rows of chunk c to the callback in order (on the calling thread); the new status. */
static int deliver_chunk(const matrix_job *job, const chunk *c, size_t stride, fface_sim_row_fn fn, void *user,
                         fface_error *err)
{
    int status = FFACE_OK;
    for (long long k = 0; status == FFACE_OK && k < c->nb; k++) {
        size_t r0 = (size_t)(c->b0 + k) * job->block, nr = job->nrows - r0 < job->block ? job->nrows - r0 : job->block;
        const block_result *br = &c->res[k];
        status = deliver_block(job, r0, nr, br->status, br->bad_row, br->bad_col, br->msg,
                               c->buf + (size_t)k * job->block * stride, stride, fn, user, err);
    }
    return status;
}

/* Deliver chunk `done` (NULL: none) on the calling thread while the team computes chunk `next`: the
 * calling thread is the team's master, which joins the computation once it has delivered (blocks
 * are taken one at a time, so it takes fewer). Returns the delivery's status. */
static int deliver_and_compute(const matrix_job *job, int nt, const chunk *done, const chunk *next, size_t stride,
                               fface_sim_workspace **ws, fface_sim_row_fn fn, void *user, fface_error *err)
{
    int status = FFACE_OK;
    (void)nt; /* without OpenMP: deliver, then compute, in this thread */
#ifdef FFACE_HAVE_OPENMP
#pragma omp parallel num_threads(nt) if (nt > 1)
#endif
    {
#ifdef FFACE_HAVE_OPENMP
#pragma omp master
#endif
        if (done)
            status = deliver_chunk(job, done, stride, fn, user, err);
#ifdef FFACE_HAVE_OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
        for (long long k = 0; k < next->nb; k++)
            compute_one(job, next->b0, k, next->buf, stride, ws[thread_id()], next->res);
    }
    return status;
}

/* The rows in chunks of CHUNK_BLOCKS blocks per thread, delivered in order by the calling thread,
 * so the callback never runs on a worker thread (a binding's callback, Python's through cffi, may
 * only run on the thread that called). Two chunk buffers: while the calling thread delivers one
 * chunk, the others compute the next (writing the rows out no longer leaves the workers idle). A
 * failed block or a callback's non-zero value stops: no row after it is delivered and no chunk
 * after the one being computed is started. */
static int run_blocks(const matrix_job *job, int nt, double *buf[2], size_t stride, fface_sim_workspace **ws,
                      block_result *res[2], fface_sim_row_fn fn, void *user, fface_error *err)
{
    const long long nblocks = (long long)((job->nrows + job->block - 1) / job->block);
    const long long per_chunk = (long long)CHUNK_BLOCKS * nt;
    int status = FFACE_OK;
    chunk c[2];
    for (long long b0 = 0, i = 0; status == FFACE_OK && b0 < nblocks + per_chunk; b0 += per_chunk, i ^= 1) {
        chunk *next = &c[i], *done = b0 > 0 ? &c[i ^ 1] : NULL;
        *next = (chunk){b0, b0 < nblocks ? (nblocks - b0 < per_chunk ? nblocks - b0 : per_chunk) : 0, buf[i], res[i]};
        status = deliver_and_compute(job, nt, done, next, stride, ws, fn, user, err);
    }
    return status;
}

/* The job of a matrix: views built once (the columns share the rows' when they are the same list),
 * the absent FAPs' entries, the block size. */
static matrix_job *job_alloc(const fface_expr *const *rows, size_t nrows, const fface_expr *const *cols,
                             size_t ncols, const fface_simopts *opts, const fface_areamap *areamap, int nt)
{
    matrix_job *job = calloc(1, sizeof *job);
    if (!job)
        return NULL;
    job->rows = rows;
    job->cols = cols;
    job->nrows = nrows;
    job->ncols = ncols;
    job->opts = opts;
    job->areamap = areamap;
    job->n_areas = areamap ? areamap->n_areas : 0;
    /* Four blocks per thread at least, so the last ones do not leave a thread idle for long. */
    job->block = nrows / (4 * (size_t)nt);
    job->block = job->block < 1 ? 1 : job->block > MAX_BLOCK ? MAX_BLOCK : job->block;
    for (int k = 0; k <= FFACE_NFAPS; k++) {
        fface_fuzzify(opts->fuzzifier, k, 0.0, &job->zset[k]);
        entry_fill(&job->zero[k], k, 1, 0.0, &job->zset[k]);
    }
    pair_ctx_init(&job->ctx, opts, job->zero);
    int shared = rows == cols && nrows == ncols;
    if (views_build(rows, nrows, opts, &job->vr) != FFACE_OK ||
        (!shared && views_build(cols, ncols, opts, &job->vc) != FFACE_OK)) {
        job_free(job);
        return NULL;
    }
    job->pc = shared ? &job->vr : &job->vc;
    return job;
}

int fface_similarity_matrix(const fface_expr *const *rows, size_t nrows, const fface_expr *const *cols,
                            size_t ncols, const fface_simopts *opts, const fface_areamap *areamap,
                            int nthreads, fface_sim_row_fn fn, void *user, fface_error *err)
{
    int status = check_matrix_args(rows, nrows, cols, ncols, opts, areamap, fn, err);
    if (status != FFACE_OK || nrows == 0)
        return status;
    int nt = threads_for(nthreads, nrows);
    matrix_job *job = job_alloc(rows, nrows, cols, ncols, opts, areamap, nt);
    size_t stride = ncols * (1 + (size_t)(areamap ? areamap->n_areas : 0));
    size_t per_block = (stride ? stride : 1) * (job ? job->block : 1);
    size_t nchunk = (size_t)CHUNK_BLOCKS * (size_t)nt;
    double *buf = malloc(2 * per_block * nchunk * sizeof *buf);
    block_result *res = calloc(2 * nchunk, sizeof *res);
    double *bufs[2] = {buf, buf ? buf + per_block * nchunk : NULL};
    block_result *ress[2] = {res, res ? res + nchunk : NULL};
    fface_sim_workspace **ws = calloc((size_t)nt, sizeof *ws);
    int ok = job && buf && res && ws;
    for (int t = 0; ok && t < nt; t++)
        ok = (ws[t] = fface_sim_workspace_alloc()) != NULL;
    if (ok) {
        views_precompute(&job->vr, nrows, &job->ctx, ws[0]);
        if (job->pc != &job->vr)
            views_precompute(&job->vc, ncols, &job->ctx, ws[0]);
        status = job_kernel(job, ws[0]);
        if (status == FFACE_OK)
            status = run_blocks(job, nt, bufs, stride, ws, ress, fn, user, err);
        else
            status = fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory for a similarity matrix");
    } else {
        status = fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory for a similarity matrix");
    }
    for (int t = 0; ws && t < nt; t++)
        fface_sim_workspace_free(ws[t]);
    free(ws);
    free(res);
    free(buf);
    job_free(job);
    return status;
}
