/* Unit tests of expression libraries (library.c): the bundled library, reading every kind of entry,
 * byte-stable writing, every reader error with its line, hostile inputs, and the in-memory list.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "face/face_internal.h"
#include "fuzzyface/face.h"

/* Write lib to a string (caller frees). */
static char *save_to_string(const fface_library *lib, int expect)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    fface_error err;
    assert_int_equal(fface_library_save(lib, fp, &err), expect);
    fclose(fp);
    return buf;
}

static fface_library *load_string(const char *text, int expect, fface_error *err)
{
    fface_library *lib = NULL;
    assert_int_equal(fface_library_load_memory(text, strlen(text), "t.xml", &lib, err), expect);
    if (expect)
        assert_null(lib);
    return lib;
}

static void test_default_library(void **state)
{
    (void)state;
    fface_library *lib;
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&lib, &err), FFACE_OK);
    const char *names[] = {"anger",   "disgust",          "fear",           "joy",          "sadness", "surprise",
                           "neutral", "contempt", "contempt-disgust", "disappointment", "embarrassment"};
    assert_int_equal(lib->n, 11);
    assert_string_equal(lib->name, "fuzzyface-default");
    for (size_t i = 0; i < 11; i++) {
        assert_string_equal(lib->expr[i].name, names[i]);
        assert_non_null(lib->expr[i].source);
        assert_non_null(lib->expr[i].notes);
        for (size_t j = 0; j < lib->expr[i].n; j++)
            assert_int_equal(lib->expr[i].v[j].kind, FFACE_VALUE_SET);   /* every FAP a fuzzy set */
    }
    assert_int_equal(fface_library_find(lib, "neutral")->n, 0);
    /* Joy carries the felt-joy cheek raise (AU6, FAP 41) and the smile (AU12, FAP 59), inner lip
     * corners (12) as well as outer ones (59): prototypes.xml expanded with aus.xml. */
    const fface_expr *joy = fface_library_find(lib, "joy");
    assert_true(fface_expr_get(joy, 41)->value > 0);
    assert_true(fface_expr_get(joy, 59)->value > 0);
    assert_true(fface_expr_get(joy, 12)->value > 0);
    /* The FACS contempt is unilateral (L12A+L14A): left lip-corner FAPs only. */
    const fface_expr *c = fface_library_find(lib, "contempt");
    assert_non_null(fface_expr_get(c, 59));
    assert_null(fface_expr_get(c, 60));
    assert_null(fface_expr_get(c, 54));
    /* The disgust-family contempt wrinkles the nose (61), lowers the brows (31) and raises the upper
     * lip on the left only (55 raised, i.e. negative, more than 56). */
    const fface_expr *cd = fface_library_find(lib, "contempt-disgust");
    assert_true(fface_expr_get(cd, 61)->value > 0);
    assert_true(fface_expr_get(cd, 31)->value < 0);
    assert_true(fface_expr_get(cd, 55)->value < fface_expr_get(cd, 56)->value);
    assert_null(fface_library_find(lib, "Joy"));
    assert_null(fface_library_find(lib, NULL));
    fface_library_free(lib);
}

/* Figure 5 of the paper needs disappointment to look like sadness: it moves only FAPs sadness moves
 * (brows, upper lids, lip corners, chin), with sets that overlap sadness's and centres of the same
 * sign, and a milder inner-brow raise. */
static void test_disappointment_resembles_sadness(void **state)
{
    (void)state;
    fface_library *lib;
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&lib, &err), FFACE_OK);
    const fface_expr *d = fface_library_find(lib, "disappointment"), *s = fface_library_find(lib, "sadness");
    assert_true(d->n > 0 && d->n <= s->n);
    for (size_t i = 0; i < d->n; i++) {
        const fface_fapvalue *sv = fface_expr_get(s, d->v[i].fap);
        assert_non_null(sv);
        assert_true(fface_resemblance(&d->v[i].set, &sv->set) > 0.2);
        assert_true(d->v[i].value * sv->value >= 0);
    }
    assert_non_null(fface_expr_get(d, 19));   /* upper lids, with the gaze down of 54+64 */
    /* Milder: the inner brows' core ends lower than sadness's (C instead of D), still raised. */
    const fface_set *d31 = &fface_expr_get(d, 31)->set, *s31 = &fface_expr_get(s, 31)->set;
    assert_int_equal(d31->n, 4);
    assert_true(d31->p[2].x < s31->p[2].x);
    assert_true(fface_expr_get(d, 31)->value > 0);
    assert_int_equal(d->n_aus, 4);   /* 1C+4C+15C+17C */
    assert_true(fabs(d->aus[0].intensity - 0.6) < 1e-12);
    fface_library_free(lib);
}

