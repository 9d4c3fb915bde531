/* Unit tests of what the animation readers share (anim_xml.c, internal): the root-element sniffer
 * over byte-order marks, prologs, comments (closed or not), prefixes and short buffers; time
 * references and their offsets at every malformed turn; and the reference splitter's bounds.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <string.h>

#include "anim/anim_xml.h"

static const char *root(const char *text, size_t n)
{
    static char buf[64];
    memset(buf, 'z', sizeof buf);
    fface__xml_root_name(text, strlen(text), buf, n);
    return buf;
}

static void test_root_name(void **state)
{
    (void)state;
    assert_string_equal(root("<apml>", 64), "apml");
    assert_string_equal(root("\xEF\xBB\xBF  <?xml version='1.0'?>\n<!-- <bml> -->\n<!DOCTYPE x>\n<fml-apml a='1'>", 64),
                        "fml-apml");
    assert_string_equal(root("<bml:bml xmlns:bml='u'/>", 64), "bml");
    assert_string_equal(root("<bml/>", 64), "bml");
    assert_string_equal(root("<a>", 64), "a");
    assert_string_equal(root("<!-- never closed <apml>", 64), "");   /* the comment runs to the end */
    assert_string_equal(root("<?pi without end", 64), "");
    assert_string_equal(root("text <apml>", 64), "");                /* not XML */
    assert_string_equal(root("   ", 64), "");
    assert_string_equal(root("<", 64), "");
    assert_string_equal(root("<averyverylongname>", 5), "aver");      /* cut to the buffer */
    char keep[4] = "abc";
    fface__xml_root_name("<apml>", 6, keep, 0);                       /* no room: untouched */
    assert_string_equal(keep, "abc");
}

static void test_time_parse(void **state)
{
    (void)state;
    char ref[16];
    double off = -1;
    fface_error err;
    assert_int_equal(fface__time_parse(" 2.5 ", ref, sizeof ref, &off, &err), FFACE_OK);
    assert_string_equal(ref, "");
    assert_close(off, 2.5, 0);
    assert_int_equal(fface__time_parse("+1e2", ref, sizeof ref, &off, &err), FFACE_OK);
    assert_close(off, 100, 0);
    assert_int_equal(fface__time_parse("s:tm1 - 0.25", ref, sizeof ref, &off, &err), FFACE_OK);
    assert_string_equal(ref, "s:tm1");
    assert_close(off, -0.25, 0);
    assert_int_equal(fface__time_parse("s:tm1+3", ref, sizeof ref, &off, &err), FFACE_OK);
    assert_close(off, 3, 0);
    /* malformed: each with its column */
    struct {
        const char *text;
        int code;
        long column;
        const char *msg;
    } bad[] = {
        {"2e7", FFACE_ERANGE, 4, "beyond 1e6 s"},
        {"1x", FFACE_EPARSE, 2, "text after the time in '1x'"},
        {"0x10", FFACE_EPARSE, 1, "is not a time"},
        {".", FFACE_EPARSE, 1, "is not a time"},
        {"nocolon", FFACE_EPARSE, 1, "not a time (seconds, or id:sync"},
        {":sync", FFACE_EPARSE, 1, "not a time"},
        {"id:", FFACE_EPARSE, 1, "not a time"},
        {"a:b:c", FFACE_EPARSE, 1, "not a time"},
        {"  averylongbehaviour:sync", FFACE_ERANGE, 3, "longer than 15 bytes"},
        {"a:b + -1", FFACE_EPARSE, 7, "malformed offset"},
        {"a:b +", FFACE_EPARSE, 6, "malformed offset"},
        {"a:b + x", FFACE_EPARSE, 7, "malformed offset"},
        {"a:b + 2e7", FFACE_ERANGE, 10, "malformed offset"},
        {"a:b x", FFACE_EPARSE, 5, "text after the time"},
        {"1 2", FFACE_EPARSE, 3, "text after the time"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fface_error_clear(&err);
        int rc = fface__time_parse(bad[i].text, ref, sizeof ref, &off, &err);
        if (rc != bad[i].code || err.column != bad[i].column || !strstr(err.message, bad[i].msg))
            fail_msg("'%s': %d at %ld '%s'; expected %d at %ld '%s'", bad[i].text, rc, err.column, err.message,
                     bad[i].code, bad[i].column, bad[i].msg);
    }
}

static void test_ref_split(void **state)
{
    (void)state;
    char a[8], b[8];
    assert_int_equal(fface__ref_split("s1:tm3", a, b, sizeof a), 0);
    assert_string_equal(a, "s1");
    assert_string_equal(b, "tm3");
    assert_int_equal(fface__ref_split("nocolon", a, b, sizeof a), -1);
    assert_int_equal(fface__ref_split("longerthan8:x", a, b, sizeof a), -1);
    assert_int_equal(fface__ref_split("x:longerthan8", a, b, sizeof a), -1);
    assert_int_equal(fface__ref_split("1234567:1234567", a, b, sizeof a), 0);   /* 7 + NUL fit */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_root_name),
        cmocka_unit_test(test_time_parse),
        cmocka_unit_test(test_ref_split),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
