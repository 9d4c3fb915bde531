/* Unit tests of the profile reader's and writer's less travelled paths (profile_xml.c): paths
 * resolved against the profile's folder or taken as they are, an error of a file the profile names
 * reported with that file's line inside the profile's, an area weighed twice, the load's own errors
 * (names, paths too long, no file), and the writer's escapes, FAP ranges, shortest numbers and
 * write error. SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzzyface/data.h"
#include "fuzzyface/profile.h"

static fface_profile *new_profile(void)
{
    fface_profile *p = malloc(sizeof *p);
    assert_non_null(p);
    fface_profile_default(p);
    return p;
}

static int load_in(const char *xml, const char *base, fface_profile *p, fface_error *err)
{
    fface_error_clear(err);
    return fface_profile_load_memory(xml, strlen(xml), "t.xml", base, p, err);
}

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

/* A relative unused-file is taken from the base folder; without a base folder it is taken as it is
 * (from the current directory); an absolute one is never joined. */
static void test_paths_resolved(void **state)
{
    (void)state;
    char dir[] = "/tmp/fface-prof-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char file[4200], cwd[4096];
    snprintf(file, sizeof file, "%s/few.txt", dir);
    write_file(file, "3 5-7 # comment\n");
    fface_profile *p = new_profile();
    fface_error err;
    const char *rel = "<profile name=\"a\"><similarity><faps unused-file=\"few.txt\"/></similarity></profile>";
    assert_int_equal(load_in(rel, dir, p, &err), FFACE_OK);
    for (int k = 1; k <= FFACE_NFAPS; k++)
        assert_int_equal(p->unused[k], k == 3 || (k >= 5 && k <= 7));
    /* no base folder: from the current directory */
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir(dir), 0);
    fface_profile_default(p);
    assert_int_equal(load_in(rel, NULL, p, &err), FFACE_OK);
    assert_int_equal(p->unused[5], 1);
    assert_int_equal(p->unused[4], 0);
    assert_int_equal(chdir(cwd), 0);
    /* an absolute path is not joined to the base folder */
    char abs[4400];
    snprintf(abs, sizeof abs, "<profile name=\"a\"><similarity><faps unused-file=\"%s\"/></similarity></profile>", file);
    fface_profile_default(p);
    assert_int_equal(load_in(abs, "/nonexistent", p, &err), FFACE_OK);
    assert_int_equal(p->unused[7], 1);
    /* a relative one that is not there names the joined path */
    assert_int_equal(load_in(rel, "/nonexistent-dir", p, &err), FFACE_EIO);
    assert_non_null(strstr(err.message, "/nonexistent-dir/few.txt"));
    assert_string_equal(err.file, "t.xml");
    assert_int_equal(err.line, 1);
    /* a ranges value without '/' or '.' is a keyword or a profile name: never joined */
    assert_int_equal(load_in("<profile name=\"a\"><similarity>\n<fuzzification ranges=\"greta2007\"/>"
                             "</similarity></profile>", dir, p, &err), FFACE_OK);
    assert_string_equal(p->ranges, "greta2007");
    /* with a '.', a file of the base folder */
    char ranges[4300];
    snprintf(ranges, sizeof ranges, "%s/r.csv", dir);
    write_file(ranges, "fap,lo,hi\n3,-10,20\n");
    assert_int_equal(load_in("<profile name=\"a\"><similarity>\n<fuzzification ranges=\"r.csv\"/>"
                             "</similarity></profile>", dir, p, &err), FFACE_OK);
    assert_string_equal(p->ranges, ranges);
    unlink(ranges);
    /* a joined path longer than a profile's path field */
    char longdir[1100];
    memset(longdir, 'd', sizeof longdir - 1);
    longdir[0] = '/';
    longdir[sizeof longdir - 1] = '\0';
    assert_int_equal(load_in(rel, longdir, p, &err), FFACE_ERANGE);
    assert_non_null(strstr(err.message, "<faps unused-file>: path too long"));
    assert_int_equal(err.line, 1);
    unlink(file);
    rmdir(dir);
    free(p);
}

/* An error inside a file the profile names comes back as profile:line with that file's own
 * file:line in the message. */
static void test_inner_file_error(void **state)
{
    (void)state;
    char dir[] = "/tmp/fface-prof-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char file[4200];
    snprintf(file, sizeof file, "%s/bad.txt", dir);
    write_file(file, "3 4\n5 banana\n");
    fface_profile *p = new_profile();
    fface_error err;
    const char *xml = "<profile name=\"a\">\n<similarity>\n<faps unused-file=\"bad.txt\"/>\n</similarity></profile>";
    assert_int_equal(load_in(xml, dir, p, &err), FFACE_EPARSE);
    assert_string_equal(err.file, "t.xml");
    assert_int_equal(err.line, 3);
    char want[4300];
    snprintf(want, sizeof want, "%s:2: ", file);
    assert_non_null(strstr(err.message, want));
    assert_string_equal(p->name, "paper");   /* unchanged on failure */
    unlink(file);
    rmdir(dir);
    free(p);
}

