/* Tests of the BML 1.0 reader, realiser and writer: AsapRealizer's corpus block, sync references
 * (speech sync points, other behaviours, offsets, open sync points along the profiles), head
 * lexemes with amount and repetition, gaze offsets and influence, face lexemes, our FAP
 * extension, skipped behaviours, every error path with its file:line, and the round trip through
 * fface_bml_write. Times are checked against a speech of known word times (word i spans
 * [0.5 i, 0.5 i + 0.4]) and values computed by hand from the datasets/bml files.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/anim/bml.h"
#include "fuzzyface/face.h"
#include "testutil.h"
#include "bml_check.h"

#define SPEECH3 "<speech id=\"s\"><text>one <sync id=\"x\"/>two three<sync id=\"z\"/></text></speech>"

static fface_library *library(void)
{
    fface_library *lib;
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&lib, &err), FFACE_OK);
    return lib;
}

typedef struct fake_speech {
    fface_speech sp;
    double s[64], e[64], a[64];
} fake_speech;

static void fake_speech_init(fake_speech *f, size_t n)
{
    memset(f, 0, sizeof *f);
    for (size_t i = 0; i < n; i++) {
        f->s[i] = 0.5 * (double)i;
        f->e[i] = f->s[i] + 0.4;
        f->a[i] = f->s[i] + 0.1;
    }
    f->sp.nwords = n;
    f->sp.word_start = f->s;
    f->sp.word_end = f->e;
    f->sp.word_accent = f->a;
    f->sp.duration = 0.5 * (double)n;
    f->sp.rate = 22050;
}

static int realise(fface_bml_doc *doc, const fface_library *lib, double fps, fface_bml_realised **r, fface_error *err)
{
    fake_speech f;
    fake_speech_init(&f, doc->speech->nwords);
    fface_bml_opts o;
    fface_bml_opts_default(&o);
    o.fps = fps;
    o.library = lib;
    fface_error_clear(err);
    return fface_bml_realise(doc, doc->speech->nwords ? &f.sp : NULL, &o, r, err);
}

static fface_bml_realised *realise_ok(fface_bml_doc *doc, const fface_library *lib, double fps)
{
    fface_bml_realised *r = NULL;
    fface_error err;
    int rc = realise(doc, lib, fps, &r, &err);
    if (rc) fprintf(stderr, "unexpected: %s:%ld: %s\n", err.file, err.line, err.message);
    assert_int_equal(rc, FFACE_OK);
    return r;
}

static void realise_fails(const char *xml, int code, long line, const char *msg)
{
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(xml);
    fface_bml_realised *r = (fface_bml_realised *)1;
    fface_error err;
    int rc = realise(doc, lib, 25, &r, &err);
    if (rc != code || err.line != line || !strstr(err.message, msg))
        fprintf(stderr, "got %d %s:%ld: %s (wanted %d at line %ld, '%s')\n", rc, err.file, err.line, err.message, code,
                line, msg);
    assert_int_equal(rc, code);
    assert_null(r);
    assert_int_equal(err.line, line);
    assert_non_null(strstr(err.message, msg));
    fface_bml_free(doc);
    fface_library_free(lib);
}

static fface_fap_anim *sample(const fface_bml_realised *r)
{
    fface_fap_anim *a = fface_fap_anim_alloc("t", r->fps, r->nframes);
    fface_error err;
    assert_non_null(a);
    assert_int_equal(fface_bml_sample(r, a, &err), FFACE_OK);
    return a;
}

static const fface_bml_behaviour *item(const fface_bml_doc *d, const char *id)
{
    for (size_t i = 0; i < d->n; i++)
        if (!strcmp(d->items[i].id, id)) return &d->items[i];
    fail_msg("no behaviour %s", id);
    return NULL;
}

/* ==== AsapRealizer's block ==== */

static void test_corpus_block(void **state)
{
    (void)state;
    char path[4096];
    if (!fface_test_corpus("bml/asap_soundhappy_faceLexeme_smile.xml", path, sizeof path)) skip();
    fface_bml_doc *doc;
    fface_error err;
    assert_int_equal(fface_bml_load(path, &doc, &err), FFACE_OK);
    assert_string_equal(doc->id, "bmlhappy");
    assert_string_equal(doc->speech_id, "speech1");
    assert_int_equal(doc->speech->nwords, 3);
    assert_string_equal(doc->speech->words[2].text, "happy.");
    assert_int_equal(doc->npoints, 1);
    assert_int_equal(doc->points[0].word, 2);
    assert_int_equal(doc->n, 1);
    const fface_bml_behaviour *s = &doc->items[0];
    assert_int_equal(s->kind, FFACE_BML_FACELEXEME);
    assert_string_equal(s->lexeme, "smile");
    assert_close(s->amount, 0.8, 0);
    assert_string_equal(s->sync[FFACE_BML_START].ref, "speech1:happy");
    assert_close(s->sync[FFACE_BML_START].offset, -0.5, 0);
    assert_close(s->sync[FFACE_BML_END].offset, 0.3, 0);
    assert_int_equal(doc->nwarnings, 1);
    assert_string_equal(doc->warnings[0].message, "<bml id=\"bmlhappy\"> attribute bmla:chunkAfter ignored");
    /* happy. starts at 1.0: start 0.5; the end of the speech 1.4: end 1.7; attackPeak and relax in
     * proportion to the profile (0.3 and 1.1 of 1.5 s): 0.5 + 0.2 * 1.2, 0.5 + 1.1 / 1.5 * 1.2 */
    fface_library *lib = library();
    fface_bml_realised *r = realise_ok(doc, lib, 25);
    assert_close(s->t[FFACE_BML_START], 0.5, 1e-12);
    assert_close(s->t[FFACE_BML_READY], 0.74, 1e-12);
    assert_close(s->t[FFACE_BML_RELAX], 1.38, 1e-12);
    assert_close(s->t[FFACE_BML_END], 1.7, 1e-12);
    assert_close(r->duration, 1.7, 1e-12);
    assert_int_equal(r->nframes, 43);
    /* the smile is the library's joy x 0.8, held from attackPeak to relax: frame 25 (t = 1.0) */
    fface_fap_anim *a = sample(r);
    const fface_expr *joy = fface_library_find(lib, "joy");
    size_t checked = 0;
    for (size_t i = 0; i < joy->n; i++) {
        int fap = joy->v[i].fap;
        if (fap == 23 || fap == 24 || fap == 25 || fap == 26 || (fap >= 48 && fap <= 50)) continue;
        assert_true(a->frames[25].active[fap]);
        assert_close(a->frames[25].value[fap], 0.8 * joy->v[i].value, 1e-9);
        assert_close(a->frames[5].value[fap], 0, 1e-9);   /* t = 0.2, before start */
        checked++;
    }
    assert_true(checked >= 4);
    fface_fap_anim_free(a);
    fface_bml_realised_free(r);
    fface_library_free(lib);
    fface_bml_free(doc);
}

