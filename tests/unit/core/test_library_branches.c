/* Unit tests of the library writer's refusals and less travelled forms (library.c): every check of
 * what the format cannot carry (names, control characters, invalid UTF-8, AUs), the escapes of
 * names and text, an empty library, an empty expression, and a write error; plus the in-memory
 * list's refusals (no name, a name twice). SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/au.h"
#include "fuzzyface/face.h"

static char *save_to_string(const fface_library *lib, int expect, fface_error *err)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    fface_error_clear(err);
    assert_int_equal(fface_library_save(lib, fp, err), expect);
    fclose(fp);
    return buf;
}

/* A library of one expression "e" with a FAP; the caller spoils one thing. */
static fface_library *one(void)
{
    fface_library *lib = fface_library_alloc();
    fface_expr e;
    assert_int_equal(fface_expr_init(&e, "e"), 0);
    assert_int_equal(fface_expr_set_crisp(&e, 31, 120), 0);
    assert_int_equal(fface_library_add(lib, &e), 0);
    fface_expr_free(&e);
    return lib;
}

static void set_aus(fface_expr *e, const char *name, double intensity, fface_side side)
{
    free(e->aus);
    e->aus = calloc(1, sizeof *e->aus);
    assert_non_null(e->aus);
    snprintf(e->aus[0].name, sizeof e->aus[0].name, "%s", name);
    e->aus[0].intensity = intensity;
    e->aus[0].side = side;
    e->n_aus = 1;
}

static void test_refusals(void **state)
{
    (void)state;
    fface_error err;
    fface_library *lib = one();
    char *out;
    /* the library's name */
    static const char *const bad_names[] = {"has space", "", "tab\there", "ctl\x01", "bad\xff\xfeutf8"};
    for (size_t i = 0; i < sizeof bad_names / sizeof bad_names[0]; i++) {
        free(lib->name);
        lib->name = strdup(bad_names[i]);
        free(save_to_string(lib, FFACE_EINVAL, &err));
        assert_non_null(strstr(err.message, "the library's name must be 1 to 128 characters"));
    }
    char long_name[300];
    for (int i = 0; i < 129; i++)   /* 129 two-byte characters: 258 bytes */
        memcpy(long_name + 2 * i, "\xc3\xa9", 2);
    long_name[258] = '\0';
    free(lib->name);
    lib->name = strdup(long_name);
    free(save_to_string(lib, FFACE_EINVAL, &err));
    long_name[256] = '\0';          /* 128 characters: fine */
    free(lib->name);
    lib->name = strdup(long_name);
    out = save_to_string(lib, FFACE_OK, &err);
    assert_non_null(strstr(out, long_name));
    free(out);
    free(lib->name);
    lib->name = NULL;
    /* an expression's name */
    fface_expr *e = &lib->expr[0];
    free(e->name);
    e->name = strdup("two words");
    free(save_to_string(lib, FFACE_EINVAL, &err));
    assert_string_equal(err.message, "expression 1: its name must be 1 to 128 characters of UTF-8 without white space");
    free(e->name);
    e->name = strdup("e");
    /* source and notes */
    e->source = strdup("bell\a");
    free(save_to_string(lib, FFACE_EINVAL, &err));
    assert_string_equal(err.message, "expression 'e': source or notes hold control characters or invalid UTF-8");
    free(e->source);
    e->source = NULL;
    e->notes = strdup("\xc3");      /* a truncated sequence */
    free(save_to_string(lib, FFACE_EINVAL, &err));
    assert_non_null(strstr(err.message, "source or notes hold control characters"));
    free(e->notes);
    e->notes = NULL;
    /* AUs */
    struct {
        const char *name;
        double intensity;
        fface_side side;
        int ok;
    } aus[] = {
        {"", 1, FFACE_SIDE_BOTH, 0},          {"AU:6", 1, FFACE_SIDE_BOTH, 0},   {"AU 6", 1, FFACE_SIDE_BOTH, 0},
        {"AU&6", 1, FFACE_SIDE_BOTH, 0},      {"AU\"6", 1, FFACE_SIDE_BOTH, 0},  {"AU\x02", 1, FFACE_SIDE_BOTH, 0},
        {"AU6", -0.1, FFACE_SIDE_BOTH, 0},    {"AU6", 1.5, FFACE_SIDE_BOTH, 0},  {"AU6", 0.5, (fface_side)7, 0},
        {"AU6", 0.25, FFACE_SIDE_LEFT, 1},    {"AU6", 1, FFACE_SIDE_RIGHT, 1},   {"AU6", 0.5, FFACE_SIDE_BOTH, 1},
    };
    for (size_t i = 0; i < sizeof aus / sizeof aus[0]; i++) {
        set_aus(e, aus[i].name, aus[i].intensity, aus[i].side);
        out = save_to_string(lib, aus[i].ok ? FFACE_OK : FFACE_EINVAL, &err);
        if (!aus[i].ok)
            assert_non_null(strstr(err.message, "expression 'e': AU 1 cannot be written"));
        else if (i == 9)
            assert_non_null(strstr(out, " facs=\"AU6:0.25:left\""));
        else if (i == 10)
            assert_non_null(strstr(out, " facs=\"AU6:1:right\""));
        else
            assert_non_null(strstr(out, " facs=\"AU6:0.5\""));
        free(out);
    }
    /* a name of FFACE_AU_NAME_MAX characters (no room for the NUL) */
    set_aus(e, "", 1, FFACE_SIDE_BOTH);
    memset(e->aus[0].name, 'A', FFACE_AU_NAME_MAX);
    free(save_to_string(lib, FFACE_EINVAL, &err));
    fface_library_free(lib);
}

