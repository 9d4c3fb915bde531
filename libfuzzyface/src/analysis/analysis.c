/* Similarity of every frame of a recorded face to a library, streamed in blocks of frames through
 * fface_similarity_matrix (parallel, bit-exact with fface_similarity), and the episodes found in it.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/base.h"

#define DEFAULT_BLOCK 4096

void fface_analysis_opts_default(fface_analysis_opts *opts)
{
    opts->nearest = 3;
    opts->threshold = 0.1;
    opts->min_duration = 0.2;
    opts->no_episode = NULL;
    opts->nthreads = 0;
    opts->block = 0;
}

void fface_analysis_free(fface_analysis *a)
{
    if (a)
        BASE_FREE(a->sim, a->nearest, a->nearest_areas, a->episode, a);
}

/* State of one run, shared with the matrix's row callback. */
typedef struct run_state {
    fface_analysis *a;
    const size_t *frame_of_row;   /* series frame index of each row of the current block */
    const fface_expr *const *rows;/* the frame faces of the current block */
    const fface_simopts *opts;
    fface_sim_workspace *ws;      /* for the areas of the nearest (the callback runs on one thread) */
    size_t *idx;                  /* scratch for the nearest indices */
    int status;                   /* a failed area computation (the matrix returns the callback's value) */
} run_state;

/* The matrix computes the overall similarities only; the areas are computed here for the K nearest
 * expressions of each frame, the only ones kept (K of the library's n pairs per frame: with 100
 * expressions and 8 areas this is a fifth of the work saved). fface_similarity_areas gives the same
 * values as the matrix would, bit for bit. */
static int store_row(const fface_sim_row *row, void *user)
{
    run_state *st = user;
    fface_analysis *a = st->a;
    size_t t = st->frame_of_row[row->row];
    memcpy(a->sim + t * a->n_expr, row->sim, a->n_expr * sizeof(double));
    size_t got = fface_similarity_nearest(row->sim, a->n_expr, a->k, (size_t)-1, st->idx);
    for (size_t i = 0; i < a->k; i++) {
        a->nearest[t * a->k + i] = i < got ? st->idx[i] : (size_t)-1;
        if (a->nearest_areas && i < got) {
            int rc = fface_similarity_areas(st->rows[row->row], &a->lib->expr[st->idx[i]], st->opts, a->areas, st->ws,
                                            a->nearest_areas + (t * a->k + i) * a->n_areas);
            if (rc != FFACE_OK)
                return st->status = rc;
        }
    }
    return 0;
}

static fface_analysis *analysis_alloc(const fface_au_series *s, const fface_library *lib,
                                      const fface_areamap *areas, size_t k)
{
    fface_analysis *a = calloc(1, sizeof *a);
    if (!a)
        return NULL;
    a->n_frames = s->n_frames;
    a->n_expr = lib->n;
    a->n_areas = areas ? (size_t)areas->n_areas : 0;
    a->k = k;
    a->lib = lib;
    a->areas = areas;
    size_t nf = s->n_frames ? s->n_frames : 1;
    a->sim = malloc(nf * a->n_expr * sizeof *a->sim);
    a->nearest = malloc(nf * k * sizeof *a->nearest);
    if (areas)
        a->nearest_areas = malloc(nf * k * a->n_areas * sizeof *a->nearest_areas);
    if (!a->sim || !a->nearest || (areas && !a->nearest_areas)) {
        fface_analysis_free(a);
        return NULL;
    }
    for (size_t i = 0; i < s->n_frames * a->n_expr; i++)
        a->sim[i] = NAN;
    for (size_t i = 0; i < s->n_frames * k; i++)
        a->nearest[i] = (size_t)-1;
    for (size_t i = 0; a->nearest_areas && i < s->n_frames * k * a->n_areas; i++)
        a->nearest_areas[i] = NAN;
    return a;
}

/* The expressions of one block: `block` of them, initialised once and refilled by the callback. */
typedef struct block_buf {
    size_t cap;
    fface_expr *expr;
    const fface_expr **rows;
    const fface_expr **cols;
    size_t *frame_of_row;
} block_buf;

static void block_free(block_buf *b)
{
    for (size_t i = 0; b->expr && i < b->cap; i++)
        fface_expr_free(&b->expr[i]);
    BASE_FREE(b->expr, b->rows, b->cols, b->frame_of_row);
}

