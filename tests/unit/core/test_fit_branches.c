/* Unit tests of the fit module's refusals and the profile writer's forms (fit.c, profile_out.c):
 * each invalid argument or option of fface_fitparams_apply, fface_fit, fface_fit_predict and the
 * cross-validations, and the writer's names, escapes, optional parts and write error.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/fit.h"

typedef struct fx {
    fface_library *lib;
    fface_fuzzifier fz;
    fface_simopts base;
    fface_areamap map;
    fface_judgments j;
} fx;

static int setup(void **state)
{
    fx *f = calloc(1, sizeof *f);
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&f->lib, &err), FFACE_OK);
    fface_ranges r;
    const fface_library *libs[1] = {f->lib};
    assert_int_equal(fface_ranges_from_libraries(libs, 1, &r), FFACE_OK);
    fface_fuzzifier_init(&f->fz, &r, 15);
    fface_simopts_default(&f->base);
    f->base.fuzzifier = &f->fz;
    assert_int_equal(fface_areamap_load_bundled("masking", &f->map, &err), FFACE_OK);
    fface_judgments_init(&f->j);
    const char *text = "a,b,similarity\nanger,joy,1\nanger,fear,3\njoy,fear,2\n";
    assert_int_equal(fface_judgments_parse(text, strlen(text), "j.csv", NULL, &f->j, &err), FFACE_OK);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fx *f = *state;
    fface_judgments_free(&f->j);
    fface_library_free(f->lib);
    free(f);
    return 0;
}

static void test_apply_refusals(void **state)
{
    fx *f = *state;
    fface_fitparams p;
    fface_fitparams_default(&p, &f->map);
    fface_simopts o = f->base;
    fface_fuzzifier fz = f->fz;
    fface_error err;
    assert_int_equal(fface_fitparams_apply(NULL, &f->map, &o, &fz, &err), FFACE_EINVAL);
    assert_int_equal(fface_fitparams_apply(&p, &f->map, NULL, &fz, &err), FFACE_EINVAL);
    assert_int_equal(fface_fitparams_apply(&p, &f->map, &o, NULL, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "fit parameters need a positive divisor and alpha");
    const double bad[] = {INFINITY, NAN, -1};
    for (int i = 0; i < 3; i++) {
        fface_fitparams_default(&p, &f->map);
        p.divisor = bad[i];
        assert_int_equal(fface_fitparams_apply(&p, &f->map, &o, &fz, &err), FFACE_EINVAL);
        fface_fitparams_default(&p, &f->map);
        p.alpha = bad[i];
        assert_int_equal(fface_fitparams_apply(&p, &f->map, &o, &fz, &err), FFACE_EINVAL);
        fface_fitparams_default(&p, &f->map);
        p.area_weight[7] = bad[i];
        assert_int_equal(fface_fitparams_apply(&p, &f->map, &o, &fz, &err), FFACE_EINVAL);
        assert_non_null(strstr(err.message, "of 'lower_lip' is not positive"));
    }
    /* weights without a map are left out; a map without weights weighs nothing */
    fface_fitparams_default(&p, &f->map);
    p.area_weight[0] = 4;
    o.weighted = 0;
    assert_int_equal(fface_fitparams_apply(&p, NULL, &o, &fz, &err), FFACE_OK);
    assert_int_equal(o.weighted, 0);
    fface_fitparams_default(&p, NULL);
    assert_int_equal(p.n_areas, 0);
    assert_int_equal(fface_fitparams_apply(&p, &f->map, &o, &fz, &err), FFACE_OK);
    assert_int_equal(o.weighted, 0);
}