/* What the writer escapes, an empty library and an expression with nothing in it; what it writes
 * reads back. */
static void test_escapes_and_empty(void **state)
{
    (void)state;
    fface_error err;
    fface_library *lib = fface_library_alloc();
    char *out = save_to_string(lib, FFACE_OK, &err);
    assert_string_equal(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<library name=\"unnamed\"/>\n");
    free(out);
    assert_int_equal(fface_library_set_name(lib, "a&b<c>\"d\""), 0);
    fface_expr e;
    assert_int_equal(fface_expr_init(&e, "x&y"), 0);
    assert_int_equal(fface_library_add(lib, &e), 0);
    fface_expr_free(&e);
    assert_int_equal(fface_expr_init(&e, "q\"<>"), 0);
    assert_int_equal(fface_expr_set_source(&e, "\"quoted\" & <tagged>\tand\r\nsplit"), 0);
    assert_int_equal(fface_expr_set_notes(&e, "   \t\n  "), 0);   /* only white space: not written */
    assert_int_equal(fface_library_add(lib, &e), 0);
    fface_expr_free(&e);
    out = save_to_string(lib, FFACE_OK, &err);
    assert_non_null(strstr(out, "<library name=\"a&amp;b&lt;c&gt;&quot;d&quot;\">\n"));
    assert_non_null(strstr(out, "  <expression name=\"x&amp;y\"/>\n"));
    assert_non_null(strstr(out, "  <expression name=\"q&quot;&lt;&gt;\">\n"
                                "    <source>\"quoted\" &amp; &lt;tagged&gt; and split</source>\n"
                                "  </expression>\n</library>\n"));
    assert_null(strstr(out, "<notes>"));
    fface_library *back = NULL;
    assert_int_equal(fface_library_load_memory(out, strlen(out), "back.xml", &back, &err), FFACE_OK);
    assert_int_equal(back->n, 2);
    assert_string_equal(back->name, "a&b<c>\"d\"");
    assert_string_equal(back->expr[0].name, "x&y");
    assert_string_equal(back->expr[1].name, "q\"<>");
    assert_string_equal(back->expr[1].source, "\"quoted\" & <tagged> and split");
    fface_library_free(back);
    free(out);
    /* a write error */
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        setvbuf(full, NULL, _IONBF, 0);
        assert_int_equal(fface_library_save(lib, full, &err), FFACE_EIO);
        assert_string_equal(err.message, "write error");
        fclose(full);
    }
    fface_library_free(lib);
}

static void test_list_refusals(void **state)
{
    (void)state;
    fface_library *lib = one();
    fface_expr e = {0};
    assert_int_equal(fface_library_add(lib, &e), FFACE_EINVAL);   /* no name */
    e.name = (char *)"";
    assert_int_equal(fface_library_add(lib, &e), FFACE_EINVAL);
    e.name = (char *)"e";
    assert_int_equal(fface_library_add(lib, &e), FFACE_EDUP);
    assert_int_equal(lib->n, 1);
    assert_null(fface_library_find(lib, NULL));
    assert_null(fface_library_find(NULL, "e"));
    assert_null(fface_library_find(lib, "E"));
    assert_ptr_equal(fface_library_find(lib, "e"), &lib->expr[0]);
    fface_library_free(lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_escapes_and_empty),
        cmocka_unit_test(test_list_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