/* The bundled file is in canonical form: saving what was loaded gives it back byte for byte. */
static void test_default_library_is_canonical(void **state)
{
    (void)state;
    char path[4096];
    char *file;
    size_t len;
    fface_library *lib;
    fface_error err;
    fface_test_src("datasets/expressions.xml", path, sizeof path);
    assert_int_equal(base_xml_slurp(path, &file, &len, &err), FFACE_OK);
    assert_int_equal(fface_library_load(path, &lib, &err), FFACE_OK);
    char *saved = save_to_string(lib, FFACE_OK);
    assert_string_equal(saved, file);
    free(saved);
    free(file);
    fface_library_free(lib);
}

static const char hand_written[] =
    "<?xml version='1.0' encoding='UTF-8'?>\n"
    "<!-- a comment, dropped on save -->\n"
    "<library name='test&amp;lib'>\n"
    "<expression name='mixed'><source>  Some   <![CDATA[source]]> &lt;here&gt; \"q\"\n\t</source>\n"
    "<notes>A long note that goes on and on, long enough to be wrapped by the writer when it is saved, "
    "with accents (élan, naïve) and a second sentence that makes it longer than a hundred columns.</notes>\n"
    "<fap num='59' value='120'/><fap num='3' name='OPEN_JAW' value='-0.1'/>\n"
    "<fap num='31' name='raise_l_i_eyebrow'><trapezoid a='1e1' b='20' c='30.5' d='40' h='0.5'/></fap>\n"
    "<fap num='19'><polyline><point x='-5' mu='0'/><point x='0' mu='1'/><point x='2' mu='0.25'/>"
    "<point x='9' mu='0'/></polyline></fap>\n"
    "<fap num='60'><trapezoid a='-3' b='-3' c='4' d='4'/></fap>\n"
    "</expression>\n<expression name='neutral'/>\n</library>\n";

static void test_read_every_kind_of_entry(void **state)
{
    (void)state;
    fface_error err;
    fface_library *lib = load_string(hand_written, FFACE_OK, &err);
    assert_string_equal(lib->name, "test&lib");
    assert_string_equal(lib->path, "t.xml");
    const fface_expr *e = fface_library_find(lib, "mixed");
    assert_string_equal(e->source, "Some source <here> \"q\"");   /* white space collapsed */
    assert_int_equal(e->n, 5);
    assert_int_equal(e->v[0].fap, 3);
    assert_close(fface_expr_get(e, 3)->value, -0.1, 0);
    assert_close(fface_expr_get(e, 59)->value, 120, 0);
    const fface_fapvalue *v = fface_expr_get(e, 31);
    assert_int_equal(v->kind, FFACE_VALUE_SET);
    assert_close(v->value, 25.25, 0);
    double a, b, c, d, h;
    assert_true(fface_set_as_trapezoid(&v->set, &a, &b, &c, &d, &h));
    assert_close(a, 10, 0);
    assert_close(h, 0.5, 0);
    v = fface_expr_get(e, 19);
    assert_int_equal(v->set.n, 4);
    assert_false(fface_set_as_trapezoid(&v->set, NULL, NULL, NULL, NULL, NULL));
    assert_close(v->set.p[2].mu, 0.25, 0);
    assert_close(v->value, 0, 0);   /* core {0} */
    assert_int_equal(fface_library_find(lib, "neutral")->n, 0);
    fface_library_free(lib);
}