static int block_alloc(block_buf *b, size_t cap, const fface_library *lib)
{
    memset(b, 0, sizeof *b);
    b->expr = calloc(cap, sizeof *b->expr);
    b->rows = malloc(cap * sizeof *b->rows);
    b->cols = malloc(lib->n * sizeof *b->cols);
    b->frame_of_row = malloc(cap * sizeof *b->frame_of_row);
    if (!b->expr || !b->rows || !b->cols || !b->frame_of_row)
        return FFACE_ENOMEM;
    b->cap = cap;
    for (size_t i = 0; i < cap; i++)
        if (fface_expr_init(&b->expr[i], "frame") != FFACE_OK)
            return FFACE_ENOMEM;
    for (size_t j = 0; j < lib->n; j++)
        b->cols[j] = &lib->expr[j];
    return FFACE_OK;
}

/* Frames [t0, ...) into the block until it is full or the series ends; returns the next frame. */
static size_t fill_block(block_buf *b, const fface_au_series *s, size_t t0, size_t *nrows,
                         fface_analysis_frame_fn fn, void *user, int *rc, fface_error *err)
{
    size_t t = t0, n = 0;
    *rc = FFACE_OK;
    for (; t < s->n_frames && n < b->cap; t++) {
        if (s->status[t] != FFACE_AU_FRAME_OK)
            continue;
        if ((*rc = fn(t, &b->expr[n], user, err)) != FFACE_OK)
            return t;
        b->rows[n] = &b->expr[n];
        b->frame_of_row[n++] = t;
    }
    *nrows = n;
    return t;
}

static int compare_all(fface_analysis *a, const fface_au_series *s, const fface_simopts *opts_sim,
                       const fface_analysis_opts *opts, fface_analysis_frame_fn fn, void *user, fface_error *err)
{
    block_buf b;
    size_t cap = opts->block ? opts->block : DEFAULT_BLOCK;
    int rc = block_alloc(&b, cap, a->lib);
    run_state st = {a, b.frame_of_row, b.rows, opts_sim, a->areas ? fface_sim_workspace_alloc() : NULL,
                    malloc(a->n_expr * sizeof(size_t)), FFACE_OK};
    if (rc != FFACE_OK || !st.idx || (a->areas && !st.ws))
        rc = fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    for (size_t t = 0; rc == FFACE_OK && t < s->n_frames;) {
        size_t nrows;
        t = fill_block(&b, s, t, &nrows, fn, user, &rc, err);
        if (rc == FFACE_OK && nrows > 0)
            rc = fface_similarity_matrix(b.rows, nrows, b.cols, a->n_expr, opts_sim, NULL, opts->nthreads, store_row,
                                         &st, err);
        if (rc != FFACE_OK && st.status != FFACE_OK)
            rc = fface_error_set(err, st.status, NULL, 0, 0, "similarity per area: %s",
                                 fface_sim_workspace_error(st.ws));
    }
    fface_sim_workspace_free(st.ws);
    free(st.idx);
    block_free(&b);
    return rc;
}

static int find_episodes(fface_analysis *a, const fface_au_series *s, const fface_analysis_opts *opts,
                         fface_error *err)
{
    size_t n = fface_analysis_episodes(s, a->lib, a->sim, a->nearest, a->k, opts, NULL, 0);
    a->episode = calloc(n ? n : 1, sizeof *a->episode);
    if (!a->episode)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    a->n_episodes = fface_analysis_episodes(s, a->lib, a->sim, a->nearest, a->k, opts, a->episode, n);
    return FFACE_OK;
}

int fface_analysis_run(const fface_au_series *s, const fface_library *lib, const fface_simopts *opts_sim,
                       const fface_areamap *areas, const fface_analysis_opts *opts, fface_analysis_frame_fn fn,
                       void *user, fface_analysis **out, fface_error *err)
{
    if (out)
        *out = NULL;
    if (!s || !lib || lib->n == 0 || !opts_sim || !opts_sim->fuzzifier || !opts || !fn || !out ||
        opts->nearest == 0 || !(opts->threshold >= 0 && opts->threshold <= 1) ||
        !(opts->min_duration >= 0 && isfinite(opts->min_duration)))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "analysis: invalid arguments (a non-empty library, nearest >= 1, threshold "
                               "in 0..1, min_duration >= 0, a fuzzifier)");
    size_t k = opts->nearest < lib->n ? opts->nearest : lib->n;
    fface_analysis *a = analysis_alloc(s, lib, areas, k);
    if (!a)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    int rc = compare_all(a, s, opts_sim, opts, fn, user, err);
    if (rc == FFACE_OK)
        rc = find_episodes(a, s, opts, err);
    return BASE_HAND_OVER(rc, out, a, fface_analysis_free);
}
