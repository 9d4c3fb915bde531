/* Tests of the BML reader's less travelled paths (bml.c): every warning (attributes and elements it
 * leaves out, other namespaces, behaviours it does not realise, a block without id), the speech's
 * marks with their defaults and errors, the ff:keys and ff:faps syntax checks, ff:faceFap's
 * children, sync points, and each error with its line. Expected values follow from the documents.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/anim/bml.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fap.h"
#include "testutil.h"

#define NS "xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" xmlns:ff=\"urn:fuzzyface:bml:1.0\""
#define BLOCK "<bml " NS " id=\"b\">"

static fface_bml_doc *read_ok(const char *xml)
{
    fface_bml_doc *doc = NULL;
    fface_error err;
    fface_error_clear(&err);
    int rc = fface_bml_read_memory(xml, strlen(xml), "t.bml", &doc, &err);
    if (rc) fprintf(stderr, "unexpected: %s:%ld: %s\n", err.file, err.line, err.message);
    assert_int_equal(rc, FFACE_OK);
    return doc;
}

static void read_fails(const char *xml, int code, long line, const char *msg)
{
    fface_bml_doc *doc = (fface_bml_doc *)1;
    fface_error err;
    fface_error_clear(&err);
    int rc = fface_bml_read_memory(xml, strlen(xml), "bad.bml", &doc, &err);
    if (rc != code || err.line != line || !strstr(err.message, msg))
        fprintf(stderr, "got %d %s:%ld: %s (wanted %d at line %ld, '%s')\n", rc, err.file, err.line, err.message, code,
                line, msg);
    assert_int_equal(rc, code);
    assert_null(doc);
    assert_string_equal(err.file, "bad.bml");
    assert_int_equal(err.line, line);
    assert_non_null(strstr(err.message, msg));
}

/* Warning i of doc is at line and holds msg. */
static void warned(const fface_bml_doc *doc, size_t i, long line, const char *msg)
{
    assert_true(i < doc->nwarnings);
    if (doc->warnings[i].line != line || !strstr(doc->warnings[i].message, msg))
        fprintf(stderr, "warning %zu: %ld: %s (wanted line %ld, '%s')\n", i, doc->warnings[i].line,
                doc->warnings[i].message, line, msg);
    assert_int_equal(doc->warnings[i].line, line);
    assert_non_null(strstr(doc->warnings[i].message, msg));
}

static void test_warnings(void **state)
{
    (void)state;
    fface_bml_doc *d = read_ok("<bml " NS " xmlns:x=\"urn:x\" characterId=\"c\" x:mood=\"calm\" color=\"red\">\n"
                               "<x:dance id=\"d\"/>\n"
                               "<gesture id=\"g\" lexeme=\"BEAT\"/>\n"
                               "<required><head id=\"h\" lexeme=\"NOD\" style=\"big\" ff:track=\"t\"/></required>\n"
                               "<speech id=\"s\" xml:lang=\"fr\" mood=\"x\"><description>d</description>"
                               "<text>un <b>deux</b> <![CDATA[trois]]></text><text>again</text></speech>\n"
                               "<wait id=\"w\"/>\n"
                               "</bml>");
    assert_string_equal(d->id, "");
    assert_string_equal(d->speech->lang, "fr");
    assert_string_equal(d->speech_id, "s");
    assert_int_equal(d->speech->nwords, 2);   /* un and trois: the text inside <b> is skipped with it */
    assert_int_equal(d->n, 1);
    assert_string_equal(d->items[0].id, "h");
    assert_string_equal(d->items[0].track, "t");
    assert_int_equal(d->nwarnings, 11);
    warned(d, 0, 1, "<bml> has no id");
    warned(d, 1, 1, "<bml id=\"\"> attribute x:mood ignored");
    warned(d, 2, 1, "<bml id=\"\"> attribute color ignored");
    warned(d, 3, 2, "<x:dance> skipped: an extension of another namespace (urn:x)");
    warned(d, 4, 3, "<gesture id=\"g\"> skipped: a hand gesture");
    warned(d, 5, 4, "<head id=\"h\"> attribute style ignored");
    warned(d, 6, 5, "<speech id=\"s\"> attribute mood ignored");
    warned(d, 7, 5, "<speech id=\"s\"> child <description> ignored");
    warned(d, 8, 5, "<b> inside the speech text ignored");
    warned(d, 9, 5, "<speech id=\"s\"> child <text> ignored");
    warned(d, 10, 6, "<wait id=\"w\"> skipped: waiting on events");
    fface_bml_free(d);
    /* a block's language without a speech, and a faceFacs of the core extensions' namespace */
    d = read_ok("<bml " NS " xmlns:bmlt=\"http://www.bml-initiative.org/bml/coreextensions-1.0\" id=\"b\" xml:lang=\"de\">"
                "<bmlt:faceFacs id=\"f\" au=\"12\" side=\"LEFT\"/></bml>");
    assert_string_equal(d->speech->lang, "de");
    assert_int_equal(d->nwarnings, 0);
    assert_int_equal(d->n, 1);
    assert_int_equal(d->items[0].kind, FFACE_BML_FACEFACS);
    assert_int_equal(d->items[0].au, 12);
    assert_string_equal(d->items[0].side, "LEFT");
    fface_bml_free(d);
}