static void test_save_is_byte_stable(void **state)
{
    (void)state;
    fface_error err;
    fface_library *lib = load_string(hand_written, FFACE_OK, &err);
    char *first = save_to_string(lib, FFACE_OK);
    fface_library_free(lib);
    lib = load_string(first, FFACE_OK, &err);
    char *second = save_to_string(lib, FFACE_OK);
    assert_string_equal(first, second);
    /* What the writer makes of it, checked by reading it. */
    assert_non_null(strstr(first, "<library name=\"test&amp;lib\">\n"));
    assert_non_null(strstr(first, "    <source>Some source &lt;here&gt; \"q\"</source>\n"));
    assert_non_null(strstr(first, "    <notes>\n      A long note"));
    assert_non_null(strstr(first, "<fap num=\"3\" name=\"open_jaw\" value=\"-0.1\"/>"));
    assert_non_null(strstr(first, "<trapezoid a=\"10\" b=\"20\" c=\"30.5\" d=\"40\" h=\"0.5\"/>"));
    assert_non_null(strstr(first, "<point x=\"2\" mu=\"0.25\"/>"));
    assert_non_null(strstr(first, "<expression name=\"neutral\"/>"));
    assert_null(strstr(first, "comment"));
    for (const char *line = first; *line; line = strchr(line, '\n') + 1)
        assert_true(strchr(line, '\n') - line <= 100 || strstr(line, "<fap"));
    free(first);
    free(second);
    fface_library_free(lib);
}

static void test_numbers_round_trip(void **state)
{
    (void)state;
    fface_library *lib = fface_library_alloc(), *back;
    fface_expr e;
    fface_error err;
    const double values[] = {1.0 / 3.0, -123456.789, 1e-7, 0.1 + 0.2, -0.0, 999999.99999999988};
    fface_expr_init(&e, "numbers");
    for (int i = 0; i < 6; i++)
        assert_int_equal(fface_expr_set_crisp(&e, 3 + i, values[i]), FFACE_OK);
    fface_library_add(lib, &e);
    fface_expr_free(&e);
    char *text = save_to_string(lib, FFACE_OK);
    back = load_string(text, FFACE_OK, &err);
    for (int i = 0; i < 6; i++)
        assert_true(fface_expr_get(&back->expr[0], 3 + i)->value == values[i]);
    assert_non_null(strstr(text, "value=\"0.30000000000000004\""));
    assert_non_null(strstr(text, "value=\"1e-07\""));
    assert_non_null(strstr(text, "num=\"7\" name=\"stretch_r_cornerlip\" value=\"0\""));   /* -0 */
    assert_null(lib->name);
    assert_non_null(strstr(text, "<library name=\"unnamed\">"));
    free(text);
    fface_library_free(back);
    fface_library_free(lib);
}

static void check_error(const char *text, int code, long line, const char *message)
{
    fface_error err;
    fface_library *lib = load_string(text, code, &err);
    fface_library_free(lib);
    assert_int_equal(err.code, code);
    assert_string_equal(err.file, "t.xml");
    assert_int_equal(err.line, line);
    if (!strstr(err.message, message))
        fail_msg("message '%s' lacks '%s'", err.message, message);
}

#define LIB(body) "<library name='x'>\n<expression name='a'>\n" body "\n</expression>\n</library>\n"

/* <source> and <notes> holding only white space are absent (NULL), not "": the writer leaves absent
 * ones out, so a library read and written back does not grow empty elements (a mutant storing ""
 * survived the suite once); inner white space collapses to one blank. */
static void test_blank_text_is_absent(void **state)
{
    (void)state;
    const char *text = "<library name='x'>\n<expression name='a'>\n<source> \n\t </source><notes>   </notes>\n"
                       "<fap num='31' value='1'/>\n</expression>\n<expression name='b'>\n"
                       "<source>\n  Ekman  1978 </source><notes> n </notes>\n<fap num='31' value='2'/>\n"
                       "</expression>\n</library>\n";
    fface_library *lib = NULL;
    fface_error err;
    assert_int_equal(fface_library_load_memory(text, strlen(text), "t.xml", &lib, &err), FFACE_OK);
    assert_null(lib->expr[0].source);
    assert_null(lib->expr[0].notes);
    assert_string_equal(lib->expr[1].source, "Ekman 1978");
    assert_string_equal(lib->expr[1].notes, "n");
    fface_library_free(lib);
}

