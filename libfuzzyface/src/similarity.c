/* Similarity of facial expressions (paper §5.1, MODEL.md §3): per-FAP measures of comparison on the
 * two expressions' fuzzy sets, aggregated by OWA; per-area restriction; matrices streamed row by row
 * (OpenMP over rows when available); nearest neighbours of a row.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/similarity.h"

#include <errno.h>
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

struct fface_sim_workspace {
    fface_owa_workspace *owa;
    int fap[FFACE_NFAPS];        /* FAPs compared by the last collect(), increasing */
    double val[FFACE_NFAPS];     /* their per-FAP degrees */
    double sub[FFACE_NFAPS];     /* the degrees of one area */
    char msg[256];
};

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
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open: %s", strerror(errno));
    /* A FAP list is a few hundred bytes; 64 KiB is far beyond any sensible one. */
    enum { LIMIT = 65536 };
    char *text = malloc(LIMIT + 1);
    if (!text) {
        fclose(fp);
        return fface_error_set(err, FFACE_ENOMEM, path, 0, 0, "out of memory");
    }
    size_t len = fread(text, 1, LIMIT + 1, fp);
    int bad = ferror(fp);
    fclose(fp);
    int status;
    if (bad)
        status = fface_error_set(err, FFACE_EIO, path, 0, 0, "read error");
    else if (len > LIMIT)
        status = fface_error_set(err, FFACE_ERANGE, path, 0, 0, "file larger than %d bytes", LIMIT);
    else if (memchr(text, '\0', len))
        status = fface_error_set(err, FFACE_EPARSE, path, 0, 0, "NUL byte in a FAP list");
    else {
        unsigned char mask[FFACE_NFAPS + 1];
        text[len] = '\0';
        status = fface_fapset_parse(text, path, mask, err);
        if (status == FFACE_OK)
            memcpy(opts->unused, mask, sizeof mask);
    }
    free(text);
    return status;
}

/* ---- Workspace ---- */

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

/* ---- One pair ---- */

/* A FAP whose value is 0 in an expression: absent, or a crisp 0. A given set is never neutral: it
 * stands for a range of plausible values. */
static int is_neutral(const fface_fapvalue *v)
{
    return !v || (v->kind == FFACE_VALUE_CRISP && v->value == 0.0);
}

/* The set an expression contributes for FAP k (v = its entry, NULL if it does not carry k). */
static const fface_set *set_of(const fface_fapvalue *v, int k, const fface_fuzzifier *fz, fface_set *tmp)
{
    if (v && v->kind == FFACE_VALUE_SET)
        return &v->set;
    fface_fuzzify(fz, k, v ? v->value : 0.0, tmp);
    return tmp;
}

/* The degree of FAP k; FFACE_EINVAL if the measure leaves [0,1]. */
static int fap_degree(const fface_fapvalue *va, const fface_fapvalue *vb, int k, const fface_simopts *opts,
                      fface_sim_workspace *ws, double *out)
{
    fface_set ta, tb;
    const fface_set *sa = set_of(va, k, opts->fuzzifier, &ta);
    double d;
    if (opts->greta2007) {
        d = fface_set_membership(sa, vb ? vb->value : 0.0);
    } else {
        const fface_set *sb = set_of(vb, k, opts->fuzzifier, &tb);
        d = opts->measure ? opts->measure->fn(sa, sb) : fface_resemblance(sa, sb);
    }
    if (!(d >= 0.0 && d <= 1.0))
        return ws_fail(ws, "measure %s gave %g for FAP %d, outside [0,1]",
                       opts->greta2007 ? "greta2007" : opts->measure ? opts->measure->name : "resemblance",
                       d, k);
    *out = d;
    return FFACE_OK;
}

/* Whether FAP k takes part, given the two entries (NULL = absent). */
static int compared(int k, const fface_fapvalue *va, const fface_fapvalue *vb, const fface_simopts *opts)
{
    if (k < FFACE_FAP_FIRST || k > FFACE_NFAPS)
        return 0;
    if (opts->skip_unused && opts->unused[k])
        return 0;
    return !(opts->skip_neutral && is_neutral(va) && is_neutral(vb));
}