/* ff:pause, ff:boundary and ff:emphasis with their defaults; a late speech start is a pause. */
static void test_marks(void **state)
{
    (void)state;
    fface_bml_doc *d = read_ok(BLOCK "<speech id=\"s\" start=\"1.5\"><text>a <ff:boundary/>b <ff:boundary type=\"HH\"/>"
                               "<ff:emphasis/>c <ff:emphasis level=\"strong\" x-pitchaccent=\"Lstar\" words=\"2\"/>d e "
                               "<ff:emphasis level=\"weak\"/>f <ff:pause sec=\"0.25\"/>g</text></speech></bml>");
    const fface_apml_doc *a = d->speech;
    assert_int_equal(a->nwords, 7);
    assert_int_equal(a->ntags, 7);
    assert_int_equal(a->tags[0].elem, FFACE_APML_PAUSE);
    assert_close(a->tags[0].sec, 1.5, 0);
    assert_int_equal(a->tags[0].first, 0);
    assert_int_equal(a->tags[1].elem, FFACE_APML_BOUNDARY);
    assert_string_equal(a->tags[1].type, "LL");
    assert_int_equal(a->tags[1].first, 1);
    assert_string_equal(a->tags[2].type, "HH");
    assert_int_equal(a->tags[3].elem, FFACE_APML_EMPHASIS);
    assert_int_equal(a->tags[3].level, FFACE_CF_LEVEL_MEDIUM);
    assert_string_equal(a->tags[3].pitchaccent, "Hstar");
    assert_int_equal(a->tags[3].first, 2);
    assert_int_equal(a->tags[3].end, 3);
    assert_int_equal(a->tags[4].level, FFACE_CF_LEVEL_STRONG);
    assert_string_equal(a->tags[4].pitchaccent, "Lstar");
    assert_int_equal(a->tags[4].first, 3);
    assert_int_equal(a->tags[4].end, 5);
    assert_int_equal(a->tags[5].level, FFACE_CF_LEVEL_WEAK);
    assert_int_equal(a->tags[6].elem, FFACE_APML_PAUSE);
    assert_close(a->tags[6].sec, 0.25, 0);
    assert_int_equal(a->tags[6].first, 6);
    fface_bml_free(d);
    /* start="0" adds no pause */
    d = read_ok(BLOCK "<speech id=\"s\" start=\"0\"><text>a</text></speech></bml>");
    assert_int_equal(d->speech->ntags, 0);
    fface_bml_free(d);
}

static void test_speech_errors(void **state)
{
    (void)state;
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:boundary type=\"XX\"/></text></speech></bml>", FFACE_ENOTFOUND, 2,
               "<boundary> type 'XX' is not one of L, H, LL, HH, LH, HL");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:emphasis level=\"loud\"/>b</text></speech></bml>", FFACE_ENOTFOUND, 2,
               "level 'loud' is not one of weak, medium, strong");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:emphasis x-pitchaccent=\"Q\"/>b</text></speech></bml>", FFACE_ENOTFOUND,
               2, "x-pitchaccent 'Q'");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:emphasis words=\"0\"/>b</text></speech></bml>", FFACE_ERANGE, 2,
               "words");
    read_fails(BLOCK "<speech id=\"t\"><text><ff:emphasis words=\"3\"/>a\n<ff:emphasis/>b c</text></speech></bml>",
               FFACE_EINVAL, 2, "<ff:emphasis> inside another one");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:pause sec=\"-1\"/>b</text></speech></bml>", FFACE_ERANGE, 2, "sec");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<ff:pause sec=\"x\"/>b</text></speech></bml>", FFACE_EPARSE, 2, "sec");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<sync/>b</text></speech></bml>", FFACE_ESCHEMA, 2,
               "<sync> lacks the required attribute 'id'");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<sync id=\"start\"/>b</text></speech></bml>", FFACE_EDUP, 2,
               "sync point 'start' already given (start and end are the speech's own)");
    read_fails(BLOCK "<speech id=\"t\"><text>a\n<sync id=\"end\"/>b</text></speech></bml>", FFACE_EDUP, 2,
               "(start and end are the speech's own)");
    read_fails(BLOCK "\n<speech id=\"t\" start=\"-2\"><text>x</text></speech></bml>", FFACE_EUNSUPPORTED, 2,
               "start '-2': a speech starts at seconds in [0,");
    read_fails(BLOCK "\n<speech id=\"t\" start=\"1e9\"><text>x</text></speech></bml>", FFACE_EUNSUPPORTED, 2, "start '1e9'");
    read_fails(BLOCK "<speech id=\"t\"><text>x</text></speech>\n<head id=\"t\" lexeme=\"NOD\"/></bml>", FFACE_EDUP, 2,
               "<head> id 't' already given on line 1");
}