static void test_reader_errors(void **state)
{
    (void)state;
    check_error(LIB("<fap num='99' value='1'/>"), FFACE_ERANGE, 3, "unknown FAP number '99'");
    check_error(LIB("<fap num='2' value='1'/>"), FFACE_ERANGE, 3, "unknown FAP number '2'");
    check_error(LIB("<fap num='31' value='1'/>\n<fap num='31' value='2'/>"), FFACE_EDUP, 4, "FAP 31 given twice");
    check_error("<library name='x'>\n<expression name='a'/>\n<expression name='b'/>\n<expression name='a'/>\n</library>",
                FFACE_EDUP, 4, "expression 'a' defined twice");
    check_error(LIB("<fap num='31'><trapezoid a='1' b='0' c='3' d='4'/></fap>"), FFACE_EINVAL, 3, "bad trapezoid");
    check_error(LIB("<fap num='31'><trapezoid a='1' b='2' c='3' d='4' h='1.5'/></fap>"), FFACE_EINVAL, 3, "bad trapezoid");
    check_error(LIB("<fap num='31'><polyline><point x='1' mu='0'/><point x='0' mu='1'/></polyline></fap>"),
                FFACE_EINVAL, 3, "bad polyline");
    check_error(LIB("<fap num='31'><polyline><point x='0' mu='0'/><point x='1' mu='-1'/></polyline></fap>"),
                FFACE_EINVAL, 3, "bad polyline");
    check_error(LIB("<fap value='3'/>"), FFACE_ESCHEMA, 3, "<fap> lacks the required attribute 'num'");
    check_error(LIB("<fap num='31'><trapezoid a='1' b='2' c='3'/></fap>"), FFACE_ESCHEMA, 3, "attribute 'd'");
    check_error("<library>\n</library>", FFACE_ESCHEMA, 1, "<library> lacks the required attribute 'name'");
    check_error(LIB("<fap num='31' value='1'/>\n<bogus/>"), FFACE_ESCHEMA, 4, "schema");
    check_error(LIB("<fap num='31' value='3'><trapezoid a='1' b='2' c='3' d='4'/></fap>"), FFACE_ESCHEMA, 3, "schema");
    check_error(LIB("<fap num='31' value='abc'/>"), FFACE_ESCHEMA, 3, "schema");
    check_error(LIB("<notes>n</notes><source>s</source>"), FFACE_ESCHEMA, 3, "schema");
    check_error("<library name='x'>\n<expression name='a b'/>\n</library>", FFACE_ESCHEMA, 2, "without white space");
    check_error("<lib name='x'/>", FFACE_ESCHEMA, 1, "schema");
    check_error(LIB("<fap num='31' name='raise_r_i_eyebrow' value='1'/>"), FFACE_EINVAL, 3,
                "'raise_r_i_eyebrow' is FAP 32, not 31");
    check_error(LIB("<fap num='31' name='raise_brow' value='1'/>"), FFACE_ENOTFOUND, 3, "unknown FAP name");
    check_error(LIB("<fap num='31' value='NaN'/>"), FFACE_EINVAL, 3, "not a finite number");
    check_error(LIB("<fap num='31' value='-INF'/>"), FFACE_EINVAL, 3, "not a finite number");
    check_error(LIB("<fap num='31' value='1e999'/>"), FFACE_EINVAL, 3, "not a finite number");
    check_error(LIB("<fap num='31' value='1e300'/>"), FFACE_ERANGE, 3, "out of range");
    check_error(LIB("<fap num='31'><trapezoid a='-2e6' b='2' c='3' d='4'/></fap>"), FFACE_ERANGE, 3, "out of range");
    check_error(LIB("<fap num='99999999999999999999' value='1'/>"), FFACE_ERANGE, 3, "unknown FAP number");
    check_error(LIB("<fap num='31'><polyline>"
                    "<point x='0' mu='0'/><point x='1' mu='1'/><point x='2' mu='1'/><point x='3' mu='0'/>"
                    "<point x='4' mu='0'/><point x='5' mu='1'/><point x='6' mu='1'/><point x='7' mu='0'/>"
                    "<point x='8' mu='0'/><point x='9' mu='1'/><point x='10' mu='1'/><point x='11' mu='0'/>"
                    "\n<point x='12' mu='0'/></polyline></fap>"),
                FFACE_ERANGE, 4, "at most 12 points");
}

