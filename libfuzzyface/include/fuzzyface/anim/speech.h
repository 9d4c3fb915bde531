/* Speech for an APML document with espeak-ng: samples, word and phoneme times, the wav file, and
 * the timed communicative functions (cf.h) the behaviour planners read.
 *
 * Thread safety: espeak-ng keeps global state, so fface_speech_synthesize, fface_speech_voices and
 * fface_speech_shutdown are NOT thread safe: one call at a time in the whole process, and no other
 * user of espeak-ng in it. espeak-ng is initialised at the first call and kept until
 * fface_speech_shutdown (espeak-ng 1.51 deadlocks when initialised again after being terminated, so
 * it is initialised once). The other functions are pure and may run in parallel.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_ANIM_SPEECH_H
#define FFACE_ANIM_SPEECH_H
#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdint.h>

#include "fuzzyface/anim/apml.h"
#include "fuzzyface/anim/cf.h"
#include "fuzzyface/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One phoneme of the speech, as espeak-ng reports it (IPA, e.g. "ʌ", "tʃ", "iː"; "_" = silence). */
typedef struct fface_phoneme {
    char name[16];
    double start, end;     /* seconds; start < end; consecutive phonemes tile the speech */
    long word;             /* index of the document word it belongs to; -1 for silence */
} fface_phoneme;

/* Most silence a document may ask for, pauses and boundaries together (seconds): a guard against
 * documents of thousands of 60 s pauses, whose samples would not fit in memory. */
#define FFACE_SPEECH_MAX_SILENCE 3600.0

/* Options of the synthesis. Start from fface_speech_opts_default. */
typedef struct fface_speech_opts {
    const char *voice;       /* an espeak-ng voice name ("English_(America)"), identifier ("gmw/en-US")
                                or language ("en-us"), case-insensitive; NULL or "": the document's
                                xml:lang, else "en" */
    int wpm;                 /* speaking rate in words per minute, 80..450 (espeak's default: 175) */
    double boundary_short;   /* silence at an L or H boundary, seconds (default 0.15) */
    double boundary_long;    /* silence at an LL, HH, LH or HL boundary, seconds (default 0.30) */
} fface_speech_opts;

FFACE_API void fface_speech_opts_default(fface_speech_opts *opts);

/* The speech of a document. Words are indexed as the document's; a word with no phoneme of its own
 * (punctuation such as "!", or a word espeak-ng joins to the one before: "on the" is spoken as one)
 * gets the zero-length span at the end of the word before it. */
typedef struct fface_speech {
    int16_t *samples;        /* mono 16-bit PCM; NULL when they went to a sink (fface_speech_synthesize_to) */
    size_t nsamples;
    int rate;                /* samples per second (espeak-ng's: 22050) */
    double duration;         /* nsamples / rate */
    size_t nwords;
    double *word_start, *word_end;  /* seconds, nondecreasing, word_start[i] <= word_end[i] */
    double *word_accent;     /* centre of the word's stressed vowel (the one espeak-ng's transcription
                                marks with the primary stress; the first vowel of an unstressed word;
                                the loudest when the spoken vowels do not match), or its start */
    fface_phoneme *phonemes; /* in time order, tiling [0, duration] */
    size_t nphonemes;
    char voice[64];          /* the espeak-ng voice used (its name) */
} fface_speech;

/* Synthesise the words of doc. Pauses and boundaries between words become SSML breaks
 * (<pause sec="s"> a break of s seconds, boundaries opts->boundary_short / _long; espeak-ng adds
 * 0.01 .. 0.11 s of clause-final lengthening to each, measured); those before the first word and
 * after the last are silence added to the samples (espeak-ng drops or shortens breaks there);
 * emphasis words are wrapped in SSML <emphasis>. A word spans its phonemes (espeak-ng tells the
 * word of every phoneme; its word events come up to ~40 ms early, so they give no times).
 * On success *out is new (caller fface_speech_free). Errors: FFACE_ENOTFOUND no voice for the
 * requested voice or language (the message lists the languages available, as many as fit;
 * fface_speech_voices gives them all); FFACE_EINVAL bad options; FFACE_ERANGE pauses and
 * boundaries adding up to more than FFACE_SPEECH_MAX_SILENCE; FFACE_EIO espeak-ng cannot
 * initialise or fails; FFACE_ENOMEM. A document without words gives speech of its pauses only. */
FFACE_API int fface_speech_synthesize(const fface_apml_doc *doc, const fface_speech_opts *opts, fface_speech **out,
                            fface_error *err);

/* Where fface_speech_synthesize_to sends the samples as they are made, in order: n > 0 samples at
 * a time (the buffer is the sink's to read during the call only). ctx is the caller's. Return 0 to
 * go on; any other status stops the synthesis, which then fails with that status (the sink fills
 * err with its reason; a generic message is set when it does not). */
typedef int (*fface_speech_sink)(void *ctx, const int16_t *samples, size_t n, fface_error *err);

/* fface_speech_synthesize without keeping the samples: they go to sink (NULL: discarded, for the
 * times alone) as espeak-ng makes them, the leading silence first and the trailing silence last,
 * so memory does not grow with the speech's duration (a few bytes per phoneme; espeak-ng's own
 * buffers). The speech, words, phonemes and accents are exactly fface_speech_synthesize's (the
 * accents' loudness is computed from exact sums of squares taken as the samples pass), except
 * that (*out)->samples is NULL; nsamples counts what the sink got. Errors: those of
 * fface_speech_synthesize, and the sink's status. Not thread safe (see above). */