/* ==== Head, gaze, face ==== */

static void test_head(void **state)
{
    (void)state;
    fface_library *lib = library();
    /* profile: 0.15 + 2 x 0.5 + 0.15 = 1.3 s, so start 1 and end 2.3 leave it as it is */
    fface_bml_doc *doc = read_ok(BLOCK "<head id=\"h\" lexeme=\"NOD\" amount=\"0.5\" repetition=\"2\" start=\"1\" end=\"2.3\"/>"
                                       "<head id=\"t\" lexeme=\"TILT_LEFT\" amount=\"0.4\" start=\"3\" ready=\"3.2\" relax=\"3.6\" "
                                       "end=\"4\"/></bml>");
    fface_bml_realised *r = realise_ok(doc, lib, 40);
    const fface_bml_behaviour *h = item(doc, "h");
    assert_close(h->t[FFACE_BML_READY], 1.15, 1e-12);
    assert_close(h->t[FFACE_BML_STROKE], 1.65, 1e-12);
    assert_close(h->t[FFACE_BML_RELAX], 2.15, 1e-12);
    assert_int_equal(r->ntracks, 2);
    const fface_keytrack *tr = r->tracks[0];
    assert_int_equal(tr->n, 6);   /* rest, 2 x (down, up), rest */
    const double t[6] = {1, 1.325, 1.525, 1.825, 2.025, 2.3}, v[6] = {0, 10000, -2500, 10000, -2500, 0};
    for (int i = 0; i < 6; i++) {
        assert_close(tr->key[i].t, t[i], 1e-12);
        assert_close(tr->v[i * 3], v[i], 1e-9);
    }
    fface_fap_anim *a = sample(r);
    assert_close(a->frames[53].value[48], 10000, 1e-6);   /* t = 1.325, a key */
    assert_close(a->frames[61].value[48], -2500, 1e-6);   /* t = 1.525 */
    assert_close(a->frames[136].value[50], -6000, 1e-6);  /* tilt held: -15000 x 0.4 at t = 3.4 */
    assert_close(a->frames[20].value[48], 0, 0);          /* at rest before */
    /* the eyes stay on the interlocutor: they counter the head */
    assert_close(a->frames[53].value[25], -10000, 1e-6);
    assert_true(a->frames[53].active[23]);
    fface_fap_anim_free(a);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_library_free(lib);
}

static void test_gaze(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(BLOCK "<gaze id=\"g\" target=\"camera\" offsetDirection=\"LEFT\" offsetAngle=\"10\" "
                                       "start=\"0.2\" end=\"0.6\"/>"
                                       "<gaze id=\"h\" target=\"door\" offsetDirection=\"DOWNRIGHT\" offsetAngle=\"20\" "
                                       "influence=\"NECK\" start=\"1\" end=\"2\"/></bml>");
    fface_bml_realised *r = realise_ok(doc, lib, 10);
    const double deg10 = 10 * 3.14159265358979323846 / 180 * 1e5;
    fface_fap_anim *a = sample(r);
    assert_close(a->frames[3].value[23], deg10, 1e-6);   /* EYES: the whole offset, yaw + = left */
    assert_close(a->frames[3].value[24], deg10, 1e-6);
    assert_close(a->frames[3].value[25], 0, 1e-9);
    assert_close(a->frames[6].value[23], 0, 1e-9);       /* end is exclusive: back at 0.6 */
    /* NECK: the head takes 0.6 (gaze_head_share), the eyes 0.4, of 20 degrees down-right; the head
     * holds its part from ready (1.1) to relax (1.9) */
    const double part = 2 * deg10 * 0.70710678118654752440;
    assert_close(a->frames[15].value[23], -0.4 * part, 1e-6);
    assert_close(a->frames[15].value[25], 0.4 * part, 1e-6);
    assert_close(a->frames[15].value[49], -0.6 * part, 1e-6);
    assert_close(a->frames[15].value[48], 0.6 * part, 1e-6);
    assert_int_equal(doc->nwarnings, 1);
    assert_non_null(strstr(doc->warnings[0].message, "<gaze id=\"h\"> target 'door' approximated"));
    fface_fap_anim_free(a);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_library_free(lib);
}