/* The reader streams (library_read.c): errors keep the precedence of a tree validated whole (not
 * well-formed, then the schema, then our checks), an element's content is validated before it is
 * built, and text out of place is blamed on its element with the element's line. */
static void test_streaming_precedence(void **state)
{
    (void)state;
    /* Our error (line 3) comes first in the file, the schema's (line 4) wins. */
    check_error(LIB("<fap num='99' value='1'/>\n<bogus/>"), FFACE_ESCHEMA, 4, "Did not expect element bogus there");
    /* A schema error (line 2), then the document is cut short: not well-formed wins. */
    check_error("<library name='x'>\n<bogus/>\n<expression name='a'>", FFACE_EPARSE, 3, "");
    /* An empty <fap> lacks its value: the schema says so before the reader would build it. */
    check_error(LIB("<fap num='31'/>"), FFACE_ESCHEMA, 3, "schema");
    check_error(LIB("<fap num='31'><polyline/></fap>"), FFACE_ESCHEMA, 3, "schema");
    /* Text where only elements may be: the streaming validator's " TODO " is replaced by the name. */
    check_error("<library name='x'>\n<expression name='a'>\n<fap num='31' value='1'/>\nstray\n</expression>\n</library>",
                FFACE_ESCHEMA, 2, "Did not expect text in element expression content");
    check_error("<library name='x'>\n<expression name='a'/>\nstray\n</library>", FFACE_ESCHEMA, 1,
                "Did not expect text in element library content");
    /* The first well-formedness error is the one reported, not what the parser says after it. */
    check_error("<library name='x'>\n<expression name='a' b>\n</expression>\n</library>", FFACE_EPARSE, 2,
                "Specification mandates value for attribute b");
    check_error(" \n\t ", FFACE_EPARSE, 1, "Document is empty");
    /* Elements out of place: the schema reports them; the reader, which sees them first, builds nothing. */
    check_error("<library name='x'>\n<fap num='31' value='1'/>\n</library>", FFACE_ESCHEMA, 2, "schema");
    check_error("<library name='x'>\n<au name='AU1'/>\n</library>", FFACE_ESCHEMA, 2, "schema");
    check_error("<library name='x'>\n<variant name='v'/>\n</library>", FFACE_ESCHEMA, 2, "schema");
    check_error("<library name='x'>\n<source>s</source>\n</library>", FFACE_ESCHEMA, 2, "schema");
    check_error(LIB("<trapezoid a='0' b='1' c='2' d='3'/>"), FFACE_ESCHEMA, 3, "schema");
    check_error(LIB("<point x='0' mu='1'/>"), FFACE_ESCHEMA, 3, "schema");
    check_error(LIB("<polyline><point x='0' mu='1'/></polyline>"), FFACE_ESCHEMA, 3, "schema");
    /* Text in CDATA sections and character references is text like any other. */
    fface_error e2;
    fface_library *cd = load_string(LIB("<source><![CDATA[a <b> & c]]> &#x41;</source><fap num='31' value='1'/>"), FFACE_OK,
                                    &e2);
    assert_string_equal(cd->expr[0].source, "a <b> & c A");
    fface_library_free(cd);
    /* The library is complete after a clean read. */
    fface_error err;
    fface_library *lib = load_string(LIB("<fap num='31' value='1'/>"), FFACE_OK, &err);
    assert_int_equal(lib->n, 1);
    fface_library_free(lib);
}

