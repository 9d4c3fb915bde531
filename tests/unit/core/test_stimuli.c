/* Unit tests of the stimuli-spec reader (stimuli.c): expansion, defaults, every error path, hostile
 * documents. SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzzyface/stimuli.h"

static int load(const char *text, fface_stimuli_spec **spec, fface_error *err)
{
    return fface_stimuli_load_memory(text, strlen(text), "/data/specs/s.xml", spec, err);
}

static void test_bundled_example(void **state)
{
    (void)state;
    char path[1024];
    fface_stimuli_spec *spec = NULL;
    fface_error err;
    int rc = fface_stimuli_load(fface_test_src("datasets/examples/stimuli-paper.xml", path, sizeof path), &spec, &err);
    if (rc)
        fail_msg("%s:%ld: %s", err.file, err.line, err.message);
    assert_string_equal(spec->name, "paper-figures");
    assert_int_equal(spec->seed, 7);
    assert_int_equal(spec->opts.seed, 7);
    assert_null(spec->library);
    assert_close(spec->envelope.attack, 0.4, 0);
    assert_close(spec->envelope.sustain, 1.2, 0);
    assert_close(spec->envelope.fps, 25, 0);
    assert_int_equal(spec->n, 5 + 6 + 2);
    const fface_stimulus *s = spec->items;
    assert_string_equal(s[0].id, "figure5");
    assert_int_equal(s[0].type, FFACE_COMPLEX_MASKED);
    assert_string_equal(s[0].felt, "disappointment");
    assert_string_equal(s[0].fake, "joy");
    assert_int_equal(s[1].type, FFACE_COMPLEX_INHIBITED);
    assert_string_equal(s[1].felt, "contempt");
    assert_string_equal(s[1].fake, "");
    assert_int_equal(s[2].type, FFACE_COMPLEX_FAKE);
    assert_string_equal(s[2].fake, "sadness");
    assert_string_equal(s[2].felt, "");
    assert_int_equal(s[3].type, FFACE_COMPLEX_QUALIFIED);
    assert_string_equal(s[3].fake, "joy");
    assert_int_equal(s[4].type, FFACE_COMPLEX_MODULATED);
    assert_close(s[4].factor, 1.5, 0);
    /* <pairs> of anger joy sadness: the 6 ordered pairs of distinct names, in list order */
    const char *pairs[6][2] = {{"anger", "joy"}, {"anger", "sadness"}, {"joy", "anger"},
                               {"joy", "sadness"}, {"sadness", "anger"}, {"sadness", "joy"}};
    for (int i = 0; i < 6; i++) {
        char id[64];
        snprintf(id, sizeof id, "masked-%s-%s", pairs[i][0], pairs[i][1]);
        assert_string_equal(s[5 + i].id, id);
        assert_string_equal(s[5 + i].felt, pairs[i][0]);
        assert_string_equal(s[5 + i].fake, pairs[i][1]);
        assert_int_equal(s[5 + i].line, s[5].line);
    }
    assert_string_equal(s[11].id, "fake-joy");
    assert_string_equal(s[11].fake, "joy");
    assert_string_equal(s[12].id, "fake-fear");
    fface_stimuli_free(spec);
    fface_stimuli_free(NULL);
}

static void test_defaults_paths_and_ids(void **state)
{
    (void)state;
    fface_stimuli_spec *spec = NULL;
    fface_error err;
    const char *doc = "<stimuli library='lib/x.xml' rules='/abs/rules'>\n"
                      "  <options winner-take-all='true' undecided='random' threshold='0.35' area-map='superposition'/>\n"
                      "  <each type='modulated' factor='0.25' expressions='joy  odd/name'/>\n"
                      "  <pairs type='qualified' expressions='a b'/>\n"
                      "</stimuli>";
    assert_int_equal(load(doc, &spec, &err), 0);
    assert_string_equal(spec->library, "/data/specs/lib/x.xml");
    assert_string_equal(spec->rules, "/abs/rules");
    assert_string_equal(spec->area_map, "superposition");
    assert_int_equal(spec->opts.winner_take_all, 1);
    assert_int_equal(spec->opts.undecided, FFACE_UNDECIDED_RANDOM);
    assert_close(spec->opts.threshold, 0.35, 0);
    assert_int_equal(spec->seed, 1);
    assert_close(spec->envelope.attack, 0.5, 0);   /* defaults */
    assert_close(spec->envelope.fps, 25, 0);
    assert_string_equal(spec->items[0].id, "modulated-joy");
    assert_close(spec->items[0].factor, 0.25, 0);
    assert_string_equal(spec->items[1].id, "modulated-odd_name");   /* '/' is no file-name character */
    assert_string_equal(spec->items[1].felt, "odd/name");
    assert_int_equal(spec->items[1].line, 3);
    assert_int_equal(spec->n, 4);
    assert_string_equal(spec->items[3].id, "qualified-b-a");
    /* a b a: the pairs of distinct names (a,b) and (b,a) come twice: duplicate ids */
    fface_stimuli_free(spec);
    spec = (fface_stimuli_spec *)1;
    const char *dup = "<stimuli>\n<pairs type='masked' expressions='a b a'/>\n</stimuli>";
    assert_int_equal(load(dup, &spec, &err), FFACE_EDUP);
    assert_null(spec);
    assert_int_equal(err.line, 2);
    assert_non_null(strstr(err.message, "'masked-a-b' is used twice"));
}