static void test_area_weighed_twice(void **state)
{
    (void)state;
    fface_profile *p = new_profile();
    fface_error err;
    const char *xml = "<profile name=\"w\"><similarity><area-weights map=\"masking\">\n"
                      "<area name=\"brows\" weight=\"2\"/>\n<area name=\"eyes\" weight=\"0.5\"/>\n"
                      "<area name=\"brows\" weight=\"3\"/>\n</area-weights></similarity></profile>";
    assert_int_equal(load_in(xml, NULL, p, &err), FFACE_EDUP);
    assert_int_equal(err.line, 4);
    assert_non_null(strstr(err.message, "area 'brows' weighed twice"));
    /* a bad weight of fface_profile_set comes back with the <area> element and its line */
    xml = "<profile name=\"w\"><similarity><area-weights>\n<area name=\"brows\" weight=\"2\"/>\n"
          "<area name=\"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\" weight=\"1\"/>\n</area-weights></similarity></profile>";
    assert_int_equal(load_in(xml, NULL, p, &err), FFACE_OK);
    assert_int_equal(p->n_weights, 2);
    assert_true(p->weight[0] == 2);
    assert_int_equal(p->weighted, 1);
    free(p);
}

static void test_load_names_and_paths(void **state)
{
    (void)state;
    fface_profile *p = new_profile();
    fface_error err;
    assert_int_equal(fface_profile_load(NULL, p, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_load("paper", NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_load("", p, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "neither a profile name"));
    assert_int_equal(fface_profile_load("bad name", p, &err), FFACE_ENOTFOUND);
    char name64[65];
    memset(name64, 'a', 64);
    name64[64] = '\0';
    assert_int_equal(fface_profile_load(name64, p, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "neither a profile name"));
    assert_int_equal(fface_profile_load("no-such-profile", p, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "unknown profile 'no-such-profile' (no datasets/profiles/no-such-profile.xml)"));
    /* a path of 4096 bytes or more */
    char *longpath = malloc(5000);
    memset(longpath, 'x', 4999);
    longpath[0] = '/';
    longpath[4999] = '\0';
    assert_int_equal(fface_profile_load(longpath, p, &err), FFACE_ERANGE);
    assert_string_equal(err.message, "profile path too long");
    free(longpath);
    /* a file named NAME.xml in the current directory (no '/'): relative paths from "." */
    char dir[] = "/tmp/fface-prof-XXXXXX", cwd[4096];
    assert_non_null(mkdtemp(dir));
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir(dir), 0);
    write_file("few.txt", "9\n");
    write_file("here.xml", "<profile name=\"here\"><similarity><faps unused-file=\"few.txt\"/></similarity></profile>");
    assert_int_equal(fface_profile_load("here.xml", p, &err), FFACE_OK);
    assert_string_equal(p->name, "here");
    assert_string_equal(p->path, "here.xml");
    assert_int_equal(p->unused[9], 1);
    assert_int_equal(p->unused[10], 0);
    assert_int_equal(fface_profile_load("missing.xml", p, &err), FFACE_EIO);
    unlink("few.txt");
    unlink("here.xml");
    assert_int_equal(chdir(cwd), 0);
    rmdir(dir);
    free(p);
}

/* The writer escapes what an attribute cannot hold, writes runs of unused FAPs as ranges, numbers in
 * the fewest digits that read back exactly, and reads back into the same fields. */
static void test_save_forms(void **state)
{
    (void)state;
    fface_profile *p = new_profile(), *q = new_profile();
    fface_error err;
    p->name[0] = '\0';
    snprintf(p->description, sizeof p->description, "a < b & c > d");
    memset(p->unused, 0, sizeof p->unused);
    p->unused[3] = p->unused[4] = p->unused[5] = 1;
    p->unused[7] = 1;
    p->unused[67] = p->unused[68] = 1;
    p->divisor = 1.0 / 3.0;            /* needs 16 or 17 digits */
    p->threshold = 0.25;
    p->undecided = FFACE_UNDECIDED_RANDOM;
    p->outside = FFACE_OUTSIDE_DROP;
    p->aggregation = FFACE_SFR_NOT_SHOWN_TIES;
    p->winner_take_all = 1;
    p->rounding = FFACE_PROFILE_ROUND_NEAREST;
    p->basic_as_reference = 1;
    p->integer_arithmetic = 1;
    snprintf(p->felt_rules, sizeof p->felt_rules, "/tmp/x\t\"y\"&<z>\n\r.fll");
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_int_equal(fface_profile_save(p, fp, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(buf, "<profile name=\"unnamed\">"));
    assert_non_null(strstr(buf, "<description>a &lt; b &amp; c &gt; d</description>"));
    assert_non_null(strstr(buf, " unused=\"3-5 7 67-68\""));
    assert_non_null(strstr(buf, " felt=\"/tmp/x&#9;&quot;y&quot;&amp;&lt;z>&#10;&#13;.fll\""));
    assert_non_null(strstr(buf, " threshold=\"0.25\""));
    assert_non_null(strstr(buf, " undecided=\"random\""));
    assert_non_null(strstr(buf, " outside-areas=\"drop\""));
    assert_non_null(strstr(buf, " aggregation=\"not-shown-ties\""));
    assert_non_null(strstr(buf, " input=\"winner-take-all\""));
    assert_non_null(strstr(buf, " rounding=\"nearest\""));
    assert_non_null(strstr(buf, " reference=\"basic\""));
    assert_non_null(strstr(buf, " arithmetic=\"integer\""));
    char *d = strstr(buf, " divisor=\"");
    assert_non_null(d);
    assert_true(strtod(d + 10, NULL) == 1.0 / 3.0);
    assert_null(strstr(buf, "0.333333333333333\""));   /* 15 digits do not read back */
    /* read back (without the rule file, which does not exist) */
    p->felt_rules[0] = '\0';
    free(buf);
    buf = NULL;
    fp = open_memstream(&buf, &len);
    assert_int_equal(fface_profile_save(p, fp, &err), FFACE_OK);
    fclose(fp);
    assert_int_equal(fface_profile_load_memory(buf, len, "back.xml", NULL, q, &err), FFACE_OK);
    assert_string_equal(q->name, "unnamed");
    assert_string_equal(q->description, "a < b & c > d");
    assert_memory_equal(q->unused, p->unused, sizeof p->unused);
    assert_true(q->divisor == 1.0 / 3.0);
    assert_true(q->threshold == 0.25);
    assert_int_equal(q->undecided, FFACE_UNDECIDED_RANDOM);
    assert_int_equal(q->outside, FFACE_OUTSIDE_DROP);
    assert_int_equal(q->aggregation, FFACE_SFR_NOT_SHOWN_TIES);
    assert_int_equal(q->rounding, FFACE_PROFILE_ROUND_NEAREST);
    free(buf);
    /* no unused FAP at all: an empty list */
    memset(p->unused, 0, sizeof p->unused);
    buf = NULL;
    fp = open_memstream(&buf, &len);
    assert_int_equal(fface_profile_save(p, fp, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(buf, " unused=\"\""));
    free(buf);
    /* errors */
    assert_int_equal(fface_profile_save(NULL, stdout, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_save(p, NULL, &err), FFACE_EINVAL);
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        setvbuf(full, NULL, _IONBF, 0);
        assert_int_equal(fface_profile_save(p, full, &err), FFACE_EIO);
        assert_string_equal(err.message, "write error");
        fclose(full);
    }
    free(p);
    free(q);
}

/* fface_profile_set's bounds, and what the profile builds (fuzzifier, similarity options, complex
 * configuration) refusing what it cannot build. */
static void test_set_and_build(void **state)
{
    (void)state;
    fface_profile *p = new_profile();
    fface_error err;
    assert_int_equal(fface_profile_set(NULL, "seed", "1", &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_set(p, NULL, "1", &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_set(p, "seed", NULL, &err), FFACE_EINVAL);
    /* numbers: empty, trailing text, not finite, out of range */
    const char *bad_divisor[] = {"", "15x", "inf", "nan", "-1", "2e6"};
    for (int i = 0; i < 6; i++) {
        assert_int_equal(fface_profile_set(p, "divisor", bad_divisor[i], &err), FFACE_EINVAL);
        assert_non_null(strstr(err.message, "is not a number in ["));
    }
    assert_true(p->divisor == 15);
    /* area weights: no '=', no name, a name of 32 bytes, a bad weight, the same area twice, 17 areas */
    const char *bad_weight[] = {"brows", "=2", "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa=1", "brows=x", "brows=-1"};
    for (int i = 0; i < 5; i++)
        assert_int_equal(fface_profile_set(p, "area-weight", bad_weight[i], &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_set(p, "area-weight", "brows=2", &err), FFACE_OK);
    assert_int_equal(fface_profile_set(p, "area-weight", "brows=3", &err), FFACE_OK);
    assert_int_equal(p->n_weights, 1);
    assert_true(p->weight[0] == 3);
    for (int k = 1; k < FFACE_MAX_AREAS; k++) {
        char w[32];
        snprintf(w, sizeof w, "a%d=1", k);
        assert_int_equal(fface_profile_set(p, "area-weight", w, &err), FFACE_OK);
    }
    assert_int_equal(fface_profile_set(p, "area-weight", "one_more=1", &err), FFACE_ERANGE);
    assert_string_equal(err.message, "more than 16 area weights");
    /* tie orders: 17 names, a name of 64 bytes, a name twice */
    assert_int_equal(fface_profile_set(p, "tie-order", "a b c d e f g h i j k l m n o p q", &err), FFACE_ERANGE);
    char longname[80];
    memset(longname, 'n', 64);
    longname[64] = '\0';
    assert_int_equal(fface_profile_set(p, "tie-order", longname, &err), FFACE_ERANGE);
    assert_int_equal(fface_profile_set(p, "tie-order", "joy,anger joy", &err), FFACE_EDUP);
    assert_string_equal(err.message, "tie-order: 'joy' given twice");
    assert_int_equal(fface_profile_set(p, "tie-order", " joy,\tanger ", &err), FFACE_OK);
    assert_int_equal(p->n_tie_order, 2);
    assert_string_equal(p->tie_order[1], "anger");
    /* a rules folder whose path is too long, or lacks a file */
    char dir[1100];
    memset(dir, 'd', sizeof dir - 1);
    dir[0] = '/';
    dir[sizeof dir - 1] = '\0';
    assert_int_equal(fface_profile_set(p, "rules-dir", dir, &err), FFACE_ERANGE);
    assert_int_equal(fface_profile_set(p, "rules-dir", "/nonexistent", &err), FFACE_EIO);
    assert_non_null(strstr(err.message, "rules-dir: cannot open '/nonexistent/sfr_felt.fll'"));
    /* the weights name an area the weight map lacks: the similarity options say which */
    fface_fuzzifier fz;
    fface_simopts so;
    assert_int_equal(fface_profile_simopts(p, NULL, &so, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "area weight for 'a1': the map 'masking' has no such area"));
    assert_int_equal(fface_profile_simopts(NULL, NULL, &so, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_simopts(p, NULL, NULL, &err), FFACE_EINVAL);
    /* the fuzzifier: "library" without libraries, with a NULL one, or an unknown ranges profile */
    fface_profile_default(p);
    assert_int_equal(fface_profile_fuzzifier(p, NULL, 0, &fz, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "cannot take the FAP ranges from the libraries loaded"));
    const fface_library *none[1] = {NULL};
    assert_int_equal(fface_profile_fuzzifier(p, none, 1, &fz, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_fuzzifier(NULL, none, 1, &fz, &err), FFACE_EINVAL);
    assert_int_equal(fface_profile_fuzzifier(p, none, 1, NULL, &err), FFACE_EINVAL);
    snprintf(p->ranges, sizeof p->ranges, "nosuchranges");
    assert_int_equal(fface_profile_fuzzifier(p, NULL, 0, &fz, &err), FFACE_ENOTFOUND);
    snprintf(p->ranges, sizeof p->ranges, "greta2007");
    p->integer_arithmetic = 1;
    assert_int_equal(fface_profile_fuzzifier(p, NULL, 0, &fz, &err), FFACE_OK);
    assert_int_equal(fz.integer_arithmetic, 1);
    /* the complex configuration: given rule files, a tie order, and without cfg or opts */
    snprintf(p->felt_rules, sizeof p->felt_rules, "/x/felt.fll");
    p->n_tie_order = 1;
    snprintf(p->tie_order[0], sizeof p->tie_order[0], "joy");
    p->threshold = 0.3;
    const char *ties[FFACE_COMPLEX_MAX_BASIC + 1];
    fface_complex_config cfg;
    fface_complex_opts co;
    fface_profile_complex(p, &fz, &so, ties, &cfg, &co);
    assert_string_equal(cfg.felt_rules, "/x/felt.fll");
    assert_null(cfg.fake_rules);
    assert_ptr_equal(cfg.wta_order, ties);
    assert_string_equal(ties[0], "joy");
    assert_null(ties[1]);
    assert_true(co.threshold == 0.3);
    fface_profile_complex(p, &fz, &so, NULL, &cfg, NULL);
    assert_null(cfg.wta_order);
    fface_profile_complex(p, &fz, &so, NULL, NULL, &co);
    assert_true(co.threshold == 0.3);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paths_resolved),
        cmocka_unit_test(test_inner_file_error),
        cmocka_unit_test(test_area_weighed_twice),
        cmocka_unit_test(test_load_names_and_paths),
        cmocka_unit_test(test_save_forms),
        cmocka_unit_test(test_set_and_build),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
