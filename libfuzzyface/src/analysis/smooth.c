/* Smoothing of action-unit series over time with GSL's moving-window filters (gsl_filter_gaussian,
 * gsl_filter_median), one run of present frames at a time, so a missing frame is never averaged
 * into a present one. SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_filter.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_vector.h>

void fface_smooth_opts_default(fface_smooth_opts *opts)
{
    opts->kind = FFACE_SMOOTH_GAUSSIAN;
    opts->window = 0.3;
    opts->alpha = 3.0;
}

const char *fface_smooth_kind_name(fface_smooth_kind kind)
{
    static const char *const names[] = {"none", "gaussian", "median"};
    return (unsigned)kind < 3 ? names[kind] : NULL;
}

int fface_smooth_kind_parse(const char *name, fface_smooth_kind *kind)
{
    for (int k = FFACE_SMOOTH_NONE; k <= FFACE_SMOOTH_MEDIAN; k++)
        if (name && strcmp(name, fface_smooth_kind_name((fface_smooth_kind)k)) == 0) {
            *kind = (fface_smooth_kind)k;
            return FFACE_OK;
        }
    return FFACE_ENOTFOUND;
}

size_t fface_smooth_kernel(double window, double fps)
{
    if (!(fps > 0) || !(window > 0) || !isfinite(window * fps))
        return 1;
    double frames = window * fps;
    if (frames > 1e6)
        frames = 1e6;
    /* The odd integer nearest window * fps: 2m + 1 with m = round((frames - 1) / 2). */
    double m = floor((frames - 1) / 2 + 0.5);   /* >= 0: frames > 0 */
    return 2 * (size_t)m + 1;
}

/* Both GSL workspaces of one kernel size, whichever the kind uses. */
typedef struct filter {
    fface_smooth_kind kind;
    double alpha;
    gsl_filter_gaussian_workspace *gauss;
    gsl_filter_median_workspace *median;
    gsl_vector *x, *y;   /* one run of one column */
} filter;

static void filter_free(filter *f)
{
    if (f->gauss)
        gsl_filter_gaussian_free(f->gauss);
    if (f->median)
        gsl_filter_median_free(f->median);
    if (f->x)
        gsl_vector_free(f->x);
    if (f->y)
        gsl_vector_free(f->y);
}

static int filter_alloc(filter *f, const fface_smooth_opts *o, size_t k, size_t longest)
{
    memset(f, 0, sizeof *f);
    f->kind = o->kind;
    f->alpha = o->alpha;
    if (o->kind == FFACE_SMOOTH_GAUSSIAN)
        f->gauss = gsl_filter_gaussian_alloc(k);
    else
        f->median = gsl_filter_median_alloc(k);
    f->x = gsl_vector_alloc(longest);
    f->y = gsl_vector_alloc(longest);
    return (f->gauss || f->median) && f->x && f->y ? FFACE_OK : FFACE_ENOMEM;
}

/* Filter frames [t0, t1) of column j. */
static int filter_run(filter *f, fface_au_series *s, size_t j, size_t t0, size_t t1)
{
    size_t n = t1 - t0;
    gsl_vector_view x = gsl_vector_subvector(f->x, 0, n), y = gsl_vector_subvector(f->y, 0, n);
    for (size_t t = t0; t < t1; t++)
        gsl_vector_set(&x.vector, t - t0, s->intensity[t * s->n_aus + j]);
    int rc = f->kind == FFACE_SMOOTH_GAUSSIAN
                 ? gsl_filter_gaussian(GSL_FILTER_END_PADVALUE, f->alpha, 0, &x.vector, &y.vector, f->gauss)
                 : gsl_filter_median(GSL_FILTER_END_PADVALUE, &x.vector, &y.vector, f->median);
    if (rc != GSL_SUCCESS)
        return FFACE_EINVAL;
    for (size_t t = t0; t < t1; t++) {
        double v = gsl_vector_get(&y.vector, t - t0);
        s->intensity[t * s->n_aus + j] = v < 0 ? 0 : v > 1 ? 1 : v;   /* rounding only */
    }
    return FFACE_OK;
}

/* End of the run of present, consecutive frames starting at t0 (present). */
static size_t run_end(const fface_au_series *s, size_t t0)
{
    size_t t = t0 + 1;
    while (t < s->n_frames && s->status[t] == FFACE_AU_FRAME_OK && s->frame[t] == s->frame[t - 1] + 1)
        t++;
    return t;
}

static size_t longest_run(const fface_au_series *s)
{
    size_t best = 0;
    for (size_t t = 0; t < s->n_frames;) {
        if (s->status[t] != FFACE_AU_FRAME_OK) {
            t++;
            continue;
        }
        size_t e = run_end(s, t);
        best = e - t > best ? e - t : best;
        t = e;
    }
    return best;
}

int fface_analysis_smooth(fface_au_series *s, const fface_smooth_opts *opts, fface_error *err)
{
    if (!s || !opts || !(opts->window >= 0) || !isfinite(opts->window) ||
        (opts->kind == FFACE_SMOOTH_GAUSSIAN && !(opts->alpha > 0 && isfinite(opts->alpha))) ||
        (unsigned)opts->kind > FFACE_SMOOTH_MEDIAN)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "smoothing: invalid options (window >= 0 s, alpha > 0, a known filter)");
    size_t k = fface_smooth_kernel(opts->window, s->fps);
    size_t longest = longest_run(s);
    if (opts->kind == FFACE_SMOOTH_NONE || k == 1 || longest < 2)
        return FFACE_OK;
    filter f;
    int rc = filter_alloc(&f, opts, k, longest);
    for (size_t t = 0; rc == FFACE_OK && t < s->n_frames;) {
        if (s->status[t] != FFACE_AU_FRAME_OK) {
            t++;
            continue;
        }
        size_t e = run_end(s, t);
        for (size_t j = 0; rc == FFACE_OK && j < s->n_aus; j++)
            rc = filter_run(&f, s, j, t, e);
        t = e;
    }
    filter_free(&f);
    if (rc == FFACE_ENOMEM)
        return fface_error_set(err, rc, NULL, 0, 0, "out of memory");
    return rc ? fface_error_set(err, rc, NULL, 0, 0, "smoothing: the GSL filter failed") : FFACE_OK;
}

/* ---- resting level ---- */

int fface_analysis_baseline(fface_au_series *s, double from, double to, double *baseline, fface_error *err)
{
    if (!s || isnan(from) || isnan(to) || from > to)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "baseline: invalid window");
    double *v = malloc((s->n_frames ? s->n_frames : 1) * sizeof *v);
    if (!v)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    int rc = FFACE_OK;
    for (size_t j = 0; rc == FFACE_OK && j < s->n_aus; j++) {
        size_t n = 0;
        for (size_t t = 0; t < s->n_frames; t++)
            if (s->status[t] == FFACE_AU_FRAME_OK && s->time[t] >= from && s->time[t] <= to)
                v[n++] = s->intensity[t * s->n_aus + j];
        if (n == 0) {
            rc = fface_error_set(err, FFACE_ENOTFOUND, NULL, 0, 0,
                                 "baseline: no present frame between %g and %g s", from, to);
            break;
        }
        gsl_sort(v, 1, n);
        double level = gsl_stats_median_from_sorted_data(v, 1, n);
        if (baseline)
            baseline[j] = level;
        for (size_t t = 0; t < s->n_frames; t++)
            if (s->status[t] == FFACE_AU_FRAME_OK) {
                double x = s->intensity[t * s->n_aus + j] - level;
                s->intensity[t * s->n_aus + j] = x > 0 ? x : 0;
            }
    }
    free(v);
    return rc;
}