struct bad {
    const char *doc;
    int code;
    long line;
    const char *message;
};

static void test_errors(void **state)
{
    (void)state;
    static const struct bad cases[] = {
        {"<stimuli>", FFACE_EPARSE, 1, NULL},
        {"", FFACE_EPARSE, 0, NULL},
        {"<stimuli/>", FFACE_ESCHEMA, 1, NULL},
        {"<other><stimulus id='a' type='fake' expression='joy'/></other>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli>\n<stimulus id='a' type='masked' felt='joy'/></stimuli>", FFACE_ESCHEMA, 2, NULL},
        {"<stimuli><stimulus id='a b' type='fake' expression='joy'/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli><stimulus id='../x' type='fake' expression='joy'/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli><stimulus id='a' type='masking' felt='x' fake='y'/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli><stimulus id='a' type='modulated' expression='joy'/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli><stimulus id='a' type='fake' expression=''/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli seed='-1'><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli><stimulus id='a' type='fake' expression='j'/><options/></stimuli>", FFACE_ESCHEMA, 1, NULL},
        {"<stimuli>\n\n<stimulus id='a' type='modulated' expression='j' factor='0'/></stimuli>", FFACE_ERANGE, 3,
         "factor 0 is not > 0"},
        {"<stimuli><each type='modulated' factor='-2' expressions='j'/></stimuli>", FFACE_ERANGE, 1, "factor"},
        {"<stimuli><options threshold='1'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "threshold 1 is not in (0, 1)"},
        {"<stimuli><envelope fps='0'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "envelope"},
        {"<stimuli><envelope attack='4000'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "envelope"},
        {"<stimuli seed='99999999999999999999999'><stimulus id='a' type='fake' expression='j'/></stimuli>",
         FFACE_ERANGE, 1, "seed"},
        {"<stimuli>\n<stimulus id='a' type='fake' expression='j'/>\n<stimulus id='a' type='inhibited' "
         "expression='k'/></stimuli>",
         FFACE_EDUP, 3, "first on line 2"},
        {"<!DOCTYPE stimuli [<!ENTITY e 'joy'>]><stimuli><stimulus id='a' type='fake' expression='&e;'/></stimuli>",
         FFACE_EPARSE, 1, "entity"},
        {"<!DOCTYPE stimuli SYSTEM 'http://example.org/x.dtd'><stimuli/>", FFACE_EPARSE, 1, "DOCTYPE"},
        {"<stimuli><stimulus id='a' type='fake' expression='j'/></stimuli>\x01", FFACE_EPARSE, 1, NULL},
        /* each bound of the envelope and of the threshold */
        {"<stimuli><envelope attack='-1'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "envelope: durations must be >= 0"},
        {"<stimuli><envelope sustain='-1'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "envelope"},
        {"<stimuli><envelope release='-1'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "envelope"},
        {"<stimuli><envelope fps='1001'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "fps in (0, 1000]"},
        {"<stimuli><options threshold='0'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "threshold 0 is not in (0, 1)"},
        {"<stimuli><options threshold='-0.5'/><stimulus id='a' type='fake' expression='j'/></stimuli>", FFACE_ERANGE, 1,
         "threshold -0.5 is not in (0, 1)"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fface_stimuli_spec *spec = (fface_stimuli_spec *)1;
        fface_error err;
        fface_error_clear(&err);
        int rc = load(cases[i].doc, &spec, &err);
        if (rc != cases[i].code)
            fail_msg("case %zu: status %d, expected %d (%s)", i, rc, cases[i].code, err.message);
        assert_null(spec);
        assert_string_equal(err.file, "/data/specs/s.xml");
        if (cases[i].line)
            assert_int_equal(err.line, cases[i].line);
        if (cases[i].message && !strstr(err.message, cases[i].message))
            fail_msg("case %zu: message '%s' lacks '%s'", i, err.message, cases[i].message);
    }
}

static void test_long_names_and_io(void **state)
{
    (void)state;
    char name[300], doc[800];
    memset(name, 'x', 200);
    name[200] = '\0';
    fface_stimuli_spec *spec = NULL;
    fface_error err;
    snprintf(doc, sizeof doc, "<stimuli><stimulus id='a' type='fake' expression='%s'/></stimuli>", name);
    assert_int_equal(load(doc, &spec, &err), FFACE_ERANGE);
    assert_non_null(strstr(err.message, "longer than 127 bytes"));
    snprintf(doc, sizeof doc, "<stimuli><each type='fake' expressions='j %s'/></stimuli>", name);
    assert_int_equal(load(doc, &spec, &err), FFACE_ERANGE);
    /* generated ids keep letters, digits, '_', '.' and '-', and replace anything else with '_' */
    assert_int_equal(load("<stimuli><pairs type='masked' expressions='Ab.9-z_ x+y:z'/></stimuli>", &spec, &err), FFACE_OK);
    assert_int_equal(spec->n, 2);
    assert_string_equal(spec->items[0].id, "masked-Ab.9-z_-x_y_z");
    assert_string_equal(spec->items[1].id, "masked-x_y_z-Ab.9-z_");
    assert_string_equal(spec->items[0].fake, "x+y:z");
    fface_stimuli_free(spec);
    /* a name too long in each role of the two-name types */
    const char *const two[][2] = {{"type='masked' felt='", "' fake='j'"}, {"type='masked' felt='j' fake='", "'"},
                                  {"type='qualified' felt='", "' with='j'"}, {"type='qualified' felt='j' with='", "'"},
                                  {"type='inhibited' expression='", "'"}, {"type='modulated' expression='", "' factor='2'"}};
    for (int i = 0; i < 6; i++) {
        char attrs[400];
        snprintf(attrs, sizeof attrs, "%s%s%s", two[i][0], name, two[i][1]);
        snprintf(doc, sizeof doc, "<stimuli>\n<stimulus id='a' %s/></stimuli>", attrs);
        assert_int_equal(load(doc, &spec, &err), FFACE_ERANGE);
        assert_int_equal(err.line, 2);
        assert_non_null(strstr(err.message, "is longer than 127 bytes"));
    }
    memset(name, 'y', 120);
    name[120] = '\0';
    snprintf(doc, sizeof doc, "<stimuli><pairs type='masked' expressions='%s j'/></stimuli>", name);
    assert_int_equal(load(doc, &spec, &err), FFACE_ERANGE);
    assert_non_null(strstr(err.message, "generated id"));
    /* 317 names make 100,172 ordered pairs: over the limit of 100,000 stimuli */
    size_t cap = 317 * 8 + 200;
    char *big = malloc(cap);
    size_t len = (size_t)snprintf(big, cap, "<stimuli>\n<pairs type='masked' expressions='");
    for (int i = 0; i < 317; i++)
        len += (size_t)snprintf(big + len, cap - len, "e%d ", i);
    snprintf(big + len, cap - len, "'/></stimuli>");
    assert_int_equal(load(big, &spec, &err), FFACE_ERANGE);
    assert_non_null(strstr(err.message, "more than 100000 stimuli"));
    assert_int_equal(err.line, 2);
    free(big);
    assert_int_equal(fface_stimuli_load("/nonexistent/spec.xml", &spec, &err), FFACE_EIO);
    assert_null(spec);
    assert_int_equal(fface_stimuli_load(NULL, &spec, &err), FFACE_EINVAL);
    assert_int_equal(fface_stimuli_load_memory(NULL, 0, NULL, &spec, &err), FFACE_EINVAL);
    /* from a file, with a NULL error report */
    const char *ok = "<stimuli><stimulus id='a' type='fake' expression='joy'/></stimuli>";
    char path[256];
    assert_non_null(fface_test_tmpfile(ok, strlen(ok), path, sizeof path));
    assert_int_equal(fface_stimuli_load(path, &spec, NULL), 0);
    assert_int_equal(spec->n, 1);
    assert_string_equal(spec->path, path);
    fface_stimuli_free(spec);
    assert_int_equal(fface_stimuli_load_memory("<x", 2, NULL, &spec, NULL), FFACE_EPARSE);
    unlink(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_example),
        cmocka_unit_test(test_defaults_paths_and_ids),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_long_names_and_io),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