/* libxml2 keeps an element's line in 16 bits; errors past line 65535 still carry the exact line. */
static void test_lines_beyond_65535(void **state)
{
    (void)state;
    const long target = 70001;
    const char *errors[][3] = {
        {"<fap num='99' value='1'/>", "unknown FAP number '99'"},
        {"<fap num='31'><trapezoid a='3' b='2' c='1' d='0'/></fap>", "bad trapezoid"},
        {"<bogus/>", "Did not expect element bogus there"},
    };
    const int codes[] = {FFACE_ERANGE, FFACE_EINVAL, FFACE_ESCHEMA};
    for (int k = 0; k < 3; k++) {
        size_t cap = 4u << 20, len = 0;
        char *doc = malloc(cap);
        len += (size_t)snprintf(doc + len, cap - len, "<library name='x'>\n");
        for (long line = 2; line < target - 1; line++)   /* an expression a line, then 'a' */
            len += (size_t)snprintf(doc + len, cap - len, "<expression name='e%ld'/>\n", line);
        len += (size_t)snprintf(doc + len, cap - len, "<expression name='a'>\n%s\n</expression>\n</library>\n",
                                errors[k][0]);
        check_error(doc, codes[k], target, errors[k][1]);
        free(doc);
    }
}

/* fface_library_load reads a file in pieces; report what load_memory reports for the same bytes. */
static void check_file_error(const char *text, size_t len, int code, long line, const char *message)
{
    char path[256];
    fface_test_tmpfile(text, len, path, sizeof path);
    fface_library *lib = NULL;
    fface_error err;
    assert_int_equal(fface_library_load(path, &lib, &err), code);
    unlink(path);
    assert_null(lib);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, line);
    if (!strstr(err.message, message))
        fail_msg("message '%s' lacks '%s'", err.message, message);
}

/* Entity declarations and DOCTYPEs are refused before libxml2 sees them when the file is read in
 * pieces too, wherever a declaration falls relative to the pieces libxml2's reader asks for (4 bytes,
 * then 4096 at a time, in libxml2 2.9: pieces end at 4, 4100, 8196...): the loop puts "<!DOCTYPE"
 * (at) and "<!ENTITY" (at + 19) across the end at 4100, and the file after it starts across 4. */
static void test_file_refuses_dtd_in_every_piece(void **state)
{
    (void)state;
    static char doc[12000];
    for (int at = 4060; at <= 4105; at++) {
        memset(doc, ' ', sizeof doc);
        memcpy(doc, "<?xml version='1.0'?>\n", 22);
        doc[100] = '\n';   /* the DOCTYPE on line 3 */
        memcpy(doc + at, "<!DOCTYPE library [<!ENTITY a 'x'>]>", 36);
        size_t len = (size_t)at + 36;
        len += (size_t)snprintf(doc + len, sizeof doc - len, "\n<library name='&a;'/>\n");
        check_file_error(doc, len, FFACE_EPARSE, 3, "entity declarations are not allowed");
    }
    /* A DOCTYPE early, the entity declaration pieces later: the declaration is still what is said. */
    memset(doc, '\n', sizeof doc);
    memcpy(doc, "<!DOCTYPE library [", 19);
    memcpy(doc + 9000, "<!ENTITY a 'x'>]><library name='x'/>", 36);
    check_file_error(doc, 9036, FFACE_EPARSE, 9000 - 19 + 1, "entity declarations are not allowed");
    const char doctype[] = "<?xml version='1.0'?>\n\n<!DOCTYPE library SYSTEM 'http://example.com/x.dtd'>\n<library name='x'/>";
    check_file_error(doctype, strlen(doctype), FFACE_EPARSE, 3, "a DOCTYPE is not allowed");
    /* libxml2 stops at the stray 'x' long before the declaration: it is still found and reported. */
    memset(doc, ' ', sizeof doc);
    memcpy(doc, "x\n", 2);
    memcpy(doc + 9000, "<!ENTITY a 'x'>", 15);
    check_file_error(doc, 9015, FFACE_EPARSE, 2, "entity declarations are not allowed");
    check_file_error(" \n\n ", 4, FFACE_EPARSE, 1, "Document is empty");
    const char invalid[] = "<library name='x'>\n<fap/>\n</library>";
    check_file_error(invalid, strlen(invalid), FFACE_ESCHEMA, 2, "<fap> lacks the required attribute 'num'");
}

