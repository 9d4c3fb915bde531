/* Lip movement from phonemes: phoneme -> MPEG-4 viseme -> low-level lip FAPs (the table
 * datasets/anim/visemes.csv), with coarticulation, sampled into an fface_fap_anim.
 *
 * Coarticulation (a simplified dominance model after Cohen & Massaro): each phoneme sets its
 * viseme's FAP vector T_i as a target at its centre c_i, with the viseme's dominance a_i and decay
 * time tau_i (table columns); at time t
 *     v(t) = sum_i D_i(t) T_i / (REST + sum_i D_i(t)),   D_i(t) = a_i exp(-|t - c_i| / tau_i),
 * i.e. a weighted mean of the targets and of the neutral mouth (value 0, constant weight REST), so
 * far from any phoneme the mouth rests. A brief, dominant gesture (a bilabial: a = 5, tau = 0.02 s)
 * closes the lips at its centre and barely touches the vowels beside it. v is Lipschitz:
 * |dv/dt| <= R / tau_min, R the spread of a FAP's values over the table (0 included), tau_min the
 * table's smallest tau; so between frames 1/fps apart a FAP moves at most R / (fps tau_min)
 * (fface_lips_max_step; 0.5 R at 100 fps with the bundled table; at 25 fps the bound exceeds R and
 * says only that v has no discontinuity). Targets beyond FFACE_LIPS_CUTOFF times the largest tau
 * are left out (relative weight < 3e-7).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_ANIM_LIPS_H
#define FFACE_ANIM_LIPS_H
#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdio.h>

#include "fuzzyface/anim/speech.h"
#include "fuzzyface/error.h"
#include "fuzzyface/fap.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FFACE_LIPS_TABLE "datasets/anim/visemes.csv"
#define FFACE_LIPS_NVISEMES 15     /* MPEG-4 visemes 0 (none) .. 14 */
#define FFACE_LIPS_REST 0.01       /* weight of the neutral mouth */
#define FFACE_LIPS_CUTOFF 15.0     /* targets farther than this many (largest) tau are ignored */

typedef struct fface_lips fface_lips;

/* Load a viseme table (format: the comments of datasets/anim/visemes.csv; docs/animate-input.md);
 * path NULL loads the bundled one. Every viseme 0..14 exactly once; FAP columns named as in the
 * FAP table and restricted to the lip and jaw FAPs (groups 2 and 8); dominance in (0, 1000]; tau
 * in [0.005, 1] s; values finite, |v| <= 1000. On success *out is the caller's (fface_lips_free). Errors with
 * file:line: FFACE_EIO, FFACE_EPARSE (bad header, row width, number), FFACE_ENOTFOUND (unknown FAP
 * name), FFACE_ERANGE (a FAP outside the lips, a viseme outside 0..14, a value or dominance out of
 * range, a line over 4096 bytes, a phoneme over 15 bytes), FFACE_EDUP (a viseme, FAP or phoneme
 * twice), FFACE_ESCHEMA (a viseme missing), FFACE_ENOMEM. */
FFACE_API int fface_lips_load(const char *path, fface_lips **out, fface_error *err);

/* The same from an open stream (not closed); name labels the messages (NULL: "<stream>"). */
FFACE_API int fface_lips_read(FILE *fp, const char *name, fface_lips **out, fface_error *err);

/* Free a table; NULL is a no-op. */
FFACE_API void fface_lips_free(fface_lips *lips);

/* The viseme of a phoneme name: the table's entry for the name, else for the name without length
 * marks, stress marks and diacritics (ː ˑ ˈ ˌ ʰ ʲ ʷ ˞ and U+0300..U+036F), else for the longest
 * listed phoneme that begins it ("aɪ" -> the viseme of "a"). -1 when none. */
FFACE_API int fface_lips_viseme(const fface_lips *lips, const char *phoneme);

/* The value of FAP fap in viseme v (0 when the table has no column for it or v is out of range). */
FFACE_API double fface_lips_value(const fface_lips *lips, int viseme, int fap);

/* The FAPs the table drives, increasing, into faps (FFACE_NFAPS slots); returns how many. */
FFACE_API int fface_lips_faps(const fface_lips *lips, int *faps);

/* Largest frame-to-frame change of FAP fap the blend allows at fps (R / (fps tau_min), header). */
FFACE_API double fface_lips_max_step(const fface_lips *lips, int fap, double fps);

/* Add the lip movement of phonemes ph[0..n) (time order, start <= end, finite) to every frame of
 * anim (frame at number / fps): each driven FAP becomes active and gets the blend added to the
 * value it had (0 if it was inactive), so a face model's lip shape and speech combine. Other FAPs
 * are untouched. A phoneme without a viseme sets no target: its neighbours blend across it.
 * Errors: FFACE_EINVAL (phonemes out of order or not finite), nothing written then. */
FFACE_API int fface_lips_apply(const fface_lips *lips, const fface_phoneme *ph, size_t n, fface_fap_anim *anim,
                     fface_error *err);

/* The same a window of frames at a time: the phonemes' targets prepared once (a few bytes a
 * phoneme), then applied to consecutive windows of frames with a cursor. */
typedef struct fface_lips_track fface_lips_track;

/* Where the windows are: start it at {0, 0, 0}. */
typedef struct fface_lips_cursor {
    size_t lo, hi;   /* the targets within reach of the last frame */
    long last;       /* number of the last frame applied */
} fface_lips_cursor;

/* The targets of phonemes ph[0..n) under table lips (which must outlive the track). On success
 * *out is the caller's (fface_lips_track_free). Errors: FFACE_EINVAL (NULL table, NULL ph with
 * n > 0, phonemes out of order or not finite), FFACE_ENOMEM. */
FFACE_API int fface_lips_track_alloc(const fface_lips *lips, const fface_phoneme *ph, size_t n, fface_lips_track **out,
                                     fface_error *err);
/* Free a track; NULL is a no-op. */
FFACE_API void fface_lips_track_free(fface_lips_track *track);
/* Add the blend to frames[0..n) (frame at number / fps) as fface_lips_apply does to the frames of
 * an animation: windows applied in turn with one cursor give the values fface_lips_apply gives,
 * exactly. Frame numbers must not decrease, within the window and from the cursor's last frame.
 * FFACE_EINVAL (NULL track or cursor, NULL frames with n > 0, fps not > 0, a frame number that is
 * negative or decreases; nothing written then). */
FFACE_API int fface_lips_track_apply(const fface_lips_track *track, fface_lips_cursor *cursor, double fps,
                                     fface_fap_frame *frames, size_t n, fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
