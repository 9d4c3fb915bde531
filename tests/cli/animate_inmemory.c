/* The animation path `fuzzyface animate` took before it streamed (whole wav and every frame in
 * memory): an APML document of plain affects, default options, to OUT.fap and OUT.wav. The CLI
 * test (cli/animate.sh) compares the command's streamed outputs with these, byte for byte.
 * Usage: animate_inmemory IN.apml OUT.fap OUT.wav
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>

#include "fuzzyface/anim/lips.h"
#include "fuzzyface/anim/plan.h"
#include "fuzzyface/anim/speech.h"

typedef struct run {
    fface_apml_doc *doc;
    fface_library *lib;
    fface_speech *sp;
    fface_cf_list cfs;
    fface_plan *plan;
    fface_lips *lips;
    fface_fap_anim *anim, *mouth;
} run;

static int animate(const char *in, const char *fap, const char *wav, run *r, fface_error *err)
{
    int rc = fface_apml_load(in, &r->doc, err);
    if (!rc) rc = fface_library_load_bundled(&r->lib, err);
    if (!rc) rc = fface_speech_synthesize(r->doc, NULL, &r->sp, err);
    if (!rc) rc = fface_speech_time(r->doc, r->sp, NULL, &r->cfs, err);
    fface_plan_opts po;
    fface_plan_opts_default(&po);
    po.library = r->lib;
    if (!rc) rc = fface_plan_compute(&r->cfs, &po, &r->plan, err);
    if (rc) return rc;
    const char *slash = strrchr(in, '/');
    r->anim = fface_fap_anim_alloc(slash ? slash + 1 : in, po.fps, r->plan->nframes);
    r->mouth = fface_fap_anim_alloc(NULL, po.fps, r->plan->nframes);
    if (!r->anim || !r->mouth) return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    rc = fface_plan_sample(r->plan, r->anim, err);
    if (!rc) rc = fface_lips_load(NULL, &r->lips, err);
    if (!rc) rc = fface_lips_apply(r->lips, r->sp->phonemes, r->sp->nphonemes, r->mouth, err);
    if (!rc) rc = fface_plan_mix_lips_anim(r->anim, r->mouth, err);
    if (!rc) rc = fface_fap_anim_save(r->anim, fap, err);
    if (!rc) rc = fface_speech_save_wav(r->sp, wav, err);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: animate_inmemory IN.apml OUT.fap OUT.wav\n");
        return 2;
    }
    run r = {0};
    fface_error err;
    fface_error_clear(&err);
    int rc = animate(argv[1], argv[2], argv[3], &r, &err);
    if (rc) fprintf(stderr, "animate_inmemory: %s:%ld: %s\n", err.file, err.line, err.message);
    fface_fap_anim_free(r.mouth);
    fface_fap_anim_free(r.anim);
    fface_lips_free(r.lips);
    fface_plan_free(r.plan);
    fface_cf_list_clear(&r.cfs);
    fface_speech_free(r.sp);
    fface_library_free(r.lib);
    fface_apml_free(r.doc);
    fface_speech_shutdown();
    return rc ? 1 : 0;
}
