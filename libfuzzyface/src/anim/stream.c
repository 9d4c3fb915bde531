/* An animation made a window of frames at a time (stream.h): the plan or the BML realisation
 * sampled into a window of cleared frames, the lips blended into a second window of cleared frames
 * and mixed in on the mouth, the window handed out or written to a .fap stream.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/stream.h"

#include <stdlib.h>
#include <string.h>

#define WINDOW_MAX 1000000

struct fface_anim_stream {
    fface_anim_source src;
    long nframes, next;           /* frames in all; the number of the next one to make */
    double fps;
    size_t window;
    fface_fap_frame *frames;      /* the window */
    fface_fap_frame *mouth;       /* the lips' window (NULL without lips) */
    fface_plan_cursor plan_cursor;
    size_t *bml_cursors;          /* one per track of the realisation */
    fface_lips_track *lips;
    fface_lips_cursor lips_cursor;
};

static int check_source(const fface_anim_source *src, size_t window, fface_error *err)
{
    if (!src || (!src->plan && !src->realised))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "animation stream: no plan and no realisation");
    if (window > WINDOW_MAX)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "animation stream: a window of %zu frames is over %d",
                               window, WINDOW_MAX);
    double fps = src->plan ? src->plan->fps : src->realised->fps;
    if (!fface_fap_fps_valid(fps))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "animation stream: %g fps is outside [%g, %g]", fps,
                               FFACE_FAP_FPS_MIN, FFACE_FAP_FPS_MAX);
    if (src->lips && src->nphonemes && !src->phonemes)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "animation stream: no phonemes");
    return FFACE_OK;
}

/* The buffers: the window (and the lips' window), the realisation's cursors. */
static int stream_buffers(fface_anim_stream *s, fface_error *err)
{
    const fface_bml_realised *r = s->src.plan ? NULL : s->src.realised;
    s->frames = calloc(s->window, sizeof *s->frames);
    int ok = s->frames != NULL;
    if (ok && s->src.lips) ok = (s->mouth = calloc(s->window, sizeof *s->mouth)) != NULL;
    if (ok && r) ok = (s->bml_cursors = calloc(r->ntracks ? r->ntracks : 1, sizeof *s->bml_cursors)) != NULL;
    return ok ? FFACE_OK : fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
}

int fface_anim_stream_open(const fface_anim_source *src, size_t window, fface_anim_stream **out, fface_error *err)
{
    *out = NULL;
    int rc = check_source(src, window, err);
    if (rc) return rc;
    fface_anim_stream *s = calloc(1, sizeof *s);
    if (!s) return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    s->src = *src;
    s->fps = src->plan ? src->plan->fps : src->realised->fps;
    s->nframes = src->plan ? src->plan->nframes : src->realised->nframes;
    s->window = window ? window : FFACE_ANIM_WINDOW;
    rc = stream_buffers(s, err);
    if (!rc && src->lips) rc = fface_lips_track_alloc(src->lips, src->phonemes, src->nphonemes, &s->lips, err);
    if (rc) {
        fface_anim_stream_free(s);
        return rc;
    }
    *out = s;
    return FFACE_OK;
}

long fface_anim_stream_nframes(const fface_anim_stream *s) { return s ? s->nframes : 0; }

double fface_anim_stream_fps(const fface_anim_stream *s) { return s ? s->fps : 0; }

/* n cleared frames numbered from first. */
static void clear_window(fface_fap_frame *f, size_t n, long first)
{
    for (size_t i = 0; i < n; i++) {
        fface_fap_frame_clear(&f[i]);
        f[i].number = first + (long)i;
    }
}

int fface_anim_stream_next(fface_anim_stream *s, const fface_fap_frame **frames, size_t *n, fface_error *err)
{
    if (!s || !frames || !n) return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "animation stream: NULL argument");
    long left = s->nframes - s->next;
    size_t k = left < (long)s->window ? (size_t)left : s->window;
    *frames = s->frames;
    *n = 0;
    if (!k) return FFACE_OK;
    clear_window(s->frames, k, s->next);
    int rc = s->src.plan ? fface_plan_sample_frames(s->src.plan, &s->plan_cursor, s->frames, k, err)
                         : fface_bml_sample_frames(s->src.realised, s->bml_cursors, s->frames, k, err);
    if (!rc && s->lips) {
        clear_window(s->mouth, k, s->next);
        rc = fface_lips_track_apply(s->lips, &s->lips_cursor, s->fps, s->mouth, k, err);
        for (size_t i = 0; !rc && i < k; i++) fface_plan_mix_lips(&s->frames[i], &s->mouth[i]);
    }
    if (rc) return rc;
    s->next += (long)k;
    *n = k;
    return FFACE_OK;
}

void fface_anim_stream_free(fface_anim_stream *s)
{
    if (!s) return;
    fface_lips_track_free(s->lips);
    free(s->bml_cursors);
    free(s->mouth);
    free(s->frames);
    free(s);
}

int fface_anim_write_fap(const fface_anim_source *src, const char *name, size_t window, FILE *fp, fface_error *err)
{
    fface_anim_stream *s;
    int rc = fface_anim_stream_open(src, window, &s, err);
    if (rc) return rc;
    fface_fap_writer *w = NULL;
    rc = fface_fap_writer_open(fp, name, s->fps, s->nframes, &w, err);
    const fface_fap_frame *frames;
    size_t n = 1;
    while (!rc && n) {
        rc = fface_anim_stream_next(s, &frames, &n, err);
        for (size_t i = 0; !rc && i < n; i++) rc = fface_fap_writer_frame(w, &frames[i], err);
    }
    fface_anim_stream_free(s);
    if (rc) {
        fface_fap_writer_close(w, NULL);
        return rc;
    }
    return fface_fap_writer_close(w, err);
}