static void test_behaviour_errors(void **state)
{
    (void)state;
    read_fails(BLOCK "\n<head id=\"a:b\" lexeme=\"NOD\"/></bml>", FFACE_ESCHEMA, 2, "<head> id 'a:b' contains ':'");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" amount=\"-2\"/></bml>", FFACE_ERANGE, 2, "amount");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" repetition=\"21\"/></bml>", FFACE_ERANGE, 2, "repetition");
    read_fails(BLOCK "\n<gaze id=\"g\" target=\"camera\" ff:yaw=\"3\"/></bml>", FFACE_ESCHEMA, 2,
               "<gaze id=\"g\"> ff:yaw and ff:pitch go together");
    read_fails(BLOCK "\n<gaze id=\"g\" target=\"camera\" ff:pitch=\"3\"/></bml>", FFACE_ESCHEMA, 2, "go together");
    read_fails(BLOCK "\n<faceLexeme id=\"f\"/></bml>", FFACE_ESCHEMA, 2,
               "<faceLexeme id=\"f\"> lacks the required attribute 'lexeme'");
    read_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"joy\" ff:faps=\"3 x\"/></bml>", FFACE_ERANGE, 2,
               "ff:faps: 'x' is not a FAP number 1..68");
    read_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"joy\" ff:faps=\"3.5\"/></bml>", FFACE_ERANGE, 2, "'3.5' is not a FAP");
    read_fails(BLOCK "\n<faceLexeme id=\"f\" lexeme=\"joy\" ff:faps=\"0\"/></bml>", FFACE_ERANGE, 2, "'0' is not a FAP");
    read_fails(BLOCK "\n<faceFacs id=\"f\" au=\"2.5\"/></bml>", FFACE_ESCHEMA, 2, "needs au, an action unit number 1..99");
    read_fails(BLOCK "\n<faceFacs id=\"f\" au=\"100\"/></bml>", FFACE_ERANGE, 2, "au");
    read_fails(BLOCK "\n<faceFacs id=\"f\" au=\"2\" side=\"TOP\"/></bml>", FFACE_ENOTFOUND, 2, "side 'TOP'");
    read_fails(BLOCK "\n<faceFacs id=\"f\" au=\"2\" amount=\"x\"/></bml>", FFACE_EPARSE, 2, "amount");
    /* ff:keys: too few fields, a bad number, a bad role, too many fields */
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0\"/></bml>", FFACE_EPARSE, 2,
               "<head id=\"h\"> ff:keys: key 1 is not t:tension:continuity:bias:role and 3 values");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0:0:1:2:x\"/></bml>", FFACE_EPARSE, 2, "key 1");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0:3:1:2:3\"/></bml>", FFACE_EPARSE, 2, "role 0, 1 or 2");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0:0.5:1:2:3\"/></bml>", FFACE_EPARSE, 2, "key 1");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"-1:0:0:0:0:1:2:3\"/></bml>", FFACE_EPARSE, 2, "key 1");
    read_fails(BLOCK "\n<head id=\"h\" lexeme=\"NOD\" ff:keys=\"0:0:0:0:0:1:2:3 1:0:0:0:1:1:2:3:4\"/></bml>", FFACE_EPARSE,
               2, "key 2");
    /* ff:faceFap */
    read_fails(BLOCK "\n<ff:faceFap id=\"f\" ff:faps=\"3\"/></bml>", FFACE_ESCHEMA, 2,
               "<ff:faceFap id=\"f\"> ff:faps without ff:keys");
    read_fails(BLOCK "<ff:faceFap id=\"f\">\n<fap num=\"3\" value=\"1\"/></ff:faceFap></bml>", FFACE_ENOTFOUND, 2,
               "<ff:faceFap id=\"f\"> takes <ff:fap num value> children, not <fap>");
    read_fails(BLOCK "<ff:faceFap id=\"f\" ff:faps=\"3\" ff:keys=\"0:0:0:0:0:1\">\n<ff:fap num=\"4\" value=\"1\"/>"
                     "</ff:faceFap></bml>", FFACE_EINVAL, 2, "has both ff:keys and <ff:fap> targets");
    read_fails(BLOCK "<ff:faceFap id=\"f\">\n<ff:fap num=\"3.5\" value=\"1\"/></ff:faceFap></bml>", FFACE_ESCHEMA, 2,
               "<ff:fap> needs num (an integer FAP number) and value");
    /* without num (a bug once: the FAP became -1, an index before the arrays of the realiser) */
    read_fails(BLOCK "<ff:faceFap id=\"f\">\n<ff:fap value=\"1\"/></ff:faceFap></bml>", FFACE_ESCHEMA, 2,
               "<ff:fap> needs num (an integer FAP number) and value");
    read_fails(BLOCK "<ff:faceFap id=\"f\">\n<ff:fap num=\"69\" value=\"1\"/></ff:faceFap></bml>", FFACE_ERANGE, 2, "num");
    read_fails(BLOCK "<ff:faceFap id=\"f\">\n<ff:fap num=\"3\" value=\"2e5\"/></ff:faceFap></bml>", FFACE_ERANGE, 2, "value");
    /* the block's own attributes */
    read_fails("<bml " NS " id=\"b\" ff:duration=\"-1\"/>", FFACE_ERANGE, 1, "<bml> duration = -1 is outside [0, 100000]");
    read_fails("<bml " NS " id=\"b\" ff:duration=\"long\"/>", FFACE_EPARSE, 1, "duration");
    read_fails("<bml:bml xmlns:bml=\"urn:other\" id=\"b\"/>", FFACE_ESCHEMA, 1,
               "the root element is <bml> of another namespace, not <bml> of");
    read_fails("<block id=\"b\"/>", FFACE_ESCHEMA, 1, "the root element is <block>, not <bml>");
}