static void test_face_and_refs(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(BLOCK SPEECH3
                                 "<ff:faceFap id=\"f\" start=\"s:x\" attackPeak=\"s:x+0.25\" relax=\"l:end\" end=\"l:end+0.5\">"
                                 "<ff:fap num=\"31\" value=\"80\"/><ff:fap num=\"32\" value=\"-40\"/></ff:faceFap>"
                                 "<faceLexeme id=\"l\" lexeme=\"sadness\" amount=\"0.5\" start=\"1\" end=\"s:z\"/>"
                                 "<faceLexeme id=\"c\" lexeme=\"complex:fake(joy)\" start=\"s:start\"/>"
                                 "<faceFacs id=\"u\" au=\"12\" side=\"LEFT\" start=\"0\"/>"
                                 "<gesture id=\"g\" lexeme=\"BEAT\" start=\"s:x\"/>"
                                 "<bmla:interrupt xmlns:bmla=\"http://www.asap-project.org/bmla\" id=\"i\"/>"
                                 "<required><head id=\"hh\" lexeme=\"SHAKE\" start=\"c:relax\"/></required></bml>");
    assert_int_equal(doc->n, 5);
    fface_bml_realised *r = NULL;
    fface_error err;
    /* complex lexemes need the complex module */
    assert_int_equal(realise(doc, lib, 25, &r, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "needs the complex module"));
    fface_bml_free(doc);
    doc = read_ok(BLOCK SPEECH3
                  "<ff:faceFap id=\"f\" start=\"s:x\" attackPeak=\"s:x+0.25\" relax=\"l:end\" end=\"l:end+0.5\">"
                  "<ff:fap num=\"31\" value=\"80\"/><ff:fap num=\"32\" value=\"-40\"/></ff:faceFap>"
                  "<faceLexeme id=\"l\" lexeme=\"sadness\" amount=\"0.5\" start=\"1\" end=\"s:z\"/>"
                  "<faceFacs id=\"u\" au=\"12\" side=\"LEFT\" start=\"0\"/>"
                  "<gesture id=\"g\" lexeme=\"BEAT\" start=\"s:x\"/>"
                  "<bmla:interrupt xmlns:bmla=\"http://www.asap-project.org/bmla\" id=\"i\"/>"
                  "<required><head id=\"hh\" lexeme=\"SHAKE\" start=\"l:relax\"/></required></bml>");
    r = realise_ok(doc, lib, 20);
    const fface_bml_behaviour *f = item(doc, "f"), *l = item(doc, "l"), *hh = item(doc, "hh");
    assert_close(f->t[FFACE_BML_START], 0.5, 0);   /* x: before word 1 */
    assert_close(f->t[FFACE_BML_READY], 0.75, 0);
    assert_close(l->t[FFACE_BML_END], 1.4, 1e-12);  /* z: after the last word, the end of the speech */
    assert_close(f->t[FFACE_BML_RELAX], 1.4, 1e-12);
    assert_close(f->t[FFACE_BML_END], 1.9, 1e-12);
    /* l: start 1, end 1.4, open attackPeak / relax at 0.2 and 11/15 of the way */
    assert_close(l->t[FFACE_BML_READY], 1.08, 1e-12);
    assert_close(hh->t[FFACE_BML_START], l->t[FFACE_BML_RELAX], 0);
    assert_close(hh->t[FFACE_BML_END] - hh->t[FFACE_BML_START], 0.8, 1e-12);   /* one cycle + 2 x 0.15 */
    fface_fap_anim *a = sample(r);
    assert_close(a->frames[18].value[31], 80, 1e-9);   /* t = 0.9: between attackPeak and relax */
    assert_close(a->frames[18].value[32], -40, 1e-9);
    fface_fap_anim_free(a);
    /* warnings: the gesture, the other namespace; the faceFacs is realised (the bundled AU library) */
    assert_int_equal(doc->nwarnings, 2);
    assert_non_null(strstr(doc->warnings[0].message, "<gesture id=\"g\"> skipped: a hand gesture"));
    assert_non_null(strstr(doc->warnings[1].message, "<bmla:interrupt> skipped: an extension of another namespace"));
    assert_true(r->behaviour_track[2] >= 0);
    assert_int_equal(r->track_is_face[r->behaviour_track[2]], 2);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_library_free(lib);
}

/* ==== The AU layer: faceFacs and the core lexemes ==== */

#define EXT "xmlns:ext=\"http://www.bml-initiative.org/bml/coreextensions-1.0\""
#define BLOCKX "<bml " NS " " EXT " id=\"b\">\n"
#define HOLD "start=\"0\" attackPeak=\"0.4\" relax=\"1.2\" end=\"1.6\""

static fface_aulib *test_aus(void)
{
    char path[4096];
    fface_aulib *aus = NULL;
    fface_error err;
    assert_int_equal(fface_aulib_load(fface_test_src("tests/cli/data/au/test-aus.xml", path, sizeof path), &aus, &err),
                     FFACE_OK);
    return aus;
}

static int realise_aus(fface_bml_doc *doc, const fface_library *lib, const fface_aulib *aus, fface_bml_realised **r,
                       fface_error *err)
{
    fface_bml_opts o;
    fface_bml_opts_default(&o);
    o.library = lib;
    o.aus = aus;
    fface_error_clear(err);
    return fface_bml_realise(doc, NULL, &o, r, err);
}

/* test-aus.xml: AU6 12/13 +60, 41/42 +48; AU12 6/7 +40, 12/13 +100; AU15 12/13 -30; AU26 3 +160. */
static void test_aus_layer(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_aulib *aus = test_aus();
    fface_bml_doc *doc = read_ok(BLOCKX
                                 "<faceLexeme id=\"up\" lexeme=\"RAISE_MOUTH_CORNERS\" amount=\"0.5\" " HOLD "/>\n"
                                 "<ext:faceFacs id=\"cheek\" au=\"6\" side=\"LEFT\" amount=\"0.8\" " HOLD "/>\n"
                                 "<ext:faceFacs id=\"down\" au=\"15\" side=\"RIGHT\" amount=\"1\" " HOLD "/>\n"
                                 "<faceFacs id=\"jaw\" au=\"26\" " HOLD "/>\n"
                                 "<ff:faceFap id=\"plus\" " HOLD "><ff:fap num=\"12\" value=\"10\"/></ff:faceFap>\n"
                                 "<faceLexeme id=\"wink\" lexeme=\"RAISE_LEFT_MOUTH_CORNER\" amount=\"1\" start=\"2\" "
                                 "attackPeak=\"2.2\" relax=\"2.4\" end=\"2.6\"/></bml>");
    assert_int_equal(doc->n, 6);
    assert_int_equal(doc->nwarnings, 0);
    const fface_bml_behaviour *jaw = item(doc, "jaw");
    assert_int_equal(jaw->au, 26);
    assert_string_equal(jaw->side, "BOTH");
    assert_close(jaw->amount, 0.5, 0);   /* BML's default */
    fface_bml_realised *r = NULL;
    fface_error err;
    assert_int_equal(realise_aus(doc, lib, aus, &r, &err), FFACE_OK);
    fface_fap_anim *a = sample(r);
    const fface_fap_frame *f = &a->frames[20];   /* t = 0.8, every behaviour at its hold */
    /* FAP 12 (left corner): AU12 x 0.5 = 50 and AU6 left x 0.8 = 48 do not add: 50; plus ff:faceFap's 10 */
    assert_close(f->value[12], 60, 1e-9);
    /* FAP 13 (right): AU12's 50 plus AU15 right's -30 (the most negative); AU6 is on the left */
    assert_close(f->value[13], 20, 1e-9);
    assert_close(f->value[41], 38.4, 1e-9);      /* AU6 left x 0.8 */
    assert_close(f->value[42], 0, 0);
    assert_close(f->value[6], 20, 1e-9);         /* AU12 x 0.5 */
    assert_close(f->value[7], 20, 1e-9);
    assert_close(f->value[3], 80, 1e-9);         /* AU26 x the default 0.5 */
    assert_close(a->frames[0].value[12], 0, 0);  /* neutral at start */
    assert_close(a->frames[45].value[12], 0, 1e-12);   /* t = 1.8: after the end, before the wink */
    /* the wink: RAISE_LEFT_MOUTH_CORNER = AU12 on the left, amount 1 (t = 2.3) */
    assert_close(a->frames[57].value[12], 100, 1e-9);
    assert_close(a->frames[57].value[13], 0, 1e-12);
    assert_close(a->frames[57].value[6], 40, 1e-9);
    fface_fap_anim_free(a);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_aulib_free(aus);
    fface_library_free(lib);
}