static int add_fap(const fface_fapvalue *va, const fface_fapvalue *vb, int k, const fface_simopts *opts,
                   fface_sim_workspace *ws, size_t *n)
{
    if (!compared(k, va, vb, opts))
        return FFACE_OK;
    int status = fap_degree(va, vb, k, opts, ws, &ws->val[*n]);
    if (status == FFACE_OK)
        ws->fap[(*n)++] = k;
    return status;
}

/* Fill ws->fap/ws->val with the degrees of the FAPs compared. With skip_neutral the candidates are
 * the union of the two sorted sparse lists (a FAP absent in both is neutral in both); without it,
 * every FAP 3..68, the two lists being walked alongside. */
static int collect(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                   fface_sim_workspace *ws, size_t *n)
{
    if (!a || !b || !opts || !ws)
        return ws ? ws_fail(ws, "NULL argument") : FFACE_EINVAL;
    if (!opts->fuzzifier)
        return ws_fail(ws, "no fuzzifier in the similarity options");
    ws->msg[0] = '\0';
    *n = 0;
    size_t i = 0, j = 0;
    int status = FFACE_OK;
    if (opts->skip_neutral) {
        while (status == FFACE_OK && (i < a->n || j < b->n)) {
            int ka = i < a->n ? a->v[i].fap : FFACE_NFAPS + 1;
            int kb = j < b->n ? b->v[j].fap : FFACE_NFAPS + 1;
            int k = ka < kb ? ka : kb;
            const fface_fapvalue *va = ka == k ? &a->v[i++] : NULL;
            const fface_fapvalue *vb = kb == k ? &b->v[j++] : NULL;
            status = add_fap(va, vb, k, opts, ws, n);
        }
    } else {
        for (int k = FFACE_FAP_FIRST; status == FFACE_OK && k <= FFACE_NFAPS; k++) {
            while (i < a->n && a->v[i].fap < k)
                i++;
            while (j < b->n && b->v[j].fap < k)
                j++;
            const fface_fapvalue *va = i < a->n && a->v[i].fap == k ? &a->v[i] : NULL;
            const fface_fapvalue *vb = j < b->n && b->v[j].fap == k ? &b->v[j] : NULL;
            status = add_fap(va, vb, k, opts, ws, n);
        }
    }
    return status;
}

/* OWA of n degrees, 1 when there are none; truncated as the options say. */
static int aggregate(const double *values, size_t n, const fface_simopts *opts, fface_sim_workspace *ws,
                     double *result)
{
    double r = 1.0;
    if (n > 0 && fface_owa_apply(&opts->owa, values, n, ws->owa, &r) != FFACE_OK)
        return ws_fail(ws, "the OWA cannot aggregate %zu values%s", n,
                       opts->owa.kind == FFACE_OWA_WEIGHTS ? " (its explicit weights are for another number)" : "");
    /* A weighted sum with weights 1/n can land an ulp outside [0,1] (n * (1/n) != 1 in binary). */
    r = r < 0 ? 0 : r > 1 ? 1 : r;
    *result = fface_similarity_truncate(r, opts->truncate_decimals);
    return FFACE_OK;
}