/* A file beyond BASE_XML_MAX_BYTES is refused once that much has been read. */
static void test_file_too_large(void **state)
{
    (void)state;
    /* Well-formed all the way, in 1 KB units of an element and a comment (an element now and then
     * lets libxml2's push parser drop what it has parsed; comments alone it keeps). The second
     * 'a' is a duplicate: the size is still what is reported, as the weightier problem. */
    static char block[1 << 16];
    memset(block, ' ', sizeof block);
    for (size_t at = 0; at < sizeof block; at += 1024) {
        memcpy(block + at, "<expression name='a'/><!--", 26);
        memcpy(block + at + 1020, "-->\n", 4);
    }
    char path[256];
    fface_test_tmpfile("<library name='x'>", 18, path, sizeof path);
    FILE *fp = fopen(path, "ab");
    assert_non_null(fp);
    for (size_t n = 0; n <= BASE_XML_MAX_BYTES; n += sizeof block)
        assert_int_equal(fwrite(block, 1, sizeof block, fp), sizeof block);
    fclose(fp);
    fface_library *lib = NULL;
    fface_error err;
    assert_int_equal(fface_library_load(path, &lib, &err), FFACE_ERANGE);
    unlink(path);
    assert_null(lib);
    assert_non_null(strstr(err.message, "file larger than"));
}

static void test_hostile_inputs(void **state)
{
    (void)state;
    /* Entities: the billion laughs and an external entity (XXE) are refused before parsing. */
    check_error("<?xml version='1.0'?>\n<!DOCTYPE library [\n<!ENTITY a 'aaaaaaaaaa'>\n<!ENTITY b '&a;&a;&a;&a;'>\n]>\n"
                "<library name='&b;'/>", FFACE_EPARSE, 3, "entity declarations are not allowed");
    check_error("<?xml version='1.0'?>\n<!DOCTYPE library [<!ENTITY x SYSTEM 'file:///etc/passwd'>]>\n"
                "<library name='x'><expression name='&x;'/></library>", FFACE_EPARSE, 2, "entity");
    check_error("<?xml version='1.0'?>\n\n<!DOCTYPE library SYSTEM 'http://example.com/x.dtd'>\n<library name='x'/>",
                FFACE_EPARSE, 3, "DOCTYPE");
    /* An undefined entity reference is not well-formed. */
    check_error("<library name='&zz;'/>", FFACE_EPARSE, 1, "");
    /* Deep nesting stops at libxml2's depth limit. */
    char *deep = malloc(20000);
    strcpy(deep, "<library name='x'>");
    for (int i = 0; i < 1000; i++)
        strcat(deep, "<a>");
    check_error(deep, FFACE_EPARSE, 1, "depth");
    free(deep);
    /* Binary, empty, truncated. */
    fface_error err;
    fface_library *lib;
    const char binary[] = {0, 1, 2, (char)0xff, (char)0xfe, '<', 0, 'l'};
    assert_int_equal(fface_library_load_memory(binary, sizeof binary, NULL, &lib, &err), FFACE_EPARSE);
    assert_string_equal(err.file, "<memory>");
    assert_null(lib);
    check_error("", FFACE_EPARSE, 1, "empty");
    check_error("<library name='x'>\n<expression name='a'>", FFACE_EPARSE, 2, "");
    check_error("<library name='x'>\xff\xfe</library>", FFACE_EPARSE, 1, "");
    assert_int_equal(fface_library_load("/nonexistent/lib.xml", &lib, &err), FFACE_EIO);
    assert_string_equal(err.file, "/nonexistent/lib.xml");
    assert_null(lib);
}

/* The library never prints: libxml2's encoding errors, which bypass the parser context, must not
 * reach stderr. */
