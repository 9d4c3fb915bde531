/* Unit tests of the complex module's accessors at their bounds, the configuration's refusals (SFR
 * aggregation, FAPs in no area, winner-take-all orders), the options' threshold, and the
 * explanations of every type (complex.c, explain.c). Expected texts follow from the bundled rules.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/complex.h"

#include "complex_fixture.h"

static void test_names(void **state)
{
    (void)state;
    assert_null(fface_complex_type_name((fface_complex_type)-1));
    assert_null(fface_complex_type_name((fface_complex_type)5));
    assert_string_equal(fface_complex_type_name(FFACE_COMPLEX_MODULATED), "modulated");
    fface_complex_type t = FFACE_COMPLEX_FAKE;
    assert_int_equal(fface_complex_type_parse("masking", &t), FFACE_ENOTFOUND);
    assert_int_equal(t, FFACE_COMPLEX_FAKE);
    assert_int_equal(fface_complex_type_parse("qualified", &t), FFACE_OK);
    assert_int_equal(t, FFACE_COMPLEX_QUALIFIED);
    assert_string_equal(fface_source_name(FFACE_SOURCE_UNDECIDED), "undecided");
    assert_string_equal(fface_source_name(-1), "?");
    assert_string_equal(fface_source_name(4), "?");
}

static void test_accessors_at_bounds(void **state)
{
    fixture *fx = *state;
    const fface_complex *c = fx->ctx;
    size_t nb = fface_complex_basic_count(c);
    assert_int_equal(nb, 7);
    assert_string_equal(fface_complex_basic(c, nb - 1)->name, "neutral");
    assert_null(fface_complex_basic(c, nb));
    size_t nfelt = fface_complex_rule_count(c, FFACE_RULES_FELT);
    assert_true(nfelt > 0);
    assert_int_equal(fface_complex_rule_count(c, (fface_rules_role)2), 0);
    assert_int_equal(fface_complex_rule_count(c, (fface_rules_role)-1), 0);
    assert_non_null(fface_complex_rule_text(c, FFACE_RULES_FELT, nfelt - 1));
    assert_null(fface_complex_rule_text(c, FFACE_RULES_FELT, nfelt));
    assert_null(fface_complex_rule_text(c, (fface_rules_role)2, 0));
    int na = fface_complex_areamap(c)->n_areas;
    assert_int_equal(fface_complex_rule_concludes(c, FFACE_RULES_FELT, nfelt, 0), 0);
    assert_int_equal(fface_complex_rule_concludes(c, FFACE_RULES_FELT, 0, (size_t)na), 0);
    /* some rule concludes on each area */
    for (int a = 0; a < na; a++) {
        int any = 0;
        for (size_t r = 0; r < nfelt; r++)
            any |= fface_complex_rule_concludes(c, FFACE_RULES_FELT, r, (size_t)a);
        assert_int_equal(any, 1);
    }
    assert_non_null(fface_complex_rules_path(c, 0));
    assert_non_null(strstr(fface_complex_rules_path(c, 2), "compose.fll"));
    assert_null(fface_complex_rules_path(c, -1));
    assert_null(fface_complex_rules_path(c, 3));
    /* rule_decides: no profile, a bad role, an area beyond the maximum */
    assert_int_equal(fface_complex_masked(c, expr(fx, "disappointment"), expr(fx, "joy"), &fx->opts, fx->ws, fx->res,
                                          NULL), FFACE_OK);
    assert_int_equal(fface_complex_rule_decides(c, NULL, FFACE_RULES_FELT, 0, 0), 0);
    assert_int_equal(fface_complex_rule_decides(c, &fx->res->felt, (fface_rules_role)2, 0, 0), 0);
    assert_int_equal(fface_complex_rule_decides(c, &fx->res->felt, FFACE_RULES_FELT, 0, FFACE_MAX_AREAS), 0);
    assert_int_equal(fface_complex_rule_decides(c, &fx->res->felt, FFACE_RULES_FELT, FFACE_COMPLEX_MAX_RULES, 0), 0);
    /* rule_for_area's refusals */
    char buf[256];
    assert_int_equal(fface_complex_rule_for_area(c, FFACE_RULES_FELT, nfelt, 0, buf, sizeof buf), FFACE_EINVAL);
    assert_int_equal(fface_complex_rule_for_area(c, FFACE_RULES_FELT, 0, (size_t)na, buf, sizeof buf), FFACE_EINVAL);
    assert_int_equal(fface_complex_rule_for_area(c, FFACE_RULES_FELT, 0, 0, NULL, sizeof buf), FFACE_EINVAL);
    assert_int_equal(fface_complex_rule_for_area(c, FFACE_RULES_FELT, 0, 0, buf, 0), FFACE_EINVAL);
    /* a rule cut to the clause of one area reads "if ... -> area is ..." */
    for (size_t r = 0; r < nfelt; r++)
        if (fface_complex_rule_concludes(c, FFACE_RULES_FELT, r, 0)) {
            assert_int_equal(fface_complex_rule_for_area(c, FFACE_RULES_FELT, r, 0, buf, sizeof buf), FFACE_OK);
            char want[64];
            snprintf(want, sizeof want, " -> %s is ", fface_complex_areamap(c)->area_name[0]);
            assert_non_null(strstr(buf, want));
            assert_null(strstr(buf, " then "));
            break;
        }
}