/* What the reader keeps: ff:faceFap targets and keys, gaze eyes, the block's duration. */
static void test_kept_values(void **state)
{
    (void)state;
    fface_bml_doc *d = read_ok(BLOCK "<ff:faceFap id=\"f\" ff:expression=\"joy\"><ff:fap num=\"31\" value=\"-20.5\"/>"
                               "<ff:fap num=\"3\" value=\"100\"/></ff:faceFap>"
                               "<ff:faceFap id=\"k\" ff:faps=\"4 5\" ff:keys=\"0:0.5:0:-0.5:1:10:20\t0.4:0:0:0:2:30:40\"/>"
                               "<gaze id=\"g\" target=\"camera\" ff:yaw=\"0.25\" ff:pitch=\"-0.5\"/></bml>");
    assert_int_equal(d->n, 3);
    const fface_bml_behaviour *f = &d->items[0];
    assert_int_equal(f->kind, FFACE_BML_FACEFAP);
    assert_string_equal(f->lexeme, "joy");
    assert_int_equal(f->nfaps, 2);
    assert_int_equal(f->fap[0], 31);
    assert_close(f->value[0], -20.5, 0);
    assert_int_equal(f->fap[1], 3);
    const fface_bml_behaviour *k = &d->items[1];
    assert_int_equal(k->nkeys, 2);
    assert_int_equal(k->nfaps, 2);
    assert_close(k->keys[0].tcb.tension, 0.5, 0);
    assert_close(k->keys[0].tcb.bias, -0.5, 0);
    assert_int_equal(k->keys[0].role, 1);
    assert_close(k->keys[1].t, 0.4, 0);
    assert_close(k->keys[1].v[1], 40, 0);
    assert_int_equal(k->keys[1].role, 2);
    const fface_bml_behaviour *g = &d->items[2];
    assert_int_equal(g->exact_eyes, 1);
    assert_close(g->yaw, 0.25, 0);
    assert_close(g->pitch, -0.5, 0);
    assert_close(d->duration, -1, 0);
    fface_bml_free(d);
    d = read_ok("<bml " NS " id=\"b\" ff:duration=\"2.5\"/>");
    assert_close(d->duration, 2.5, 0);
    assert_int_equal(d->n, 0);
    fface_bml_free(d);
    /* a NULL name labels the messages "<memory>" */
    fface_error err;
    fface_bml_doc *doc;
    assert_int_equal(fface_bml_read_memory("<x/>", 4, NULL, &doc, &err), FFACE_ESCHEMA);
    assert_string_equal(err.file, "<memory>");
    assert_null(doc);
}