static void realise_aus_fails(const char *xml, int code, long line, const char *msg)
{
    fface_library *lib = library();
    fface_aulib *aus = test_aus();
    fface_bml_doc *doc = read_ok(xml);
    fface_bml_realised *r = (fface_bml_realised *)1;
    fface_error err;
    int rc = realise_aus(doc, lib, aus, &r, &err);
    if (rc != code || err.line != line || !strstr(err.message, msg))
        fprintf(stderr, "got %d %s:%ld: %s (wanted %d at line %ld, '%s')\n", rc, err.file, err.line, err.message, code,
                line, msg);
    assert_int_equal(rc, code);
    assert_null(r);
    assert_int_equal(err.line, line);
    assert_non_null(strstr(err.message, msg));
    fface_bml_free(doc);
    fface_aulib_free(aus);
    fface_library_free(lib);
}

static void test_aus_errors(void **state)
{
    (void)state;
    realise_aus_fails(BLOCKX "<ext:faceFacs id=\"x\" au=\"2\" start=\"0\"/></bml>", FFACE_ENOTFOUND, 2,
                      "<faceFacs id=\"x\"> au: AU2 is not in the AU library test-aus");
    realise_aus_fails(BLOCKX "<faceLexeme id=\"u\" lexeme=\"RAISE_MOUTH_CORNERS\"/>\n<faceLexeme id=\"b\" "
                      "lexeme=\"RAISE_BROWS\" start=\"0\"/></bml>",
                      FFACE_ENOTFOUND, 3, "<faceLexeme id=\"b\"> lexeme RAISE_BROWS (AUs 1 2): AU2 is not in the AU library test-aus");
    read_fails(BLOCKX "<ext:faceFacs id=\"x\" au=\"12\" side=\"MIDDLE\"/></bml>", FFACE_ENOTFOUND, 2,
               "<faceFacs> side 'MIDDLE' is not one of BOTH, LEFT, RIGHT");
    read_fails(BLOCKX "<ext:faceFacs id=\"x\" au=\"12\" amount=\"1.5\"/></bml>", FFACE_ERANGE, 2,
               "<faceFacs> amount = 1.5 is outside [0, 1]");
    read_fails(BLOCKX "<ext:faceFacs id=\"x\" au=\"12\" amount=\"much\"/></bml>", FFACE_EPARSE, 2,
               "<faceFacs> amount: 'much' is not a number");
    read_fails(BLOCKX "\n<ext:faceFacs id=\"x\" au=\"12.5\"/></bml>", FFACE_ESCHEMA, 3,
               "<faceFacs id=\"x\"> needs au, an action unit number 1..99");
    read_fails(BLOCKX "<ext:faceFacs id=\"x\" side=\"LEFT\"/></bml>", FFACE_ESCHEMA, 2, "needs au");
    read_fails(BLOCKX "<ext:faceFacs id=\"x\" au=\"100\"/></bml>", FFACE_ERANGE, 2, "<faceFacs> au = 100 is outside [1, 99]");
    /* another element of the core extensions' namespace: skipped with a warning */
    fface_bml_doc *doc = read_ok(BLOCKX "<ext:faceShift id=\"x\" lexeme=\"RAISE_BROWS\"/></bml>");
    assert_int_equal(doc->n, 0);
    assert_int_equal(doc->nwarnings, 1);
    assert_non_null(strstr(doc->warnings[0].message, "<ext:faceShift> skipped: an extension of another namespace"));
    fface_bml_free(doc);
}

/* Every core lexeme realises (the bundled AU library) and moves the FAP its AUs name the way they
 * name (sign 0 would mean: that FAP stays still). */