static void test_config_refusals(void **state)
{
    fixture *fx = *state;
    fface_complex *ctx = (fface_complex *)1;
    fface_error err;
    fface_complex_config cfg;
    fface_complex_config_default(&cfg);
    cfg.aggregation = (fface_sfr_aggregation)7;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_EINVAL);
    assert_null(ctx);
    assert_string_equal(err.message, "unknown SFR aggregation 7");
    fface_complex_config_default(&cfg);
    cfg.outside = (fface_outside_policy)9;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "unknown policy 9 for FAPs in no area");
    fface_complex_config_default(&cfg);
    const char *const stranger[] = {"anger", "glee", NULL};
    cfg.wta_order = stranger;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "winner-take-all order: 'glee' is not a basic expression");
    const char *const twice[] = {"anger", "fear", "anger", NULL};
    cfg.wta_order = twice;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "winner-take-all order: 'anger' is given twice");
    const char *const short_order[] = {"joy", "anger", NULL};
    cfg.wta_order = short_order;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "winner-take-all order names 2 expressions, the basic set has 7");
    /* a full order loads */
    const char *const full[] = {"neutral", "surprise", "sadness", "joy", "fear", "disgust", "anger", NULL};
    cfg.wta_order = full;
    assert_int_equal(fface_complex_load(fx->lib, &cfg, &ctx, &err), FFACE_OK);
    fface_complex_free(ctx);
}

static void test_threshold_refusals(void **state)
{
    fixture *fx = *state;
    const fface_expr *joy = expr(fx, "joy");
    fface_error err;
    fface_complex_opts o = fx->opts;
    const double bad[] = {-0.1, 1, NAN, INFINITY};
    for (int i = 0; i < 4; i++) {
        o.threshold = bad[i];
        assert_int_equal(fface_complex_fake(fx->ctx, joy, &o, fx->ws, fx->res, &err), FFACE_EINVAL);
        assert_non_null(strstr(err.message, "is not in [0, 1)"));
    }
    o.threshold = 0.3;   /* the bundled composition has a threshold to move */
    assert_int_equal(fface_complex_fake(fx->ctx, joy, &o, fx->ws, fx->res, &err), FFACE_OK);
    assert_true(isfinite(fface_complex_compose_threshold(fx->ctx)));
}

static char *explain(const fixture *fx)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_int_equal(fface_complex_explain(fx->ctx, fx->res, fp), FFACE_OK);
    fclose(fp);
    return buf;
}