static void test_fit_refusals(void **state)
{
    fx *f = *state;
    fface_fitparams start, best;
    fface_fitparams_default(&start, &f->map);
    fface_fitopts fo;
    fface_error err;
    fface_judgments empty;
    fface_judgments_init(&empty);
    double out[3];
    fface_agreement ag[2];
    /* no judgments, library or options */
    fface_fitopts_default(&fo);
    assert_int_equal(fface_fit(NULL, f->lib, &f->base, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit(&empty, f->lib, &f->base, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit(&f->j, NULL, &f->base, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit(&f->j, f->lib, NULL, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit(&f->j, f->lib, &f->base, NULL, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "no judgments, library or options to fit");
    assert_int_equal(fface_fit_predict(&empty, f->lib, &f->base, &f->fz, &f->map, &start, out, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit_agreement(&empty, f->lib, &f->base, &f->fz, &f->map, &start, ag, NULL, &err),
                     FFACE_EINVAL);
    /* options: tau, ridge, iterations */
    assert_int_equal(fface_fit(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, NULL, &best, &err), FFACE_EINVAL);
    struct {
        double tau, ridge;
        int max_iter;
    } bad[] = {{INFINITY, 0.05, 400}, {NAN, 0.05, 400}, {0.1, -1, 400}, {0.1, INFINITY, 400}, {0.1, NAN, 400},
               {0.1, 0.05, 0}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fface_fitopts_default(&fo);
        fo.tau = bad[i].tau;
        fo.ridge = bad[i].ridge;
        fo.max_iter = bad[i].max_iter;
        assert_int_equal(fface_fit(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_EINVAL);
        assert_string_equal(err.message, "fit options need tau > 0, ridge >= 0 and at least one iteration");
        assert_int_equal(fface_fit_cv_sources(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, &fo, ag, &err),
                         FFACE_EINVAL);
        assert_int_equal(fface_fit_cv_pairs(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, &fo, ag, NULL, &err),
                         FFACE_EINVAL);
    }
    /* a start whose parameters do not apply */
    fface_fitopts_default(&fo);
    start.divisor = -3;
    assert_int_equal(fface_fit_predict(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, out, &err), FFACE_EINVAL);
}

/* Without a map the fit has no area weights to free: divisor and alpha only (two restarts). */
static void test_fit_without_map(void **state)
{
    fx *f = *state;
    fface_fitparams start, best;
    fface_fitparams_default(&start, NULL);
    fface_fitopts fo;
    fface_fitopts_default(&fo);
    fo.restarts = 2;
    fo.max_iter = 60;
    fface_error err;
    assert_int_equal(fface_fit(&f->j, f->lib, &f->base, &f->fz, NULL, &start, &fo, &best, &err), FFACE_OK);
    assert_int_equal(best.n_areas, 0);
    assert_true(best.divisor > 0 && isfinite(best.divisor));
    assert_true(best.alpha > 0 && isfinite(best.alpha));
    /* only alpha free: the divisor stays the start's */
    fo.fit_divisor = 0;
    fo.fit_areas = 0;
    start.divisor = 9;
    assert_int_equal(fface_fit(&f->j, f->lib, &f->base, &f->fz, &f->map, &start, &fo, &best, &err), FFACE_OK);
    assert_close(best.divisor, 9, 0);
}

static char *write_profile(const fface_fit_profile *prof, int expect, fface_error *err)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    fface_error_clear(err);
    assert_int_equal(fface_fit_profile_write(fp, prof, err), expect);
    fclose(fp);
    return buf;
}

static void test_profile_writer(void **state)
{
    fx *f = *state;
    fface_fitparams p;
    fface_fitparams_default(&p, NULL);   /* no area weights */
    p.alpha = 2.5;
    fface_fit_profile prof = {.name = "Fit_1-a.b", .description = "tab\there\nline\x01\x1f end", .source = "",
                              .params = &p};
    fface_error err;
    char *out = write_profile(&prof, FFACE_OK, &err);
    assert_non_null(strstr(out, "<profile name=\"Fit_1-a.b\">\n"));
    assert_non_null(strstr(out, "  <description>tab\there\nline end</description>\n"));
    assert_null(strstr(out, "<source>"));
    assert_non_null(strstr(out, "  <similarity owa=\"quantifier:2.5\">\n    <fuzzification divisor=\"15\"/>\n"
                                "  </similarity>\n</profile>\n"));
    assert_null(strstr(out, "area-weights"));
    free(out);
    /* names: letters or '_' first, then digits, '-' and '.' too; 1 to 63 characters */
    static const char *const bad_names[] = {"", "9lives", "-x", ".x", "a b", "a:b", "caf\xc3\xa9",
                                            "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"};
    for (size_t i = 0; i < sizeof bad_names / sizeof bad_names[0]; i++) {
        prof.name = bad_names[i];
        free(write_profile(&prof, FFACE_EINVAL, &err));
        assert_non_null(strstr(err.message, "is not a name"));
    }
    prof.name = NULL;
    free(write_profile(&prof, FFACE_EINVAL, &err));
    assert_non_null(strstr(err.message, "profile name '' is not a name"));
    prof.name = "_aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";   /* 63 */
    free(write_profile(&prof, FFACE_OK, &err));
    prof.name = "ok";
    /* parameters */
    const double bad[] = {0, -1, INFINITY, NAN};
    for (int i = 0; i < 4; i++) {
        p.divisor = bad[i];
        free(write_profile(&prof, FFACE_EINVAL, &err));
        assert_string_equal(err.message, "divisor and alpha must be positive");
        p.divisor = 15;
        p.alpha = bad[i];
        free(write_profile(&prof, FFACE_EINVAL, &err));
        p.alpha = 1;
    }
    fface_fitparams_default(&p, &f->map);
    free(write_profile(&prof, FFACE_EINVAL, &err));   /* weights without their map */
    assert_string_equal(err.message, "area weights without their area map");
    fface_areamap other = f->map;
    other.n_areas = 3;
    prof.map = &other;
    free(write_profile(&prof, FFACE_EINVAL, &err));
    prof.map = &f->map;
    prof.params = NULL;
    free(write_profile(&prof, FFACE_EINVAL, &err));
    assert_string_equal(err.message, "no parameters to write");
    prof.params = &p;
    assert_int_equal(fface_fit_profile_write(NULL, &prof, &err), FFACE_EINVAL);
    assert_int_equal(fface_fit_profile_write(stdout, NULL, &err), FFACE_EINVAL);
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        assert_int_equal(fface_fit_profile_write(full, &prof, &err), FFACE_EIO);
        assert_string_equal(err.message, "write error");
        fclose(full);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_apply_refusals, setup, teardown),
        cmocka_unit_test_setup_teardown(test_fit_refusals, setup, teardown),
        cmocka_unit_test_setup_teardown(test_fit_without_map, setup, teardown),
        cmocka_unit_test_setup_teardown(test_profile_writer, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