static void test_core_lexemes(void **state)
{
    (void)state;
    static const struct { const char *lexeme; int fap; double sign; } core[] = {
        {"OBLIQUE_BROWS", 31, 1}, {"RAISE_BROWS", 35, 1}, {"RAISE_LEFT_BROW", 35, 1}, {"RAISE_RIGHT_BROW", 36, 1},
        {"LOWER_BROWS", 37, 1}, {"LOWER_LEFT_BROW", 37, 1}, {"LOWER_RIGHT_BROW", 38, 1},
        {"LOWER_MOUTH_CORNERS", 59, -1}, {"LOWER_LEFT_MOUTH_CORNER", 59, -1}, {"LOWER_RIGHT_MOUTH_CORNER", 60, -1},
        {"RAISE_MOUTH_CORNERS", 59, 1}, {"RAISE_LEFT_MOUTH_CORNER", 59, 1}, {"RAISE_RIGHT_MOUTH_CORNER", 60, 1},
        {"OPEN_MOUTH", 3, 1}, {"OPEN_LIPS", 52, -1}, {"WIDEN_EYES", 19, -1}, {"CLOSE_EYES", 19, 1}};
    fface_library *lib = library();
    for (size_t i = 0; i < sizeof core / sizeof *core; i++) {
        char xml[512];
        snprintf(xml, sizeof xml, BLOCKX "<faceLexeme id=\"f\" lexeme=\"%s\" amount=\"1\" " HOLD "/></bml>", core[i].lexeme);
        fface_bml_doc *doc = read_ok(xml);
        fface_bml_realised *r = NULL;
        fface_error err;
        int rc = realise_aus(doc, lib, NULL, &r, &err);
        if (rc) fprintf(stderr, "%s: %s\n", core[i].lexeme, err.message);
        assert_int_equal(rc, FFACE_OK);
        fface_fap_anim *a = sample(r);
        double v = a->frames[20].value[core[i].fap];
        if (core[i].sign ? !(v * core[i].sign > 0) : v != 0)
            fail_msg("%s: FAP %d is %g", core[i].lexeme, core[i].fap, v);
        fface_fap_anim_free(a);
        fface_bml_realised_free(r);
        fface_bml_free(doc);
    }
    fface_library_free(lib);
}

/* ==== BML out of a face written as AUs ==== */

/* A plan's face track showing `smile` (AU6 left at 0.5 + AU12; test-aus.xml: FAP 12 and 13 100, 6
 * and 7 40, 41 24) at 0.8 then 0.6 of its apex: written as ff:faceFap with the exact keys and one
 * ext:faceFacs per AU (amount intensity x 0.8), read back to the same frames. */
