/* Unit tests of the safe XML reader's helpers (base/xml.c, internal): the DTD watch over blanks of
 * every kind (before a '<' and right after one), declarations split across chunks with their lines,
 * the space collapser, numbers, and the element helpers on NULL and non-element nodes.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "base/xml.h"

static void test_dtd_watch_blanks(void **state)
{
    (void)state;
    struct base_dtd_watch w = {0};
    base_xml_dtd_watch(&w, " \t\r\n \t\r\n", 8);   /* blanks only */
    assert_int_equal(w.nonblank, 0);
    assert_int_equal(w.line, 3);
    base_xml_dtd_watch(&w, " \t\r\nx", 5);         /* then a letter */
    assert_int_equal(w.nonblank, 1);
    assert_int_equal(w.line, 4);
    /* blanks right after a '<' (a match under way, byte by byte) */
    struct base_dtd_watch v = {0};
    base_xml_dtd_watch(&v, "< <\t<\r<\n<!\n", 12);
    assert_int_equal(v.nonblank, 1);
    assert_int_equal(v.line, 3);
    assert_int_equal(v.doctype_line + v.entity_line + v.attlist_line, 0);
    /* a blank document after a lone '<' is not blank */
    struct base_dtd_watch u = {0};
    base_xml_dtd_watch(&u, "<", 1);
    assert_int_equal(u.nonblank, 1);
}

static void test_dtd_watch_chunks(void **state)
{
    (void)state;
    /* "<!DOCTYPE" split over three chunks on line 2, "<!ATTLIST" on line 3, "<!ENTITY" on line 4 */
    struct base_dtd_watch w = {0};
    const char *parts[] = {"<?xml version='1.0'?>\n<!DOC", "TY", "PE x [\n<!ATT", "LIST a b CDATA 'c'>\n<<!ENTI",
                           "TY e 'f'>]>\n<x/>"};
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        base_xml_dtd_watch(&w, parts[i], strlen(parts[i]));
    assert_int_equal(w.doctype_line, 2);
    assert_int_equal(w.attlist_line, 3);
    assert_int_equal(w.entity_line, 4);
    fface_error err;
    assert_int_equal(base_xml_dtd_verdict(&w, "c.xml", 1, &err), FFACE_EPARSE);
    assert_string_equal(err.message, "entity declarations are not allowed");
    assert_int_equal(err.line, 4);
    w.entity_line = 0;
    assert_int_equal(base_xml_dtd_verdict(&w, "c.xml", 1, &err), FFACE_EPARSE);
    assert_int_equal(err.line, 3);
    assert_non_null(strstr(err.message, "attribute-list declarations"));
    w.attlist_line = 0;
    assert_int_equal(base_xml_dtd_verdict(&w, "c.xml", 1, &err), FFACE_OK);
    assert_int_equal(base_xml_dtd_verdict(&w, "c.xml", 0, &err), FFACE_EPARSE);
    assert_string_equal(err.message, "a DOCTYPE is not allowed");
    /* near misses: "<!DOCTYP" and "<<!ENTIT" then something else */
    struct base_dtd_watch v = {0};
    base_xml_dtd_watch(&v, "<!DOCTYP x><!ENTIT y><!ATTLIS z>", 32);
    assert_int_equal(v.doctype_line + v.entity_line + v.attlist_line, 0);
}

static void test_helpers(void **state)
{
    (void)state;
    char s[] = " \t a\t\tb \r\n c \n";
    base_xml_collapse_space(s);
    assert_string_equal(s, "a b c");
    char e[] = "\t\r\n";
    base_xml_collapse_space(e);
    assert_string_equal(e, "");
    double x = 0;
    assert_int_equal(base_xml_number(" 2.5 ", &x), 0);
    assert_close(x, 2.5, 0);
    assert_true(base_xml_number("inf", &x) != 0);
    assert_true(base_xml_number("2.5x", &x) != 0);
    assert_true(base_xml_number("", &x) != 0);
    assert_null(base_xml_element(NULL));
    assert_int_equal(base_xml_is(NULL, "a"), 0);
    assert_null(base_xml_attr(NULL, "a"));
    assert_int_equal(base_xml_line(NULL), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dtd_watch_blanks),
        cmocka_unit_test(test_dtd_watch_chunks),
        cmocka_unit_test(test_helpers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