int fface_similarity(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                     fface_sim_workspace *ws, double *result)
{
    size_t n;
    int status = collect(a, b, opts, ws, &n);
    if (status != FFACE_OK)
        return status;
    return aggregate(ws->val, n, opts, ws, result);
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
            if (m->area_of_fap[ws->fap[i]] == area)
                ws->sub[na++] = ws->val[i];
        int status = aggregate(ws->sub, na, opts, ws, &per_area[area]);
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

/* ---- Matrices ---- */

typedef struct matrix_job {
    const fface_expr *const *rows, *const *cols;
    size_t ncols;
    const fface_simopts *opts;
    const fface_areamap *areamap;
    int n_areas;
} matrix_job;

/* Row i into sim (and areas); on failure the failing column in *bad_col. */
static int compute_row(const matrix_job *job, size_t i, fface_sim_workspace *ws, double *sim, double *areas,
                       size_t *bad_col)
{
    for (size_t j = 0; j < job->ncols; j++) {
        size_t n;
        int status = collect(job->rows[i], job->cols[j], job->opts, ws, &n);
        if (status == FFACE_OK)
            status = aggregate(ws->val, n, job->opts, ws, &sim[j]);
        if (status == FFACE_OK && job->n_areas > 0)
            status = split_areas(n, job->opts, job->areamap, ws, &areas[j * (size_t)job->n_areas]);
        if (status != FFACE_OK) {
            *bad_col = j;
            return status;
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

/* Runs inside the ordered section (one row at a time, in row order): report a failed row or hand a
 * finished one to the callback. Returns the new overall status. */
static int deliver_row(const matrix_job *job, size_t i, int row_status, size_t bad_col,
                       const fface_sim_workspace *ws, const double *sim, const double *areas,
                       fface_sim_row_fn fn, void *user, fface_error *err)
{
    if (row_status != FFACE_OK)
        return fface_error_set(err, row_status, NULL, 0, 0, "similarity of '%s' and '%s': %s",
                               job->rows[i]->name ? job->rows[i]->name : "?",
                               job->cols[bad_col]->name ? job->cols[bad_col]->name : "?", ws->msg);
    fface_sim_row row = {i, job->ncols, sim, job->n_areas, job->n_areas ? areas : NULL};
    return fn(&row, user);
}

/* Rows go to threads one at a time; the ordered section delivers them in order, so at most one row
 * per thread is held. Once the status is set, the remaining rows are skipped. */
static int run_rows(const matrix_job *job, size_t nrows, int nt, double *buf, size_t stride,
                    fface_sim_workspace **ws, fface_sim_row_fn fn, void *user, fface_error *err)
{
    int status = FFACE_OK;
    const size_t ncols = job->ncols;
    (void)nt; /* without OpenMP the rows run in this thread */
#ifdef FFACE_HAVE_OPENMP
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1) ordered if (nt > 1)
#endif
    for (long long i = 0; i < (long long)nrows; i++) {
        int current;
#ifdef FFACE_HAVE_OPENMP
#pragma omp atomic read
#endif
        current = status;
        int t = thread_id();
        double *sim = buf + stride * (size_t)t;
        size_t bad_col = 0;
        int row_status = current ? current : compute_row(job, (size_t)i, ws[t], sim, sim + ncols, &bad_col);
#ifdef FFACE_HAVE_OPENMP
#pragma omp ordered
#endif
        {
            if (status == FFACE_OK) {
#ifdef FFACE_HAVE_OPENMP
#pragma omp atomic write
#endif
                status = deliver_row(job, (size_t)i, row_status, bad_col, ws[t], sim, sim + ncols, fn, user, err);
            }
        }
    }
    return status;
}

int fface_similarity_matrix(const fface_expr *const *rows, size_t nrows, const fface_expr *const *cols,
                            size_t ncols, const fface_simopts *opts, const fface_areamap *areamap,
                            int nthreads, fface_sim_row_fn fn, void *user, fface_error *err)
{
    int status = check_matrix_args(rows, nrows, cols, ncols, opts, areamap, fn, err);
    if (status != FFACE_OK)
        return status;
    matrix_job job = {rows, cols, ncols, opts, areamap, areamap ? areamap->n_areas : 0};
    int nt = threads_for(nthreads, nrows);
    size_t stride = ncols * (1 + (size_t)job.n_areas);
    double *buf = malloc((stride ? stride : 1) * (size_t)nt * sizeof *buf);
    fface_sim_workspace **ws = calloc((size_t)nt, sizeof *ws);
    int ok = buf && ws;
    for (int t = 0; ok && t < nt; t++)
        ok = (ws[t] = fface_sim_workspace_alloc()) != NULL;
    if (ok)
        status = run_rows(&job, nrows, nt, buf, stride, ws, fn, user, err);
    else
        status = fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory for a similarity matrix");
    for (int t = 0; ws && t < nt; t++)
        fface_sim_workspace_free(ws[t]);
    free(ws);
    free(buf);
    return status;
}