static void test_write_facs(void **state)
{
    (void)state;
    static const char libxml[] = "<library name=\"t\"><expression name=\"neutral\"/><expression name=\"smile\">"
                                 "<au name=\"AU6\" intensity=\"0.5\" side=\"left\"/><au name=\"AU12\"/></expression></library>";
    fface_aulib *aus = test_aus();
    fface_library_opts lo = {.aus = aus};
    fface_library *lib = NULL;
    fface_error err;
    assert_int_equal(fface_library_load_memory_with(libxml, strlen(libxml), "t.xml", &lo, &lib, &err), FFACE_OK);
    const fface_expr *smile = fface_library_find(lib, "smile");
    assert_int_equal(smile->n_aus, 2);
    fface_keytrack *tr = fface_keytrack_alloc(FFACE_NFAPS + 1);
    unsigned char used[FFACE_NFAPS + 1] = {0};
    static const double times[] = {0, 0.4, 1.0, 1.4}, level[] = {0, 0.8, 0.6, 0};
    for (int k = 0; k < 4; k++) {
        double v[FFACE_NFAPS + 1] = {0};
        for (size_t i = 0; i < smile->n; i++) {
            v[smile->v[i].fap] = level[k] * smile->v[i].value;
            used[smile->v[i].fap] = 1;
        }
        fface_key key = {.t = times[k], .role = level[k] > 0 ? FFACE_KEY_TARGET : FFACE_KEY_REST, .owner = 0};
        assert_int_equal(fface_keytrack_add(tr, &key, v), FFACE_OK);
    }
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    const char *names[] = {"smile"};
    fface_apml_doc speech = {0};
    fface_bml_out o = {.id = "w", .speech = &speech, .duration = 2, .face = tr, .face_used = used, .face_names = names,
                       .nface = 1, .library = lib, .aus = aus};
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    assert_int_equal(fface_bml_write(fp, &o, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(text, "xmlns:ext=\"http://www.bml-initiative.org/bml/coreextensions-1.0\""));
    assert_non_null(strstr(text, "<ff:faceFap id=\"face1\" ff:expression=\"smile\" start=\"0\" attackPeak=\"0.4\""));
    assert_non_null(strstr(text, "<ext:faceFacs id=\"face1_au1\" au=\"6\" side=\"LEFT\" amount=\"0.4\" start=\"0\" "
                                 "attackPeak=\"0.4\" relax=\"1\" end=\"1.4\" ff:track=\"face\"/>"));
    assert_non_null(strstr(text, "<ext:faceFacs id=\"face1_au2\" au=\"12\" side=\"BOTH\" amount=\"0.8\""));
    fface_bml_doc *back = read_ok(text);
    assert_int_equal(back->n, 3);
    fface_bml_realised *r = NULL;
    assert_int_equal(realise_aus(back, lib, aus, &r, &err), FFACE_OK);
    assert_int_equal(back->items[1].covered, 1);   /* the faceFacs: realised by the keys of ff:track face */
    assert_int_equal(back->items[2].covered, 1);
    assert_int_equal(r->behaviour_track[1], r->behaviour_track[0]);
    assert_int_equal(r->ntracks, 1);
    fface_fap_anim *a = sample(r);
    size_t cursor = 0;
    double v[FFACE_NFAPS + 1];
    for (long n = 0; n < a->nframes; n++) {
        fface_keytrack_eval(tr, (double)n / 25, &cursor, v);
        for (int k = 1; k <= FFACE_NFAPS; k++)
            if (used[k]) assert_true(a->frames[n].value[k] == v[k]);
    }
    assert_close(a->frames[10].value[12], 80, 1e-9);   /* t = 0.4: 0.8 x 100 */
    fface_fap_anim_free(a);
    /* written again from the realisation: the faceFacs stay covered, without keys of their own */
    fface_bml_out o2 = {.id = "w", .speech = back->speech, .duration = r->duration, .source = back, .realised = r};
    free(text);
    text = NULL;
    fp = open_memstream(&text, &len);
    assert_int_equal(fface_bml_write(fp, &o2, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(text, "end=\"1.4\" ff:track=\"face\"/>"));
    fface_bml_doc *again = read_ok(text);
    fface_bml_realised *r2 = NULL;
    assert_int_equal(realise_aus(again, lib, aus, &r2, &err), FFACE_OK);
    assert_int_equal(r2->ntracks, 1);
    fface_bml_realised_free(r2);
    fface_bml_free(again);
    fface_bml_realised_free(r);
    fface_bml_free(back);
    free(text);
    fface_keytrack_free(tr);
    fface_library_free(lib);
    fface_aulib_free(aus);
}

/* A faceFacs read from BML and written back keeps its au, side, amount and sync times, no keys:
 * read again it gives the same frames. */
static void test_facs_round_trip(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_aulib *aus = test_aus();
    fface_bml_doc *doc = read_ok(BLOCKX "<ext:faceFacs id=\"c\" au=\"6\" side=\"LEFT\" amount=\"0.8\" start=\"0.1\"/>"
                                 "<faceLexeme id=\"u\" lexeme=\"RAISE_MOUTH_CORNERS\" start=\"c:attackPeak\"/></bml>");
    fface_bml_realised *r = NULL;
    fface_error err;
    assert_int_equal(realise_aus(doc, lib, aus, &r, &err), FFACE_OK);
    fface_fap_anim *a = sample(r);
    fface_bml_out o = {.id = "rt", .speech = doc->speech, .duration = r->duration, .source = doc, .realised = r};
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    assert_int_equal(fface_bml_write(fp, &o, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(text, "<ext:faceFacs id=\"c\" au=\"6\" side=\"LEFT\" amount=\"0.8\" start=\"0.1\""));
    assert_null(strstr(text, "ff:keys"));
    fface_bml_doc *back = read_ok(text);
    fface_bml_realised *r2 = NULL;
    assert_int_equal(realise_aus(back, lib, aus, &r2, &err), FFACE_OK);
    fface_fap_anim *b = sample(r2);
    assert_int_equal(a->nframes, b->nframes);
    for (long n = 0; n < a->nframes; n++)
        for (int k = 1; k <= FFACE_NFAPS; k++) assert_true(a->frames[n].value[k] == b->frames[n].value[k]);
    fface_fap_anim_free(a);
    fface_fap_anim_free(b);
    fface_bml_realised_free(r);
    fface_bml_realised_free(r2);
    fface_bml_free(back);
    fface_bml_free(doc);
    free(text);
    fface_aulib_free(aus);
    fface_library_free(lib);
}

/* ==== Round trip ==== */

static void test_round_trip(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(BLOCK SPEECH3
                                 "<head id=\"n\" lexeme=\"NOD\" repetition=\"3\" start=\"s:x\"/>"
                                 "<head id=\"s2\" lexeme=\"SHAKE\" start=\"0.2\" end=\"n:stroke\"/>"
                                 "<gaze id=\"g\" target=\"camera\" offsetDirection=\"UP\" offsetAngle=\"7\" influence=\"HEAD\" "
                                 "start=\"s:start\" end=\"s:z\"/>"
                                 "<faceLexeme id=\"l\" lexeme=\"surprise\" start=\"0.1\" end=\"n:relax\"/></bml>");
    fface_bml_realised *r = realise_ok(doc, lib, 25);
    fface_fap_anim *a = sample(r);
    fface_bml_out o = {.id = "rt", .speech = doc->speech, .duration = r->duration, .source = doc, .realised = r};
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    fface_error err;
    assert_int_equal(fface_bml_write(fp, &o, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(text, "<head id=\"n\" lexeme=\"NOD\""));
    assert_non_null(strstr(text, "ff:keys="));
    fface_bml_doc *back = read_ok(text);
    assert_string_equal(back->id, "rt");
    assert_int_equal(back->speech->nwords, 3);
    assert_int_equal(back->n, doc->n);
    fface_bml_realised *r2 = realise_ok(back, lib, 25);
    assert_int_equal(r2->nframes, r->nframes);
    fface_fap_anim *b = sample(r2);
    for (long n = 0; n < a->nframes; n++)
        for (int k = 1; k <= FFACE_NFAPS; k++) {
            assert_int_equal(a->frames[n].active[k], b->frames[n].active[k]);
            assert_true(a->frames[n].value[k] == b->frames[n].value[k]);
        }
    fface_fap_anim_free(a);
    fface_fap_anim_free(b);
    fface_bml_realised_free(r);
    fface_bml_realised_free(r2);
    fface_bml_free(back);
    fface_bml_free(doc);
    free(text);
    fface_library_free(lib);
}

/* ==== Errors ==== */

static void test_read_errors(void **state)
{
    (void)state;
    read_fails(BLOCK "\n<head id=\"h\" id=\"i\" lexeme=\"NOD\"/></bml>", FFACE_EPARSE, 2, "Attribute id redefined");
    read_fails("<apml>\n</apml>", FFACE_ESCHEMA, 1, "the root element is <apml>");
    read_fails("<bml xmlns=\"urn:other\" id=\"b\"/>", FFACE_ESCHEMA, 1, "of another namespace");
    read_fails(BLOCK "\n<dance id=\"d\"/></bml>", FFACE_ENOTFOUND, 2, "unknown BML behaviour <dance>");
    read_fails(BLOCK "\n<ff:wink id=\"d\"/></bml>", FFACE_ENOTFOUND, 2, "unknown fuzzyface extension behaviour <ff:wink>");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"WOBBLE\"/></bml>", FFACE_ENOTFOUND, 2, "lexeme 'WOBBLE' is not one of NOD");
    read_fails(BLOCK "\n<head id=\"h\"/></bml>", FFACE_ESCHEMA, 2, "lacks the required attribute 'lexeme'");
    read_fails(BLOCK "\n<head lexeme=\"NOD\"/></bml>", FFACE_ESCHEMA, 2, "<head> lacks the required attribute 'id'");
    read_fails(BLOCK "<head id=\"h\" lexeme=\"NOD\"/>\n<gaze id=\"h\" target=\"camera\"/></bml>", FFACE_EDUP, 2,
               "id 'h' already given on line 1");
    read_fails(BLOCK SPEECH3 "\n<speech id=\"t\"><text>x</text></speech></bml>", FFACE_EUNSUPPORTED, 2, "a second <speech>");
    read_fails(BLOCK "\n<speech id=\"t\" start=\"h:end\"><text>x</text></speech></bml>", FFACE_EUNSUPPORTED, 2,
               "not at a reference");
    read_fails(BLOCK "\n<speech id=\"t\"/></bml>", FFACE_ESCHEMA, 2, "has no <text>");
    read_fails(BLOCK "<speech id=\"t\"><text>a <sync id=\"k\"/>b\n<sync id=\"k\"/></text></speech></bml>", FFACE_EDUP, 2,
               "sync point 'k' already given");
    read_fails(BLOCK "\n<gaze id=\"g\"/></bml>", FFACE_ESCHEMA, 2, "lacks the required attribute 'target'");
    read_fails(BLOCK "\n<gaze id=\"g\" target=\"camera\" offsetDirection=\"NORTH\"/></bml>", FFACE_ENOTFOUND, 2,
               "offsetDirection 'NORTH'");
    read_fails(BLOCK "\n<gaze id=\"g\" target=\"camera\" influence=\"TOES\"/></bml>", FFACE_ENOTFOUND, 2, "influence 'TOES'");
    read_fails(BLOCK "\n<gaze id=\"g\" target=\"camera\" offsetAngle=\"120\"/></bml>", FFACE_ERANGE, 2, "offsetAngle = 120");
    read_fails(BLOCK "\n<faceFacs id=\"f\"/></bml>", FFACE_ESCHEMA, 2, "needs au");
    read_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"joy\" amount=\"2\"/></bml>", FFACE_ERANGE, 2, "amount = 2");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" repetition=\"1.5\"/></bml>", FFACE_ERANGE, 2, "not an integer");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" start=\"-1\"/></bml>", FFACE_EINVAL, 2, "start = -1 s is before 0");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" start=\"a:b:c\"/></bml>", FFACE_EPARSE, 2, "is not a time");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0:0:1:2\"/></bml>", FFACE_EPARSE, 2, "ff:keys: key 1");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"1:0:0:0:0:0:0:0 0.5:0:0:0:0:0:0:0\"/></bml>", FFACE_EPARSE, 2,
               "nondecreasing");
    read_fails(BLOCK "\n<ff:faceFap id=\"f\"><ff:fap num=\"31\"/></ff:faceFap></bml>", FFACE_ESCHEMA, 2, "needs num");
    read_fails(BLOCK "<ff:faceFap id=\"f\"><ff:fap num=\"31\" value=\"1\"/>\n<ff:fap num=\"31\" value=\"2\"/></ff:faceFap></bml>",
               FFACE_EDUP, 2, "FAP 31 given twice");
    read_fails(BLOCK "\n<ff:faceFap id=\"f\"/></bml>", FFACE_ESCHEMA, 2, "moves no FAP");
    read_fails(BLOCK "\n<ff:faceFap id=\"f\" ff:faps=\"99\" ff:keys=\"0:0:0:0:0:1\"/></bml>", FFACE_ERANGE, 2,
               "'99' is not a FAP number");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:emphasis words=\"3\"/>b</text></speech></bml>", FFACE_ERANGE, 2,
               "covers more words");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:pause/>b</text></speech></bml>", FFACE_ESCHEMA, 2, "lacks the attribute 'sec'");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:hum/>b</text></speech></bml>", FFACE_ENOTFOUND, 2, "<ff:hum>");
    read_fails("<!DOCTYPE bml>\n<bml/>", FFACE_EPARSE, 1, "DOCTYPE");
    fface_bml_doc *doc;
    fface_error err;
    assert_int_equal(fface_bml_load("/nonexistent/x.bml", &doc, &err), FFACE_EIO);
    assert_int_equal(fface_bml_sniff("<?xml version=\"1.0\"?><bml:bml xmlns:bml=\"u\">", 44), 1);
    assert_int_equal(fface_bml_sniff("<fml-apml>", 10), 0);
}