/* The heading and reasons of each type; winner-take-all with a seeded draw and its own threshold. */
static void test_explain_types(void **state)
{
    fixture *fx = *state;
    const fface_expr *joy = expr(fx, "joy"), *sad = expr(fx, "sadness");
    char *t;
    assert_int_equal(fface_complex_fake(fx->ctx, joy, &fx->opts, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_non_null(strstr(t, "fake joy: joy simulated over a neutral felt state (masked with felt = neutral)\n"));
    free(t);
    assert_int_equal(fface_complex_inhibited(fx->ctx, sad, &fx->opts, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_non_null(strstr(t, "inhibited sadness: sadness felt and hidden behind a neutral face (masked with fake = "
                              "neutral)\n"));
    free(t);
    assert_int_equal(fface_complex_qualified(fx->ctx, sad, joy, &fx->opts, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_non_null(strstr(t, "sadness qualified by joy: sadness shown in full, joy added where sadness is silent\n"));
    assert_non_null(strstr(t, "areas:\n"));
    assert_non_null(strstr(t, "(the felt expression moves this area)"));
    assert_null(strstr(t, "SFRfelt"));
    free(t);
    /* joy qualified by itself: nowhere silent, so nothing is added from the second */
    assert_int_equal(fface_complex_qualified(fx->ctx, joy, joy, &fx->opts, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_null(strstr(t, "(the felt expression is silent here)"));
    free(t);
    const double factors[] = {2, 0.5, 1};
    const char *const words[] = {"(intensified)", "(de-intensified)", "(unchanged)"};
    for (int i = 0; i < 3; i++) {
        assert_int_equal(fface_complex_modulated(fx->ctx, joy, factors[i], &fx->opts, fx->ws, fx->res, NULL), FFACE_OK);
        t = explain(fx);
        assert_non_null(strstr(t, words[i]));
        assert_non_null(strstr(t, "joy modulated by "));
        assert_non_null(strstr(t, "(scaled)"));
        free(t);
    }
    fface_complex_opts o = fx->opts;
    o.winner_take_all = 1;
    o.undecided = FFACE_UNDECIDED_RANDOM;
    o.seed = 42;
    o.threshold = 0.25;
    assert_int_equal(fface_complex_masked(fx->ctx, sad, joy, &o, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_non_null(strstr(t, "rules: winner-take-all similarity vector; undecided areas: seeded draw (seed 42); "
                              "threshold t = 0.25\n"));
    assert_non_null(strstr(t, "(rule input)"));
    free(t);
}

/* Undecided areas are explained with their policy: fake by policy, or drawn with the seed. */
static void test_explain_undecided(void **state)
{
    fixture *fx = *state;
    const fface_expr *felt = expr(fx, "disappointment"), *fake = expr(fx, "contempt");
    fface_complex_opts o = fx->opts;
    o.threshold = 0.95;   /* almost every degree in the middle band */
    assert_int_equal(fface_complex_masked(fx->ctx, felt, fake, &o, fx->ws, fx->res, NULL), FFACE_OK);
    char *t = explain(fx);
    assert_non_null(strstr(t, ": undecided, fake by policy)"));
    assert_non_null(strstr(t, "undecided areas: fake; threshold t = 0.95\n"));
    assert_non_null(strstr(t, "(felt unclear, fake unclear"));
    free(t);
    o.undecided = FFACE_UNDECIDED_RANDOM;
    o.seed = 5;
    assert_int_equal(fface_complex_masked(fx->ctx, felt, fake, &o, fx->ws, fx->res, NULL), FFACE_OK);
    t = explain(fx);
    assert_non_null(strstr(t, ": undecided, drawn)"));
    assert_non_null(strstr(t, "undecided areas: seeded draw (seed 5)"));
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names),
        cmocka_unit_test_setup_teardown(test_accessors_at_bounds, setup, teardown),
        cmocka_unit_test_setup_teardown(test_config_refusals, setup, teardown),
        cmocka_unit_test_setup_teardown(test_threshold_refusals, setup, teardown),
        cmocka_unit_test_setup_teardown(test_explain_types, setup, teardown),
        cmocka_unit_test_setup_teardown(test_explain_undecided, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