static void test_never_prints(void **state)
{
    (void)state;
    char path[256];
    fface_test_tmpfile("", 0, path, sizeof path);
    fflush(stderr);
    int saved = dup(2);
    FILE *capture = fopen(path, "w");
    dup2(fileno(capture), 2);
    fface_error err;
    fface_library *lib;
    const char bad_encoding[] = "<?xml version=\"1.0\" encoding=\"EUC-JP\"?>\n<library name=\"\x8f\xff\xff\"/>";
    int rc = fface_library_load_memory(bad_encoding, strlen(bad_encoding), NULL, &lib, &err);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    fclose(capture);
    char *text;
    size_t len;
    assert_int_equal(base_xml_slurp(path, &text, &len, &err), FFACE_OK);
    unlink(path);
    assert_int_equal(rc, FFACE_EPARSE);
    assert_int_equal(len, 0);
    free(text);
}

static void test_add_find_and_free(void **state)
{
    (void)state;
    fface_library *lib = fface_library_alloc();
    fface_expr e;
    fface_expr_init(&e, "e0");
    for (int i = 0; i < 40; i++) {   /* grows past the first capacity */
        char name[16];
        snprintf(name, sizeof name, "e%d", i);
        fface_expr_set_name(&e, name);
        fface_expr_set_crisp(&e, 3, i);
        assert_int_equal(fface_library_add(lib, &e), FFACE_OK);
    }
    assert_int_equal(fface_library_add(lib, &e), FFACE_EDUP);
    fface_expr_set_crisp(&e, 3, 1000);   /* the library holds a copy */
    assert_close(fface_expr_get(fface_library_find(lib, "e39"), 3)->value, 39, 0);
    assert_int_equal(lib->n, 40);
    fface_expr empty = {0};
    assert_int_equal(fface_library_add(lib, &empty), FFACE_EINVAL);
    assert_int_equal(fface_library_set_name(lib, "mine"), FFACE_OK);
    assert_string_equal(lib->name, "mine");
    fface_expr_free(&e);
    fface_library_free(lib);
    fface_library_free(NULL);
}

static void test_save_refuses_what_cannot_be_read_back(void **state)
{
    (void)state;
    fface_library *lib = fface_library_alloc();
    fface_expr e;
    fface_expr_init(&e, "two words");
    fface_library_add(lib, &e);
    free(save_to_string(lib, FFACE_EINVAL));
    fface_expr_set_name(&lib->expr[0], "ok");
    fface_expr_set_notes(&lib->expr[0], "bell \a");
    free(save_to_string(lib, FFACE_EINVAL));
    fface_expr_set_notes(&lib->expr[0], "bad \xc3\x28 utf-8");
    free(save_to_string(lib, FFACE_EINVAL));
    fface_expr_set_notes(&lib->expr[0], "line one\nline two");   /* white space is fine: it collapses */
    char *text = save_to_string(lib, FFACE_OK);
    assert_non_null(strstr(text, "<notes>line one line two</notes>"));
    free(text);
    fface_library_set_name(lib, "has space");
    free(save_to_string(lib, FFACE_EINVAL));
    fface_expr_free(&e);
    fface_library_free(lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_library),
        cmocka_unit_test(test_disappointment_resembles_sadness),
        cmocka_unit_test(test_default_library_is_canonical),
        cmocka_unit_test(test_read_every_kind_of_entry),
        cmocka_unit_test(test_save_is_byte_stable),
        cmocka_unit_test(test_numbers_round_trip),
        cmocka_unit_test(test_blank_text_is_absent),
        cmocka_unit_test(test_reader_errors),
        cmocka_unit_test(test_streaming_precedence),
        cmocka_unit_test(test_lines_beyond_65535),
        cmocka_unit_test(test_file_refuses_dtd_in_every_piece),
        cmocka_unit_test(test_file_too_large),
        cmocka_unit_test(test_hostile_inputs),
        cmocka_unit_test(test_never_prints),
        cmocka_unit_test(test_add_find_and_free),
        cmocka_unit_test(test_save_refuses_what_cannot_be_read_back),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