static void test_sync_names(void **state)
{
    (void)state;
    assert_string_equal(fface_bml_sync_name(FFACE_BML_SPEECH, FFACE_BML_START), "start");
    assert_string_equal(fface_bml_sync_name(FFACE_BML_SPEECH, FFACE_BML_END), "end");
    assert_null(fface_bml_sync_name(FFACE_BML_SPEECH, FFACE_BML_STROKE));
    assert_null(fface_bml_sync_name(FFACE_BML_HEAD, -1));
    assert_null(fface_bml_sync_name(FFACE_BML_HEAD, FFACE_BML_NSYNC));
    assert_string_equal(fface_bml_sync_name(FFACE_BML_HEAD, FFACE_BML_STROKE), "stroke");
    assert_string_equal(fface_bml_kind_name(FFACE_BML_GAZE), "gaze");
    assert_string_equal(fface_bml_kind_name(FFACE_BML_FACEFAP), "ff:faceFap");
    assert_string_equal(fface_bml_kind_name((fface_bml_kind)99), "?");
    assert_string_equal(fface_bml_kind_name((fface_bml_kind)-1), "?");
}

/* The realiser's and the sampler's refusals. */
static void test_realise_refusals(void **state)
{
    (void)state;
    fface_library *lib;
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&lib, &err), FFACE_OK);
    fface_bml_doc *d = read_ok(BLOCK "<speech id=\"s\"><text>a b</text></speech><head id=\"h\" lexeme=\"NOD\"/></bml>");
    double st[2] = {0, 0.5}, en[2] = {0.4, 0.9}, ac[2] = {0.1, 0.6};
    fface_speech sp = {.nwords = 2, .word_start = st, .word_end = en, .word_accent = ac, .duration = 1, .rate = 22050};
    fface_bml_opts o;
    fface_bml_opts_default(&o);
    o.library = lib;
    o.fps = 25;
    fface_bml_realised *r = (fface_bml_realised *)1;
    assert_int_equal(fface_bml_realise(NULL, &sp, &o, &r, &err), FFACE_EINVAL);
    assert_null(r);
    assert_int_equal(fface_bml_realise(d, &sp, NULL, &r, &err), FFACE_EINVAL);
    assert_int_equal(fface_bml_realise(d, NULL, &o, &r, &err), FFACE_EINVAL);   /* words but no speech */
    sp.nwords = 1;                                                              /* a speech of other words */
    assert_int_equal(fface_bml_realise(d, &sp, &o, &r, &err), FFACE_EINVAL);
    sp.nwords = 2;
    const double fps[] = {0, -25, 1001, NAN};
    for (int i = 0; i < 4; i++) {
        o.fps = fps[i];
        assert_int_equal(fface_bml_realise(d, &sp, &o, &r, &err), FFACE_EINVAL);
        assert_string_equal(err.message, "bml realise: NULL argument, bad fps or speech mismatch");
    }
    o.fps = 25;
    o.library = NULL;
    assert_int_equal(fface_bml_realise(d, &sp, &o, &r, &err), FFACE_EINVAL);
    o.library = lib;
    assert_int_equal(fface_bml_realise(d, &sp, &o, &r, &err), FFACE_OK);
    /* the sampler wants an animation of the realised frames at the realised rate */
    fface_fap_anim *a = fface_fap_anim_alloc("t", r->fps, r->nframes);
    assert_non_null(a);
    assert_int_equal(fface_bml_sample(NULL, a, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "must have 0 frames at 0 fps"));
    assert_int_equal(fface_bml_sample(r, NULL, &err), FFACE_EINVAL);
    a->header.fps = r->fps + 1;
    assert_int_equal(fface_bml_sample(r, a, &err), FFACE_EINVAL);
    a->header.fps = r->fps;
    a->nframes--;
    assert_int_equal(fface_bml_sample(r, a, &err), FFACE_EINVAL);
    a->nframes++;
    assert_int_equal(fface_bml_sample(r, a, &err), FFACE_OK);
    fface_fap_anim_free(a);
    fface_bml_realised_free(r);
    fface_bml_free(d);
    fface_library_free(lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_warnings),        cmocka_unit_test(test_marks),       cmocka_unit_test(test_speech_errors),
        cmocka_unit_test(test_behaviour_errors), cmocka_unit_test(test_kept_values), cmocka_unit_test(test_sync_names),
        cmocka_unit_test(test_realise_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
