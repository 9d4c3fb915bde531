/* An animation made and written a window of frames at a time, so that memory stays bounded by the
 * window whatever the duration: the behaviour plan (or a BML realisation) sampled, the lips
 * blended and mixed in on the mouth, frame by frame exactly as the in-memory path does it
 * (fface_plan_sample or fface_bml_sample, fface_lips_apply on cleared frames,
 * fface_plan_mix_lips_anim), and the frames written to a .fap stream as they are made.
 *
 *   plan | realisation + phonemes --fface_anim_stream_next--> frames [k, k + window) --> .fap
 *
 * The plan, the realisation, the table and the phonemes are sparse (keys, intervals, targets):
 * they are read, never copied; they must outlive the stream.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_ANIM_STREAM_H
#define FFACE_ANIM_STREAM_H
#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdio.h>

#include "fuzzyface/anim/bml.h"
#include "fuzzyface/anim/lips.h"
#include "fuzzyface/anim/plan.h"
#include "fuzzyface/error.h"
#include "fuzzyface/fap.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Frames made at a time when a window of 0 is asked for: 10 s at 25 fps (about 330 KB). */
#define FFACE_ANIM_WINDOW 250

/* What the frames are made of. */
typedef struct fface_anim_source {
    const fface_plan *plan;                /* an APML / FML-APML plan; or NULL and: */
    const fface_bml_realised *realised;    /* a BML realisation */
    const fface_lips *lips;                /* the viseme table; NULL: no lips */
    const fface_phoneme *phonemes;         /* the speech's phonemes, for the lips */
    size_t nphonemes;
} fface_anim_source;

typedef struct fface_anim_stream fface_anim_stream;

/* A stream of the frames of src, window frames at a time (0: FFACE_ANIM_WINDOW). The frame
 * count and rate are the plan's (or the realisation's). On success *out is the caller's
 * (fface_anim_stream_free). Errors: FFACE_EINVAL (no plan and no realisation, a window over
 * 1,000,000 frames, a rate outside [FFACE_FAP_FPS_MIN, FFACE_FAP_FPS_MAX], NULL phonemes with
 * n > 0), those of fface_lips_track_alloc (phonemes out of order), FFACE_ENOMEM. */
FFACE_API int fface_anim_stream_open(const fface_anim_source *src, size_t window, fface_anim_stream **out,
                                     fface_error *err);

/* The frames the stream makes in all, and their rate. */
FFACE_API long fface_anim_stream_nframes(const fface_anim_stream *s);
FFACE_API double fface_anim_stream_fps(const fface_anim_stream *s);

/* The next window: *frames points to *n frames (numbered on from the last window's; at most the
 * window, fewer for the last), valid until the next call or fface_anim_stream_free; *n is 0 once
 * every frame was made. Each frame is exactly the frame of that number in the in-memory path.
 * FFACE_EINVAL (NULL arguments). */
FFACE_API int fface_anim_stream_next(fface_anim_stream *s, const fface_fap_frame **frames, size_t *n,
                                     fface_error *err);

/* Free a stream; NULL is a no-op. */
FFACE_API void fface_anim_stream_free(fface_anim_stream *s);

/* The animation of src written to fp as a .fap file (the header `2.1 NAME FPS NFRAMES`, name NULL
 * being "", then every frame in the 68-flag form), window frames at a time (0:
 * FFACE_ANIM_WINDOW): byte for byte the file fface_fap_anim_write writes of the in-memory
 * animation. fp is not closed; for an all-or-nothing file the caller writes a temporary and
 * renames it. Errors: those of fface_anim_stream_open and of the .fap writer (FFACE_EIO when
 * writing fails; what was written before stays). */
FFACE_API int fface_anim_write_fap(const fface_anim_source *src, const char *name, size_t window, FILE *fp,
                                   fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