static void test_sync_errors(void **state)
{
    (void)state;
    realise_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" start=\"nobody:end\"/></bml>", FFACE_ENOTFOUND, 2,
                  "<head id=\"h\"> start 'nobody:end': no behaviour 'nobody'");
    realise_fails(BLOCK SPEECH3 "\n<head id=\"h\" lexeme=\"NOD\" start=\"s:q\"/></bml>", FFACE_ENOTFOUND, 2,
                  "speech 's' has no sync point 'q'");
    realise_fails(BLOCK "<head id=\"h\" lexeme=\"NOD\"/>\n<gaze id=\"g\" target=\"camera\" start=\"h:attackPeak\"/></bml>",
                  FFACE_ENOTFOUND, 2, "a head has no sync point 'attackPeak'");
    realise_fails(BLOCK "<head id=\"a\" lexeme=\"NOD\" start=\"b:end\"/>\n<head id=\"b\" lexeme=\"NOD\" start=\"a:relax\"/></bml>",
                  FFACE_EINVAL, 2, "circular sync references: a -> b -> a");
    realise_fails(BLOCK "\n<head id=\"a\" lexeme=\"NOD\" start=\"a:end\"/></bml>", FFACE_EINVAL, 2,
                  "refers to its own sync point 'end', which nothing constrains");
    realise_fails(BLOCK "\n<head id=\"a\" lexeme=\"NOD\" start=\"a:end\" end=\"a:start\"/></bml>", FFACE_EINVAL, 2,
                  "circular sync references among its own sync points");
    realise_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"joy\" start=\"2\" end=\"1\"/></bml>", FFACE_EINVAL, 2,
                  "<faceLexeme id=\"f\"> end (1 s) comes before start (2 s): a negative duration");
    realise_fails(BLOCK "<head id=\"a\" lexeme=\"NOD\" start=\"0.1\"/>\n<gaze id=\"g\" target=\"camera\" start=\"a:start-1\"/></bml>",
                  FFACE_EINVAL, 2, "start is at -0.9 s, before 0");
    realise_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"SMIRK\"/></bml>", FFACE_ENOTFOUND, 2,
                  "lexeme 'SMIRK' is neither in lexemes.csv nor an expression of the library");
    realise_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"complex:masked(joy,smugness)\"/></bml>", FFACE_ENOTFOUND, 2,
                  "no expression 'smugness'");
    realise_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"complex:hidden(joy)\"/></bml>", FFACE_ENOTFOUND, 2,
                  "unknown complex affect 'hidden'");
    /* a chain of references longer than the realiser follows (its recursion is bounded) */
    size_t cap = 200000, len = 0;
    char *chain = malloc(cap);
    len += (size_t)snprintf(chain + len, cap - len, BLOCK "\n");
    for (int i = 1100; i >= 1; i--)   /* the first depends on the next, and so on */
        len += (size_t)snprintf(chain + len, cap - len, "<head id=\"h%d\" lexeme=\"NOD\" start=\"h%d:end\"/>", i, i - 1);
    len += (size_t)snprintf(chain + len, cap - len, "<head id=\"h0\" lexeme=\"NOD\" start=\"0\"/>");
    snprintf(chain + len, cap - len, "</bml>");
    realise_fails(chain, FFACE_ERANGE, 2, "a chain of more than 1000 sync references");
    free(chain);
    /* an open start the profile would put before 0 starts at 0 */
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(BLOCK "<faceLexeme id=\"f\" lexeme=\"joy\" end=\"0.5\"/></bml>");
    fface_bml_realised *r = realise_ok(doc, lib, 25);
    assert_close(doc->items[0].t[FFACE_BML_START], 0, 0);
    assert_close(doc->items[0].t[FFACE_BML_READY], 0.1, 1e-12);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_library_free(lib);
}

