/* Benchmark of the front of the animation pipeline on a long generated APML document (about ten
 * minutes of speech): reading it, espeak-ng synthesis through fface_speech_synthesize as a
 * real-time factor, against a baseline measured in the same run (espeak-ng alone on the same words
 * as plain text, without SSML or the word/phoneme bookkeeping), then the timing of the functions and
 * the lips at 25 fps. Each stage: the best of 3 runs (the machine is shared).
 * Usage: bench_speech [SENTENCES]   (default 160: ~10 min at 175 wpm)
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <espeak-ng/speak_lib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_clock.h"
#include "fuzzyface/anim/lips.h"
#include "fuzzyface/anim/speech.h"

static const char *const sentences[] = {
    "The meeting starts at nine and we will review the plans for the new building",
    "I am not sure that the budget covers every room on the second floor",
    "Please bring the large drawings and the notes from our last visit",
    "Everybody agreed that the garden should stay open during the summer",
    "We could ask the architect whether the windows can be made wider",
    "That would be wonderful news for the people who work in the library",
};
enum { NSENT = sizeof sentences / sizeof sentences[0] };

/* Append to a growing buffer. */
static void append(char **buf, size_t *len, size_t *cap, const char *s)
{
    size_t n = strlen(s);
    if (*len + n + 1 > *cap) {
        while (*len + n + 1 > *cap) *cap = *cap ? *cap * 2 : 4096;
        *buf = realloc(*buf, *cap);
        if (!*buf) exit(1);
    }
    memcpy(*buf + *len, s, n + 1);
    *len += n;
}

/* One performative per sentence, theme (first half) and rheme (second half, an emphasis on its
 * first word, an affect every third sentence), an H boundary inside, a pause every tenth. */
static char *make_apml(int count, char **plain)
{
    char *x = NULL, *p = NULL, word[256];
    size_t xl = 0, xc = 0, pl = 0, pc = 0;
    append(&x, &xl, &xc, "<?xml version=\"1.0\"?>\n<apml xml:lang=\"en-US\">\n");
    append(&p, &pl, &pc, "");
    for (int i = 0; i < count; i++) {
        const char *s = sentences[i % NSENT];
        const char *mid = strchr(s + strlen(s) / 2, ' ');
        snprintf(word, sizeof word, "<performative type=\"%s\"><theme>", i % 2 ? "inform" : "suggest");
        append(&x, &xl, &xc, word);
        char half[256];
        snprintf(half, sizeof half, "%.*s", (int)(mid - s), s);
        append(&x, &xl, &xc, half);
        append(&x, &xl, &xc, "<boundary type=\"H\"/></theme>");
        append(&x, &xl, &xc, i % 3 ? "<rheme>" : "<rheme affect=\"joy\">");
        const char *rest = mid + 1, *sp = strchr(rest, ' ');
        snprintf(word, sizeof word, "<emphasis level=\"strong\">%.*s</emphasis>%s", (int)(sp - rest), rest, sp);
        append(&x, &xl, &xc, word);
        append(&x, &xl, &xc, i % 10 == 9 ? "<pause sec=\"0.5\"/></rheme></performative>\n" : "</rheme></performative>\n");
        append(&p, &pl, &pc, s);
        append(&p, &pl, &pc, ". ");
    }
    append(&x, &xl, &xc, "</apml>\n");
    *plain = p;
    return x;
}

static long baseline_samples;
static int count_samples(short *wav, int n, espeak_EVENT *events)
{
    (void)wav;
    (void)events;
    baseline_samples += n > 0 ? n : 0;
    return 0;
}

int main(int argc, char **argv)
{
    int count = argc > 1 ? atoi(argv[1]) : 160;
    if (count <= 0) count = 160;
    char *plain, *xml = make_apml(count, &plain);
    fface_error err;
    fface_apml_doc *doc;
    double t0 = bench_wall_seconds();
    if (fface_apml_read_memory(xml, strlen(xml), "bench.apml", &doc, &err)) {
        fprintf(stderr, "%s:%ld: %s\n", err.file, err.line, err.message);
        return 1;
    }
    double t_read = bench_wall_seconds() - t0;
    fface_speech *sp = NULL;
    double t_synth = INFINITY, c_synth = INFINITY, t_base = INFINITY, base_dur = 0;
    for (int run = 0; run < 3; run++) {
        fface_speech_free(sp);
        t0 = bench_wall_seconds();
        double c0 = bench_cpu_seconds();
        if (fface_speech_synthesize(doc, NULL, &sp, &err)) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        t_synth = fmin(t_synth, bench_wall_seconds() - t0);
        c_synth = fmin(c_synth, bench_cpu_seconds() - c0);
        /* baseline: espeak-ng alone (initialised by the call above) on the same words */
        espeak_SetSynthCallback(count_samples);
        baseline_samples = 0;
        t0 = bench_wall_seconds();
        espeak_Synth(plain, strlen(plain) + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, NULL, NULL);
        t_base = fmin(t_base, bench_wall_seconds() - t0);
        base_dur = (double)baseline_samples / sp->rate;
    }
    fface_cf_list cf;
    t0 = bench_wall_seconds();
    if (fface_speech_time(doc, sp, NULL, &cf, &err)) return 1;
    double t_time = bench_wall_seconds() - t0;
    fface_lips *lips;
    if (fface_lips_load(NULL, &lips, &err)) return 1;
    long nframes = (long)ceil(sp->duration * 25);
    fface_fap_anim *anim = NULL;
    double t_lips = INFINITY;
    for (int run = 0; run < 3; run++) {
        fface_fap_anim_free(anim);
        anim = fface_fap_anim_alloc("bench", 25, nframes);
        t0 = bench_wall_seconds();
        if (!anim || fface_lips_apply(lips, sp->phonemes, sp->nphonemes, anim, &err)) return 1;
        t_lips = fmin(t_lips, bench_wall_seconds() - t0);
    }

    printf("document: %d sentences, %zu words, %zu tags, %zu bytes\n", count, doc->nwords, doc->ntags, strlen(xml));
    printf("speech: %.1f s (%.1f min), %zu phonemes, voice %s\n", sp->duration, sp->duration / 60, sp->nphonemes,
           sp->voice);
    printf("read APML:          %8.4f s\n", t_read);
    printf("fface_speech:       %8.3f s wall, %.3f s CPU: %.1f x real time\n", t_synth, c_synth, sp->duration / t_synth);
    printf("espeak-ng baseline: %8.3f s wall for %.1f s of speech: %.1f x real time\n", t_base, base_dur,
           base_dur / t_base);
    printf("ratio fface_speech / baseline (time per second of speech): %.2f\n",
           (t_synth / sp->duration) / (t_base / base_dur));
    printf("timing functions:   %8.4f s (%zu functions)\n", t_time, cf.n);
    printf("lips at 25 fps:     %8.4f s for %ld frames: %.0f frames/s, %.0f x real time\n", t_lips, nframes,
           nframes / t_lips, sp->duration / t_lips);
    fface_fap_anim_free(anim);
    fface_lips_free(lips);
    fface_cf_list_clear(&cf);
    fface_speech_free(sp);
    fface_apml_free(doc);
    fface_speech_shutdown();
    free(xml);
    free(plain);
    return 0;
}