FFACE_API int fface_speech_synthesize_to(const fface_apml_doc *doc, const fface_speech_opts *opts,
                                         fface_speech_sink sink, void *ctx, fface_speech **out, fface_error *err);

/* espeak-ng's sample rate into *rate (22050), initialising espeak-ng: what a wav writer opened
 * before the synthesis needs. FFACE_EIO when espeak-ng cannot initialise. Not thread safe. */
FFACE_API int fface_speech_sample_rate(int *rate, fface_error *err);

/* Lengthen sp with silence to `duration` seconds, i.e. ceil(duration * rate - 1e-6) samples
 * (nothing when it is already as long): with sink NULL the samples in memory grow (sp->samples
 * must hold them), else the zeros go to sink (the speech of fface_speech_synthesize_to).
 * nsamples and duration follow. FFACE_EINVAL (no speech, a duration < 0 or over 1e5 s, no sink
 * for speech without samples), FFACE_ENOMEM, the sink's status. */
FFACE_API int fface_speech_pad(fface_speech *sp, double duration, fface_speech_sink sink, void *ctx, fface_error *err);

/* Free speech; NULL is a no-op. */
FFACE_API void fface_speech_free(fface_speech *sp);

/* Write the samples as a 16-bit PCM mono wav (libsndfile) to path, created or truncated. For an
 * all-or-nothing output the caller writes a temporary file and renames it (cli_out_reserve).
 * FFACE_EIO with libsndfile's message; FFACE_EINVAL for speech whose samples went to a sink. */
FFACE_API int fface_speech_save_wav(const fface_speech *sp, const char *path, fface_error *err);

/* A 16-bit PCM mono wav written as the samples come (libsndfile): the file the samples of
 * fface_speech_synthesize_to go to, whatever the duration, byte for byte the file
 * fface_speech_save_wav writes of the same samples. */
typedef struct fface_wav_writer fface_wav_writer;

/* Create or truncate path for a wav of rate samples per second. On success *out is the caller's,
 * to close with fface_wav_writer_close. FFACE_EINVAL (NULL path, rate <= 0), FFACE_EIO with
 * libsndfile's message, FFACE_ENOMEM. */
FFACE_API int fface_wav_writer_open(const char *path, int rate, fface_wav_writer **out, fface_error *err);
/* Append n samples (samples may be NULL when n is 0). FFACE_EINVAL (NULL writer or samples),
 * FFACE_EIO with libsndfile's message (the file is then incomplete: remove it). */
FFACE_API int fface_wav_writer_write(fface_wav_writer *w, const int16_t *samples, size_t n, fface_error *err);
/* fface_wav_writer_write as a fface_speech_sink: writer is the fface_wav_writer. */
FFACE_API int fface_wav_writer_sink(void *writer, const int16_t *samples, size_t n, fface_error *err);
/* Finish the file (libsndfile writes the sizes in the header) and free the writer; NULL is a
 * no-op returning 0. FFACE_EIO when closing fails; the writer is freed in every case. */
FFACE_API int fface_wav_writer_close(fface_wav_writer *w, fface_error *err);

/* The languages of espeak-ng's voices, sorted, unique, separated by ", " into buf (size n,
 * truncated with "..." when too small); *count (may be NULL) gets how many there are. FFACE_EIO when
 * espeak-ng cannot initialise. Not thread safe (see above). */
FFACE_API int fface_speech_voices(char *buf, size_t n, size_t *count, fface_error *err);

/* Release espeak-ng (for leak checkers; optional at exit). Speech functions fail with FFACE_EIO
 * afterwards. */
FFACE_API void fface_speech_shutdown(void);

/* Time the communicative functions of doc against sp (which must be doc's speech: same number of
 * words) into *out (cleared first, then the caller's: fface_cf_list_clear):
 *   - every tag spans [word_start of its first word, word_end of its last word]; a tag without
 *     words (and a boundary) sits at the end of the word before it (0 when none); a pause spans the
 *     silence between the word before it and the word after it (0 and duration at the edges);
 *   - a theme or rheme gives a THEME/RHEME function and one more per function attribute it carries
 *     (AFFECT with the normalised affect, BELIEF_RELATION, CERTAINTY, METACOGNITIVE), same span;
 *   - emphasis: type = x-pitchaccent, accent = word_accent of its first word, level, deictic,
 *     adjectival;
 *   - expressivity: base (NULL: neutral), then <apml expressivity>, then each enclosing tag's, then
 *     the tag's own attribute, each over the previous;
 *   - duration = sp->duration, lang = doc->lang, speaker = 1 (the agent speaks), or 0 when the
 *     document has no word (nothing to say: it listens).
 * Sorted by start, then depth (outer first), then document order. Errors: FFACE_EINVAL (sp does not
 * match doc, base out of range), FFACE_ENOMEM. */
FFACE_API int fface_speech_time(const fface_apml_doc *doc, const fface_speech *sp, const fface_expressivity *base,
                      fface_cf_list *out, fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