static void test_params_and_pad(void **state)
{
    (void)state;
    fface_bml_params *p;
    fface_error err;
    assert_int_equal(fface_bml_params_load_bundled(&p, &err), FFACE_OK);
    fface_bml_params_free(p);
    int16_t *s = calloc(10, sizeof *s);
    fface_speech sp = {.samples = s, .nsamples = 10, .rate = 100, .duration = 0.1};
    assert_int_equal(fface_bml_pad_speech(&sp, 0.1, &err), FFACE_OK);
    assert_int_equal(sp.nsamples, 10);
    assert_int_equal(fface_bml_pad_speech(&sp, 0.255, &err), FFACE_OK);
    assert_int_equal(sp.nsamples, 26);
    assert_close(sp.duration, 0.26, 1e-12);
    assert_int_equal(sp.samples[25], 0);
    assert_int_equal(fface_bml_pad_speech(&sp, -1, &err), FFACE_EINVAL);
    free(sp.samples);
    assert_string_equal(fface_bml_kind_name(FFACE_BML_FACEFAP), "ff:faceFap");
    assert_string_equal(fface_bml_sync_name(FFACE_BML_FACELEXEME, FFACE_BML_READY), "attackPeak");
    assert_null(fface_bml_sync_name(FFACE_BML_GAZE, FFACE_BML_STROKE));
    assert_null(fface_bml_sync_name(FFACE_BML_HEAD, 99));
}

/* Windows sampled in turn with one cursor array are fface_bml_sample, exactly. */
static void test_sample_frames(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_bml_doc *doc = read_ok(BLOCK "<head id=\"h\" lexeme=\"NOD\" amount=\"0.5\" repetition=\"2\" start=\"1\" end=\"2.3\"/>"
                                       "<gaze id=\"g\" target=\"camera\" offsetDirection=\"LEFT\" offsetAngle=\"10\" "
                                       "start=\"0.2\" end=\"0.6\"/>"
                                       "<faceLexeme id=\"l\" lexeme=\"joy\" amount=\"0.5\" start=\"0.5\" end=\"2.5\"/></bml>");
    fface_bml_realised *r = realise_ok(doc, lib, 40);
    fface_fap_anim *whole = sample(r);
    assert_int_equal(whole->nframes, r->nframes);
    assert_true(r->ntracks >= 2 && r->nframes >= 100);
    fface_error err;
    size_t *cur = calloc(r->ntracks, sizeof *cur);
    fface_fap_frame w[9];
    for (long first = 0; first < r->nframes; first += 9) {
        size_t n = r->nframes - first < 9 ? (size_t)(r->nframes - first) : 9;
        for (size_t i = 0; i < n; i++) {
            fface_fap_frame_clear(&w[i]);
            w[i].number = first + (long)i;
        }
        assert_int_equal(fface_bml_sample_frames(r, cur, w, n, &err), FFACE_OK);
        for (size_t i = 0; i < n; i++) assert_true(fface_fap_frame_equal(&w[i], &whole->frames[first + (long)i]));
    }
    assert_true(whole->frames[60].active[48] && whole->frames[60].value[48] != 0);   /* the nod at 1.5 s */
    /* errors: a frame past the end (nothing written), NULLs */
    fface_fap_frame_clear(&w[0]);
    fface_fap_frame_clear(&w[1]);
    w[1].number = r->nframes;
    assert_int_equal(fface_bml_sample_frames(r, cur, w, 2, &err), FFACE_EINVAL);
    assert_false(w[0].active[48]);
    assert_int_equal(fface_bml_sample_frames(NULL, cur, w, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_bml_sample_frames(r, NULL, w, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_bml_sample_frames(r, cur, NULL, 1, &err), FFACE_EINVAL);
    free(cur);
    fface_fap_anim_free(whole);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    fface_library_free(lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corpus_block), cmocka_unit_test(test_head),        cmocka_unit_test(test_gaze),
        cmocka_unit_test(test_face_and_refs), cmocka_unit_test(test_round_trip), cmocka_unit_test(test_read_errors),
        cmocka_unit_test(test_sync_errors),   cmocka_unit_test(test_params_and_pad), cmocka_unit_test(test_aus_layer),
        cmocka_unit_test(test_aus_errors),    cmocka_unit_test(test_core_lexemes), cmocka_unit_test(test_write_facs),
        cmocka_unit_test(test_facs_round_trip), cmocka_unit_test(test_sample_frames),
    };
    return cmocka_run_group_tests_name("anim_bml", tests, NULL, NULL);
}
