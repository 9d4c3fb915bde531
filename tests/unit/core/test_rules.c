/* Unit tests of the rule engine: membership functions, norms and hedges against hand-computed
 * values, the defuzzifiers on aggregates small enough to sum by hand, the exact centroid against
 * hand integrals and GSL quadrature, inference details (activation methods, weights, chained
 * outputs, lock-range, lock-previous), the accessors, explanations, FLD and FLL I/O, the linter,
 * and that evaluation does not allocate.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/rules.h"
#include "rules/rules_internal.h"

static fface_engine *parse(const char *text)
{
    fface_engine *e = NULL;
    fface_error err;
    int rc = fface_engine_parse(text, strlen(text), "test.fll", &e, &err);
    if (rc) {
        char buf[1200];
        fail_msg("%s", fface_error_format(&err, buf, sizeof buf));
    }
    return e;
}

/* ---- membership functions ---------------------------------------------------------------- */

static const char terms_fll[] = "InputVariable: x\n"
                                "  range: -10 10\n"
                                "  term: tri Triangle 0 1 3\n"
                                "  term: trap Trapezoid 0 1 2 4 0.8\n"
                                "  term: rect Rectangle 1 2\n"
                                "  term: ramp Ramp 4 2\n"
                                "  term: gauss Gaussian 1 0.5\n"
                                "  term: bell Bell 0 2 1.5\n"
                                "  term: sig Sigmoid 0 2\n"
                                "  term: disc Discrete 0 0 1 1 3 0.5\n"
                                "  term: s SShape 0 2\n"
                                "  term: z ZShape 0 2\n"
                                "  term: pi PiShape 0 1 2 3\n"
                                "  term: con Concave 1 2\n"
                                "  term: cos Cosine 0 2\n"
                                "  term: spike Spike 0 1\n"
                                "  term: gp GaussianProduct 0 1 1 1\n"
                                "  term: sd SigmoidDifference 0 10 10 2\n"
                                "  term: sp SigmoidProduct 0 10 -10 2\n"
                                "  term: c Constant 0.5\n";

static double mu(const fface_engine *e, const char *term, double x)
{
    for (size_t t = 0; t < fface_engine_term_count(e, false, 0); t++)
        if (strcmp(fface_engine_term_name(e, false, 0, t), term) == 0)
            return fface_engine_term_membership(e, false, 0, t, x);
    fail_msg("no term %s", term);
    return NAN;
}

/* Each term's class and numbers as the file gives them (the height last), and the bounds. */
static void test_term_class_and_params(void **state)
{
    (void)state;
    fface_engine *e = parse(terms_fll);
    double p[8] = {0};
    assert_string_equal(fface_engine_term_class(e, false, 0, 0), "Triangle");
    assert_int_equal(fface_engine_term_params(e, false, 0, 0, p, 8), 3);
    assert_true(p[0] == 0 && p[1] == 1 && p[2] == 3);
    assert_string_equal(fface_engine_term_class(e, false, 0, 1), "Trapezoid");
    assert_int_equal(fface_engine_term_params(e, false, 0, 1, p, 8), 5);
    assert_true(p[0] == 0 && p[1] == 1 && p[2] == 2 && p[3] == 4 && p[4] == 0.8);
    /* only cap numbers are written, the count is of all of them */
    p[2] = -7.5;
    assert_int_equal(fface_engine_term_params(e, false, 0, 1, p, 2), 5);
    assert_true(p[0] == 0 && p[1] == 1 && p[2] == -7.5);
    assert_int_equal(fface_engine_term_params(e, false, 0, 1, NULL, 0), 5);
    assert_string_equal(fface_engine_term_class(e, false, 0, 7), "Discrete");
    assert_int_equal(fface_engine_term_params(e, false, 0, 7, p, 8), 6);
    assert_true(p[0] == 0 && p[1] == 0 && p[2] == 1 && p[3] == 1 && p[4] == 3 && p[5] == 0.5);
    assert_string_equal(fface_engine_term_class(e, false, 0, 17), "Constant");
    assert_int_equal(fface_engine_term_params(e, false, 0, 17, p, 8), 1);
    assert_true(p[0] == 0.5);
    assert_null(fface_engine_term_class(e, false, 0, 18));
    assert_null(fface_engine_term_class(e, true, 0, 0));
    assert_int_equal(fface_engine_term_params(e, false, 0, 18, p, 8), 0);
    assert_int_equal(fface_engine_term_params(e, false, 1, 0, p, 8), 0);
    fface_engine_free(e);
    e = parse("InputVariable: a\n  range: 0 1\n  term: t Triangle 0 0.5 1 0.25\n"
              "OutputVariable: y\n  range: 0 4\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n"
              "  term: lin Linear 2.5 -1\n");
    assert_int_equal(fface_engine_term_params(e, false, 0, 0, p, 8), 4);
    assert_true(p[0] == 0 && p[1] == 0.5 && p[2] == 1 && p[3] == 0.25);
    assert_string_equal(fface_engine_term_class(e, true, 0, 0), "Linear");
    assert_int_equal(fface_engine_term_params(e, true, 0, 0, p, 8), 2);
    assert_true(p[0] == 2.5 && p[1] == -1);
    fface_engine_free(e);
}

static void test_membership_hand_values(void **state)
{
    (void)state;
    fface_engine *e = parse(terms_fll);
    assert_close(mu(e, "tri", 0.5), 0.5, 1e-15);
    assert_close(mu(e, "tri", 2.5), 0.25, 1e-15);      /* (3 - 2.5) / (3 - 1) */
    assert_close(mu(e, "tri", 3.5), 0.0, 0);
    assert_close(mu(e, "trap", 3), 0.4, 1e-15);        /* 0.8 * (4 - 3) / (4 - 2) */
    assert_close(mu(e, "trap", 0.25), 0.2, 1e-15);     /* 0.8 * 0.25 */
    assert_close(mu(e, "trap", 1.5), 0.8, 1e-15);
    assert_close(mu(e, "rect", 1.5), 1.0, 0);
    assert_close(mu(e, "rect", 2.5), 0.0, 0);
    assert_close(mu(e, "rect", 2 + 5e-7), 1.0, 0);     /* fuzzylite's tolerance of 1e-6 */
    assert_close(mu(e, "rect", 2 + 2e-6), 0.0, 0);
    assert_close(mu(e, "ramp", 2.5), 0.75, 1e-15);     /* decreasing: (4 - 2.5) / (4 - 2) */
    assert_close(mu(e, "ramp", 1), 1.0, 0);
    assert_close(mu(e, "gauss", 1.5), exp(-0.5), 1e-15);
    assert_close(mu(e, "bell", 1), 1 / 1.125, 1e-15);  /* 1 / (1 + 0.5^3) */
    assert_close(mu(e, "sig", 1), 0.8807970779778823, 1e-15);
    assert_close(mu(e, "disc", 2), 0.75, 1e-15);       /* between (1, 1) and (3, 0.5) */
    assert_close(mu(e, "disc", -1), 0.0, 0);
    assert_close(mu(e, "disc", 5), 0.5, 0);
    assert_close(mu(e, "s", 0.5), 0.125, 1e-15);       /* 2 (0.5 / 2)^2 */
    assert_close(mu(e, "s", 1.5), 0.875, 1e-15);
    assert_close(mu(e, "z", 0.5), 0.875, 1e-15);
    assert_close(mu(e, "pi", 0.25), 0.125, 1e-15);
    assert_close(mu(e, "pi", 2.75), 0.125, 1e-15);
    assert_close(mu(e, "con", 0), 1.0 / 3.0, 1e-15);   /* (2 - 1) / (4 - 1 - 0) */
    assert_close(mu(e, "con", 3), 1.0, 0);
    assert_close(mu(e, "cos", 0.5), 0.5, 1e-15);       /* (1 + cos(pi / 2)) / 2 */
    assert_close(mu(e, "cos", 1.5), 0.0, 0);
    assert_close(mu(e, "spike", 0.1), exp(-1), 1e-15);
    assert_close(mu(e, "gp", 0.5), 1.0, 0);
    assert_close(mu(e, "gp", -1), exp(-0.5), 1e-15);
    assert_close(mu(e, "gp", 2), exp(-0.5), 1e-15);
    assert_close(mu(e, "sd", 1), tanh(5.0), 1e-15);    /* s(10) - s(-10) = 2 s(10) - 1 = tanh(5) */
    assert_close(mu(e, "sp", 1), 1 / ((1 + exp(-10)) * (1 + exp(-10))), 1e-15);
    assert_close(mu(e, "sp", 3), 1 / ((1 + exp(-30)) * (1 + exp(10))), 1e-15);
    assert_close(mu(e, "c", 123), 0.5, 0);
    assert_true(isnan(mu(e, "tri", NAN)));
    assert_true(isnan(fface_engine_term_membership(e, false, 0, 99, 0)));
    assert_true(isnan(fface_engine_term_membership(e, false, 7, 0, 0)));
    fface_engine_free(e);
}

static void test_tsukamoto_inverses(void **state)
{
    (void)state;
    rules_term ramp = {.kind = TERM_RAMP, .p = {0.2, 0.6}, .height = 1, .ramp_dir = 1};
    assert_close(rules_term_tsukamoto(&ramp, 0.25, 0, 1, NULL, 0), 0.3, 1e-15);
    rules_term sig = {.kind = TERM_SIGMOID, .p = {0.5, 10}, .height = 1};
    double z = rules_term_tsukamoto(&sig, 0.3, 0, 1, NULL, 0);
    assert_close(rules_term_membership(&sig, z, NULL, 0), 0.3, 1e-12);
    assert_close(rules_term_tsukamoto(&sig, 1, -2, 3, NULL, 0), 3, 0);
    assert_close(rules_term_tsukamoto(&sig, 0, -2, 3, NULL, 0), -2, 0);
    rules_term s = {.kind = TERM_SSHAPE, .p = {0, 2}, .height = 1};
    assert_close(rules_term_tsukamoto(&s, 0.125, 0, 2, NULL, 0), 0.5, 1e-12);
    rules_term zs = {.kind = TERM_ZSHAPE, .p = {0, 2}, .height = 1};
    assert_close(rules_term_tsukamoto(&zs, 0.875, 0, 2, NULL, 0), 0.5, 1e-12);
    /* Concave: fuzzylite 6.0 divides by the membership of the degree (kept as is) */
    rules_term c = {.kind = TERM_CONCAVE, .p = {1, 2}, .height = 1};
    assert_close(rules_term_tsukamoto(&c, 0, 0, 1, NULL, 0), (1 - 2) / (1.0 / 3.0) + 4 - 1, 1e-12);
}

static void test_norms_and_hedges(void **state)
{
    (void)state;
    assert_close(rules_norm(TNORM_MINIMUM, 0.3, 0.6), 0.3, 0);
    assert_close(rules_norm(TNORM_MINIMUM, NAN, 0.6), 0.6, 0); /* NaN operands are ignored */
    assert_close(rules_norm(TNORM_ALGEBRAIC_PRODUCT, 0.5, 0.4), 0.2, 1e-15);
    assert_close(rules_norm(TNORM_BOUNDED_DIFFERENCE, 0.7, 0.6), 0.3, 1e-15);
    assert_close(rules_norm(TNORM_BOUNDED_DIFFERENCE, 0.2, 0.6), 0.0, 0);
    assert_close(rules_norm(TNORM_DRASTIC_PRODUCT, 1, 0.3), 0.3, 0);
    assert_close(rules_norm(TNORM_DRASTIC_PRODUCT, 0.9, 0.3), 0.0, 0);
    assert_close(rules_norm(TNORM_EINSTEIN_PRODUCT, 0.5, 0.5), 0.2, 1e-15);    /* 0.25 / (2 - 0.75) */
    assert_close(rules_norm(TNORM_HAMACHER_PRODUCT, 0.5, 0.5), 1.0 / 3, 1e-15); /* 0.25 / 0.75 */
    assert_close(rules_norm(TNORM_HAMACHER_PRODUCT, 0, 0), 0.0, 0);
    assert_close(rules_norm(TNORM_NILPOTENT_MINIMUM, 0.7, 0.6), 0.6, 0);
    assert_close(rules_norm(TNORM_NILPOTENT_MINIMUM, 0.3, 0.6), 0.0, 0);
    assert_close(rules_norm(SNORM_MAXIMUM, 0.3, 0.6), 0.6, 0);
    assert_close(rules_norm(SNORM_ALGEBRAIC_SUM, 0.5, 0.4), 0.7, 1e-15);
    assert_close(rules_norm(SNORM_BOUNDED_SUM, 0.7, 0.6), 1.0, 0);
    assert_close(rules_norm(SNORM_DRASTIC_SUM, 0, 0.3), 0.3, 0);
    assert_close(rules_norm(SNORM_DRASTIC_SUM, 0.2, 0.3), 1.0, 0);
    assert_close(rules_norm(SNORM_EINSTEIN_SUM, 0.5, 0.5), 0.8, 1e-15);
    assert_close(rules_norm(SNORM_HAMACHER_SUM, 0.5, 0.5), 2.0 / 3, 1e-15);
    assert_close(rules_norm(SNORM_HAMACHER_SUM, 1, 1), 1.0, 0);
    assert_close(rules_norm(SNORM_NILPOTENT_MAXIMUM, 0.3, 0.6), 0.6, 0);
    assert_close(rules_norm(SNORM_NILPOTENT_MAXIMUM, 0.7, 0.6), 1.0, 0);
    assert_close(rules_norm(SNORM_NORMALIZED_SUM, 0.2, 0.3), 0.5, 1e-15);
    assert_close(rules_norm(SNORM_NORMALIZED_SUM, 0.7, 0.6), 1.0, 1e-15);
    assert_close(rules_norm(SNORM_UNBOUNDED_SUM, 0.7, 0.6), 1.3, 1e-15);
    assert_true(isnan(rules_norm(NORM_NONE, 0.1, 0.2)));
    assert_close(rules_hedge(HEDGE_NOT, 0.3), 0.7, 1e-15);
    assert_close(rules_hedge(HEDGE_VERY, 0.3), 0.09, 1e-15);
    assert_close(rules_hedge(HEDGE_SOMEWHAT, 0.25), 0.5, 1e-15);
    assert_close(rules_hedge(HEDGE_EXTREMELY, 0.3), 0.18, 1e-15);
    assert_close(rules_hedge(HEDGE_EXTREMELY, 0.8), 0.92, 1e-15);
    assert_close(rules_hedge(HEDGE_SELDOM, 0.32), 0.4, 1e-15);
    assert_close(rules_hedge(HEDGE_SELDOM, 0.82), 0.7, 1e-15);
    assert_close(rules_hedge(HEDGE_ANY, NAN), 1.0, 0);
}

/* ---- defuzzifiers: aggregate y = x / 4 on [0, 4] (one rule at degree 1), resolution 4 --------- */

static const char ramp_fll[] = "InputVariable: a\n  range: 0 1\n  term: one Rectangle 0 1\n"
                               "OutputVariable: o\n  range: 0 4\n  aggregation: Maximum\n  defuzzifier: %s\n"
                               "  term: up Ramp 0 4\n"
                               "RuleBlock: b\n  implication: Minimum\n  rule: if a is one then o is up with %s\n";

static double eval1(const char *defuzzifier, const char *weight, double a)
{
    char text[1024];
    snprintf(text, sizeof text, ramp_fll, defuzzifier, weight);
    fface_engine *e = parse(text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double out = NAN;
    fface_error err;
    assert_int_equal(fface_engine_eval(e, &a, &out, ws, &err), FFACE_OK);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return out;
}

static void test_integral_defuzzifiers_by_hand(void **state)
{
    (void)state;
    /* samples 0.5 1.5 2.5 3.5 with y = x / 4: sum(y x) / sum(y) = 5.25 / 2 */
    assert_close(eval1("Centroid 4", "1.0", 0.5), 2.625, 1e-15);
    /* left 0.125, right 0.875, left 0.5, left 1.125: (1.125 * 3.5 + 0.875 * 2.5) / 2 */
    assert_close(eval1("Bisector 4", "1.0", 0.5), 3.0625, 1e-15);
    /* clipped at 0.5: y = 0.125 0.375 0.5 0.5 */
    assert_close(eval1("MeanOfMaximum 4", "0.5", 0.5), 3.0, 1e-15);
    assert_close(eval1("SmallestOfMaximum 4", "0.5", 0.5), 2.5, 1e-15);
    assert_close(eval1("LargestOfMaximum 4", "0.5", 0.5), 3.5, 1e-15);
    /* the exact centroid of x / 4 on [0, 4]: (64 / 12) / 2 */
    assert_close(eval1("Centroid exact", "1.0", 0.5), 8.0 / 3.0, 1e-14);
    /* no rule fires (a outside the rectangle): the default, NaN */
    assert_true(isnan(eval1("Centroid 4", "1.0", 2)));
}

/* Independent aggregate for the GSL check: max(min(tri(x), 0.5), min(trap(x), 0.8)). */
static double tri014(double x) { return x <= 0 || x >= 4 ? 0 : x <= 1 ? x : (4 - x) / 3; }
static double trap2356(double x) { return x <= 2 || x >= 6 ? 0 : x < 3 ? x - 2 : x <= 5 ? 1 : 6 - x; }
static double agg_min(double x, void *p)
{
    (void)p;
    return fmax(fmin(tri014(x), 0.5), fmin(trap2356(x), 0.8));
}
static double agg_min_x(double x, void *p) { return x * agg_min(x, p); }
static double agg_prod(double x, void *p)
{
    (void)p;
    return fmax(tri014(x) * 0.5, trap2356(x) * 0.8);
}
static double agg_prod_x(double x, void *p) { return x * agg_prod(x, p); }

static double quad(double (*f)(double, void *))
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    /* breakpoints: the vertices and where the pieces cross or clip */
    double pts[] = {0, 0.5, 1, 2, 2.5, 3, 2.4, 2.75, 3.5, 4, 5, 6};
    size_t n = sizeof pts / sizeof pts[0];
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && pts[j] < pts[j - 1]; j--) {
            double t = pts[j];
            pts[j] = pts[j - 1];
            pts[j - 1] = t;
        }
    gsl_function F = {f, NULL};
    double r, abserr;
    assert_int_equal(gsl_integration_qagp(&F, pts, n, 1e-14, 1e-13, 1000, w, &r, &abserr), GSL_SUCCESS);
    gsl_integration_workspace_free(w);
    return r;
}

static double exact_two_rules(const char *implication)
{
    char text[2048];
    snprintf(text, sizeof text,
             "InputVariable: a\n  range: 0 1\n  term: p Rectangle 0 1\n"
             "OutputVariable: o\n  range: 0 6\n  aggregation: Maximum\n  defuzzifier: Centroid exact\n"
             "  term: tri Triangle 0 1 4\n  term: trap Trapezoid 2 3 5 6\n"
             "RuleBlock: b\n  implication: %s\n"
             "  rule: if a is p then o is tri with 0.5\n  rule: if a is p then o is trap with 0.8\n",
             implication);
    fface_engine *e = parse(text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double a = 0.5, out = NAN;
    assert_int_equal(fface_engine_eval(e, &a, &out, ws, NULL), FFACE_OK);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return out;
}

static void test_exact_centroid(void **state)
{
    (void)state;
    /* Triangle 0 1 4 clipped at 0.5: area 1.5, moment 1/24 + 1.5 + 1.125, centroid 16/9 */
    char text[1024];
    snprintf(text, sizeof text,
             "InputVariable: a\n  range: 0 1\n  term: p Rectangle 0 1\n"
             "OutputVariable: o\n  range: 0 4\n  aggregation: Maximum\n  defuzzifier: Centroid exact\n"
             "  term: tri Triangle 0 1 4\n  term: r Rectangle 1 2 0.7\n"
             "RuleBlock: b\n  implication: Minimum\n  rule: if a is p then o is tri with 0.5\n");
    fface_engine *e = parse(text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double a = 0.5, out = NAN;
    assert_int_equal(fface_engine_eval(e, &a, &out, ws, NULL), FFACE_OK);
    assert_close(out, 16.0 / 9.0, 1e-14);
    /* the aggregate itself: the triangle clipped at 0.5 */
    assert_close(fface_engine_output_membership(ws, 0, 0.25), 0.25, 1e-15);
    assert_close(fface_engine_output_membership(ws, 0, 2), 0.5, 1e-15);
    assert_close(fface_engine_output_membership(ws, 0, 3.7), 0.1, 1e-15);
    assert_true(isnan(fface_engine_output_membership(ws, 1, 2)));
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    /* two rules, Maximum of clipped (Minimum) or scaled (AlgebraicProduct) terms, against GSL */
    assert_close(exact_two_rules("Minimum"), quad(agg_min_x) / quad(agg_min), 1e-11);
    assert_close(exact_two_rules("AlgebraicProduct"), quad(agg_prod_x) / quad(agg_prod), 1e-11);
    /* a rectangle (jumps at its ends) of height 0.7 on [1, 2]: centroid 1.5 */
    snprintf(text, sizeof text,
             "InputVariable: a\n  range: 0 1\n  term: p Rectangle 0 1\n"
             "OutputVariable: o\n  range: 0 4\n  aggregation: Maximum\n  defuzzifier: Centroid exact\n"
             "  term: r Rectangle 1 2 0.7\n  term: d Discrete 0 0 3 1 4 0\n"
             "RuleBlock: b\n  implication: AlgebraicProduct\n  rule: if a is p then o is r\n");
    e = parse(text);
    ws = fface_engine_workspace_alloc(e);
    assert_int_equal(fface_engine_eval(e, &a, &out, ws, NULL), FFACE_OK);
    assert_close(out, 1.5, 1e-14);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

/* The midpoint Centroid converges to the exact one as the resolution grows. */
static void test_sampled_centroid_converges(void **state)
{
    (void)state;
    double exact = eval1("Centroid exact", "0.6", 0.5);
    double prev = INFINITY;
    for (int res = 10; res <= 100000; res *= 10) {
        char d[32];
        snprintf(d, sizeof d, "Centroid %d", res);
        double err = fabs(eval1(d, "0.6", 0.5) - exact);
        assert_true(err < prev || err < 1e-12);
        prev = err;
    }
    assert_true(prev < 1e-8);
}

/* ---- inference ---------------------------------------------------------------------------- */

static const char ts_fll[] = "Engine: ts\n"
                             "InputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n"
                             "InputVariable: b\n  range: 0 4\n  lock-range: true\n  term: all Rectangle 0 4\n"
                             "OutputVariable: y\n  range: -10 10\n  aggregation: none\n"
                             "  defuzzifier: WeightedAverage TakagiSugeno\n  default: 7\n  lock-previous: %s\n"
                             "  term: c Constant -1\n  term: lin Linear 2 3 1\n"
                             "OutputVariable: w\n  range: -10 10\n  lock-range: true\n  aggregation: none\n"
                             "  defuzzifier: WeightedSum TakagiSugeno\n  default: nan\n"
                             "  term: c Constant 40\n"
                             "RuleBlock: r\n  conjunction: Minimum\n  activation: %s\n"
                             "  rule: if a is lo and b is all then y is c\n"
                             "  rule: if a is hi and b is all then y is lin and w is c with 0.5\n";

/* Evaluate ts_fll (built with lock-previous and activation) at (a, b) with a fresh engine. */
static fface_engine *ts_engine(const char *lock, const char *activation)
{
    char text[2048];
    snprintf(text, sizeof text, ts_fll, lock, activation);
    return parse(text);
}

static void ts_eval(const fface_engine *e, fface_engine_workspace *ws, double a, double b, double *y, double *w)
{
    double in[2] = {a, b}, out[2];
    assert_int_equal(fface_engine_eval(e, in, out, ws, NULL), FFACE_OK);
    *y = out[0];
    *w = out[1];
}

static void test_takagi_sugeno_and_activation(void **state)
{
    (void)state;
    double y, w;
    fface_engine *e = ts_engine("false", "General");
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    /* a = 0.25: rule 1 at 0.75 (c = -1), rule 2 at 0.5 * 0.25 (lin = 2 a + 3 b + 1, with b clamped
     * to 4 by lock-range: 13.5); y = (0.75 * -1 + 0.125 * 13.5) / 0.875; w = 0.125 * 40 */
    ts_eval(e, ws, 0.25, 9, &y, &w);
    assert_close(y, (0.75 * -1 + 0.125 * 13.5) / 0.875, 1e-15);
    assert_close(w, 5.0, 1e-15);
    assert_close(fface_engine_input_value(ws, 1), 4.0, 0);
    assert_close(fface_engine_rule_activation(ws, 1), 0.125, 1e-15);
    assert_true(fface_engine_rule_fired(ws, 0) && fface_engine_rule_fired(ws, 1));
    assert_false(fface_engine_rule_fired(ws, 5));
    assert_true(isnan(fface_engine_rule_activation(ws, 5)));
    assert_close(fface_engine_output_term_degree(ws, 0, 1), 0.125, 1e-15);
    assert_true(isnan(fface_engine_output_term_degree(ws, 0, 9)));
    assert_true(isnan(fface_engine_output_membership(ws, 0, 0.5))); /* no aggregation */
    assert_true(isnan(fface_engine_input_value(ws, 2)));
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    struct { const char *activation; double y, w; } cases[] = {
        {"Highest 1", -1.0, NAN},               /* only rule 1 (0.75) */
        {"Lowest 1", 2 * 0.25 + 3 + 1, 5.0},    /* only rule 2 (0.125) */
        {"Last 1 0", 2 * 0.25 + 3 + 1, 5.0},    /* the last rule above 0 */
        {"First 1 0", -1.0, NAN},               /* the first rule above 0 */
        {"First 1 0.9", 7.0, NAN},              /* none reaches 0.9: the default */
        {"Threshold < 0.5", 2 * 0.25 + 3 + 1, 5.0},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        e = ts_engine("false", cases[c].activation);
        ws = fface_engine_workspace_alloc(e);
        ts_eval(e, ws, 0.25, 1, &y, &w);
        assert_close(y, cases[c].y, 1e-15);
        assert_true(isnan(cases[c].w) ? isnan(w) : w == cases[c].w);
        fface_engine_workspace_free(ws);
        fface_engine_free(e);
    }
    /* lock-previous: when no rule fires, the last valid value stays, until the workspace resets */
    e = ts_engine("true", "Threshold > 0.8");
    ws = fface_engine_workspace_alloc(e);
    ts_eval(e, ws, 0.1, 1, &y, &w);  /* rule 1 at 0.9 */
    assert_close(y, -1.0, 0);
    ts_eval(e, ws, 0.5, 1, &y, &w);  /* 0.5 and 0.25: none passes */
    assert_close(y, -1.0, 0);
    fface_engine_workspace_reset(ws);
    ts_eval(e, ws, 0.5, 1, &y, &w);
    assert_close(y, 7.0, 0);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

static void test_chained_outputs_and_hedged_conclusions(void **state)
{
    (void)state;
    /* o2 reads o1's aggregate; a conclusion's hedges carry over to the next conclusion */
    fface_engine *e = parse("InputVariable: a\n  range: 0 1\n  term: hi Ramp 0 1\n"
                            "OutputVariable: o1\n  range: 0 10\n  defuzzifier: WeightedSum\n"
                            "  term: k Constant 10\n"
                            "OutputVariable: o2\n  range: 0 10\n  defuzzifier: WeightedSum\n  term: k Constant 1\n"
                            "OutputVariable: o3\n  range: 0 10\n  defuzzifier: WeightedSum\n  term: k Constant 1\n"
                            "RuleBlock: b\n"
                            "  rule: if a is hi then o1 is very k and o3 is k\n"
                            "  rule: if a is hi then o1 is k\n"
                            "  rule: if o1 is k then o2 is k\n");
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double a = 0.5, out[3];
    assert_int_equal(fface_engine_eval(e, &a, out, ws, NULL), FFACE_OK);
    assert_close(out[0], 10 * 0.25 + 10 * 0.5, 1e-15);
    assert_close(out[2], 0.25, 1e-15); /* o3 gets very(0.5), as fuzzylite */
    assert_close(out[1], 0.75, 1e-15); /* o1's degrees summed (no aggregation): 0.25 + 0.5 */
    assert_true(fface_engine_rule_concludes(e, 0, 2));
    assert_false(fface_engine_rule_concludes(e, 1, 2));
    assert_false(fface_engine_rule_concludes(e, 9, 0));
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

static void test_eval_rejects_bad_inputs(void **state)
{
    (void)state;
    fface_engine *e = parse(terms_fll);
    fface_engine *other = parse(terms_fll);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double in = NAN, out;
    fface_error err;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "input 'x' is nan"));
    in = INFINITY;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_EINVAL);
    in = 0;
    assert_int_equal(fface_engine_eval(other, &in, &out, ws, &err), FFACE_EINVAL); /* foreign workspace */
    assert_int_equal(fface_engine_eval(e, NULL, &out, ws, &err), FFACE_EINVAL);
    fface_engine_workspace_free(ws);
    fface_engine_workspace_free(NULL);
    fface_engine_free(e);
    fface_engine_free(other);
}

static void test_accessors(void **state)
{
    (void)state;
    char path[512];
    fface_engine *e = NULL;
    fface_error err;
    assert_int_equal(fface_engine_load(fface_test_src("rules/sfr_fake.fll", path, sizeof path), &e, &err), 0);
    assert_string_equal(fface_engine_name(e), "sfr_fake");
    assert_non_null(strstr(fface_engine_description(e), "SFRfake"));
    assert_int_equal(fface_engine_input_count(e), 7);
    assert_int_equal(fface_engine_output_count(e), 8);
    assert_string_equal(fface_engine_input_name(e, 3), "joy");
    assert_string_equal(fface_engine_output_name(e, 7), "lower_lip");
    assert_null(fface_engine_input_name(e, 7));
    assert_null(fface_engine_output_name(e, 8));
    assert_int_equal(fface_engine_input_index(e, "sadness"), 4);
    assert_int_equal(fface_engine_output_index(e, "nose"), 4);
    assert_int_equal(fface_engine_output_index(e, "sadness"), -1);
    assert_int_equal(fface_engine_input_index(e, NULL), -1);
    double lo, hi;
    assert_int_equal(fface_engine_range(e, true, 2, &lo, &hi), FFACE_OK);
    assert_true(lo == -1 && hi == 1);
    assert_int_equal(fface_engine_range(e, false, 9, &lo, &hi), FFACE_EINVAL);
    assert_int_equal(fface_engine_term_count(e, false, 0), 1);
    assert_int_equal(fface_engine_term_count(e, true, 99), 0);
    assert_string_equal(fface_engine_term_name(e, true, 0, 1), "hidden");
    assert_null(fface_engine_term_name(e, true, 0, 2));
    assert_int_equal(fface_engine_rule_count(e), 7);
    assert_int_equal(fface_engine_block_count(e), 1);
    assert_string_equal(fface_engine_block_name(e, 0), "sfr_fake");
    assert_null(fface_engine_block_name(e, 1));
    assert_int_equal(fface_engine_rule_block(e, 6), 0);
    assert_non_null(strstr(fface_engine_rule_text(e, 3), "if joy is similar then brows is hidden"));
    assert_null(fface_engine_rule_text(e, 7));
    assert_true(fface_engine_rule_line(e, 0) > 100);
    assert_int_equal(fface_engine_rule_line(e, 7), 0);
    fface_engine_free(e);
}

/* ---- no allocation per evaluation --------------------------------------------------------- */

#if !FFACE_TEST_ASAN
#define FFACE_COUNT_ALLOCS 1
#endif

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#endif
#endif
#ifndef RUNNING_ON_VALGRIND
#define RUNNING_ON_VALGRIND 0
#endif

#ifdef FFACE_COUNT_ALLOCS
/* glibc's own allocator entry points; our definitions of malloc/calloc/realloc count calls
 * (valgrind and the sanitizers replace the allocator themselves: the test skips there). */
extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
static size_t alloc_calls;
void *malloc(size_t n)
{
    alloc_calls++;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    alloc_calls++;
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n)
{
    alloc_calls++;
    return __libc_realloc(p, n);
}
#endif

static void test_eval_does_not_allocate(void **state)
{
    (void)state;
#ifndef FFACE_COUNT_ALLOCS
    print_message("skipped: allocation counting is off under AddressSanitizer\n");
    skip();
#else
    if (RUNNING_ON_VALGRIND) {
        print_message("skipped: allocation counting is off under valgrind\n");
        skip();
    }
    char text[2048];
    snprintf(text, sizeof text, ts_fll, "true", "Highest 2");
    fface_engine *e = parse(text);
    fface_engine *x = parse("InputVariable: a\n  range: 0 1\n  term: p Ramp 0 1\n"
                            "OutputVariable: o\n  range: 0 6\n  aggregation: Maximum\n  defuzzifier: Centroid exact\n"
                            "  term: tri Triangle 0 1 4\n  term: trap Trapezoid 2 3 5 6\n"
                            "RuleBlock: b\n  implication: Minimum\n"
                            "  rule: if a is p then o is tri with 0.5\n  rule: if a is p then o is trap\n");
    size_t at_start = alloc_calls;
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e), *wx = fface_engine_workspace_alloc(x);
    assert_true(alloc_calls > at_start); /* the counter sees the library's allocations */
    double in[2] = {0.3, 2}, out[2];
    size_t before = alloc_calls;
    for (int i = 0; i < 1000; i++) {
        in[0] = i / 1000.0;
        assert_int_equal(fface_engine_eval(e, in, out, ws, NULL), FFACE_OK);
        assert_int_equal(fface_engine_eval(x, in, out, wx, NULL), FFACE_OK);
    }
    assert_int_equal(alloc_calls, before);
    fface_engine_workspace_free(ws);
    fface_engine_workspace_free(wx);
    fface_engine_free(e);
    fface_engine_free(x);
#endif
}

/* ---- FLL and FLD I/O ---------------------------------------------------------------------- */

static char *slurp(FILE *fp)
{
    long n = ftell(fp);
    rewind(fp);
    char *s = calloc((size_t)n + 1, 1);
    assert_int_equal(fread(s, 1, (size_t)n, fp), (size_t)n);
    return s;
}

/* Export, re-read: the same outputs on every input, and the export of the export is identical. */
static void test_write_fll_round_trip(void **state)
{
    (void)state;
    const char *files[] = {"rules/sfr_fake.fll", "rules/compose.fll", "tests/oracle/engines/hedges.fll",
                           "tests/oracle/engines/norms.fll"};
    for (size_t f = 0; f < sizeof files / sizeof files[0]; f++) {
        char path[512];
        fface_engine *e = NULL, *back = NULL, *again = NULL;
        assert_int_equal(fface_engine_load(fface_test_src(files[f], path, sizeof path), &e, NULL), FFACE_OK);
        FILE *fp = tmpfile(), *fp2 = tmpfile();
        assert_int_equal(fface_engine_write_fll(e, fp), FFACE_OK);
        char *text = slurp(fp);
        assert_int_equal(fface_engine_parse(text, strlen(text), "export.fll", &back, NULL), FFACE_OK);
        assert_int_equal(fface_engine_write_fll(back, fp2), FFACE_OK);
        char *text2 = slurp(fp2);
        assert_string_equal(text, text2);
        assert_int_equal(fface_engine_parse(text2, strlen(text2), "again.fll", &again, NULL), FFACE_OK);
        fface_engine_workspace *w1 = fface_engine_workspace_alloc(e), *w2 = fface_engine_workspace_alloc(back);
        size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e);
        double in[16], o1[16], o2[16];
        for (int k = 0; k < 200; k++) {
            for (size_t i = 0; i < ni; i++) {
                double lo, hi;
                fface_engine_range(e, false, i, &lo, &hi);
                in[i] = lo + (hi - lo) * fmod(0.618033988749895 * (k * ni + i + 1), 1.0);
            }
            assert_int_equal(fface_engine_eval(e, in, o1, w1, NULL), FFACE_OK);
            assert_int_equal(fface_engine_eval(back, in, o2, w2, NULL), FFACE_OK);
            for (size_t j = 0; j < no; j++)
                assert_true(memcmp(&o1[j], &o2[j], sizeof o1[j]) == 0 || (isnan(o1[j]) && isnan(o2[j])));
        }
        fface_engine_workspace_free(w1);
        fface_engine_workspace_free(w2);
        free(text);
        free(text2);
        fclose(fp);
        fclose(fp2);
        fface_engine_free(e);
        fface_engine_free(back);
        fface_engine_free(again);
    }
    assert_int_equal(fface_engine_write_fll(NULL, stdout), FFACE_EINVAL);
}

static int fld(const char *engine_text, const char *data, int decimals, char **result, fface_error *err)
{
    fface_engine *e = parse(engine_text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    FILE *in = tmpfile(), *out = tmpfile();
    fputs(data, in);
    rewind(in);
    size_t rows = 99;
    int rc = fface_engine_eval_fld(e, in, "data.fld", out, decimals, ws, &rows, err);
    *result = slurp(out);
    fclose(in);
    fclose(out);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return rc ? -rc : (int)rows;
}

static void test_fld(void **state)
{
    (void)state;
    char text[1024], *r;
    snprintf(text, sizeof text, ramp_fll, "Centroid 4", "1.0");
    fface_error err;
    /* header line skipped, comments skipped, blank line kept, fixed decimals as fuzzylite */
    assert_int_equal(fld(text, "a\n# comment\n0.5\n\n0.25\n", 3, &r, &err), 2);
    assert_string_equal(r, "a o\n0.500 2.625\n\n0.250 2.625\n");
    free(r);
    assert_int_equal(fld(text, "0.5\t\n2\n", -1, &r, &err), 2);
    assert_string_equal(r, "a o\n0.5 2.625\n2 nan\n");
    free(r);
    assert_int_equal(fld(text, "0.5\nx\n", -1, &r, &err), -FFACE_EPARSE);
    assert_int_equal(err.line, 2);
    assert_int_equal(err.column, 1);
    assert_non_null(strstr(err.message, "expected a number"));
    free(r);
    assert_int_equal(fld(text, "0.5 0.5\n", -1, &r, &err), -FFACE_EPARSE);
    assert_non_null(strstr(err.message, "expected 1 values (one per input), found 2"));
    free(r);
    assert_int_equal(fld(text, "0.1\nnan\n", -1, &r, &err), -FFACE_EINVAL);
    assert_int_equal(err.line, 2);
    assert_string_equal(err.file, "data.fld");
    free(r);
    assert_int_equal(fface_engine_eval_fld(NULL, stdin, "x", stdout, 3, NULL, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fld(text, "0.1\n-inf\n", -1, &r, &err), -FFACE_EINVAL);
    assert_non_null(strstr(err.message, "value 1 ('a') is not a finite number"));
    free(r);
    /* each missing argument, a line longer than the reader takes, and a write error */
    fface_engine *e = NULL;
    assert_int_equal(fface_engine_parse(text, strlen(text), "t.fll", &e, &err), FFACE_OK);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    assert_int_equal(fface_engine_eval_fld(e, NULL, "x", stdout, 3, ws, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval_fld(e, stdin, "x", NULL, 3, ws, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval_fld(e, stdin, NULL, stdout, 3, NULL, NULL, &err), FFACE_EINVAL);
    assert_string_equal(err.file, "<fld>");
    size_t n = 200000;
    char *longline = malloc(n + 2);
    memset(longline, '1', n);
    longline[n] = '\n';
    longline[n + 1] = '\0';
    FILE *in = fmemopen(longline, n + 1, "r");
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    size_t rows = 9;
    assert_int_equal(fface_engine_eval_fld(e, in, "long.fld", out, 3, ws, &rows, &err), FFACE_EPARSE);
    assert_int_equal(rows, 0);
    assert_int_equal(err.line, 1);
    fclose(in);
    fclose(out);
    free(buf);
    free(longline);
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        in = fmemopen((void *)"0.5\n", 4, "r");
        setvbuf(full, NULL, _IONBF, 0);
        assert_int_equal(fface_engine_eval_fld(e, in, "w.fld", full, 3, ws, NULL, &err), FFACE_EIO);
        assert_string_equal(err.message, "write error");
        fclose(in);
        fclose(full);
    }
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

/* ---- lint --------------------------------------------------------------------------------- */

typedef struct lint_log {
    char text[4096];
    size_t warnings;
} lint_log;

static void collect(void *ctx, const fface_lint_issue *is)
{
    lint_log *l = ctx;
    size_t n = strlen(l->text);
    snprintf(l->text + n, sizeof l->text - n, "%ld:%s:%s\n", is->line,
             is->severity == FFACE_LINT_ERROR ? "E" : "W", is->message);
    l->warnings += is->severity == FFACE_LINT_WARNING;
}

static void test_lint(void **state)
{
    (void)state;
    fface_engine *e = parse("InputVariable: x\n"                                  /* 1 */
                            "  range: 0 10\n"
                            "  term: a Triangle 0 1 2\n"
                            "  term: b Rectangle 5 8\n"
                            "  term: c Rectangle 6 9\n"                         /* 5 */
                            "InputVariable: unused\n  range: 0 1\n  term: t Ramp 0 1\n"
                            "OutputVariable: o\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid\n"
                            "  term: lo Ramp 1 0\n  term: never Ramp 0 1\n"    /* 13, 14 */
                            "OutputVariable: dead\n  range: 0 1\n  defuzzifier: WeightedSum\n"
                            "RuleBlock: b\n  implication: Minimum\n"
                            "  rule: if x is a then o is lo with 1.5\n"        /* 20 */
                            "  rule: if x is b then o is lo\n"
                            "RuleBlock: empty\n  enabled: false\n");
    lint_log log = {"", 0};
    assert_int_equal(fface_engine_lint(e, collect, &log), 1);
    const char *want[] = {"6:W:input 'unused' is read by no rule",
                          "8:W:term 't' of 'unused' is used by no rule",
                          "5:W:term 'c' of 'x' is used by no rule",
                          "1:W:input 'x': no term covers [2, 4.99]",
                          "1:W:input 'x': no term covers [9.01, 10]",
                          "5:W:input 'x': terms 'b' and 'c' are both fully true on [6, 8]",
                          "14:W:term 'never' of 'o' is used by no rule",
                          "15:E:output 'dead' is concluded by no rule: it is always nan",
                          "22:W:RuleBlock 'empty' has no rules",
                          "22:W:RuleBlock 'empty' is disabled",
                          "20:W:rule weight 1.5 is outside [0, 1]"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        if (!strstr(log.text, want[i]))
            fail_msg("missing '%s' in:\n%s", want[i], log.text);
    assert_int_equal(log.warnings, 10);
    fface_engine_free(e);
    /* our rule bases are clean; an empty engine has three errors */
    const char *files[] = {"rules/sfr_fake.fll", "rules/sfr_felt.fll", "rules/compose.fll"};
    for (size_t f = 0; f < 3; f++) {
        char path[512];
        assert_int_equal(fface_engine_load(fface_test_src(files[f], path, sizeof path), &e, NULL), FFACE_OK);
        lint_log clean = {"", 0};
        assert_int_equal(fface_engine_lint(e, collect, &clean), 0);
        assert_string_equal(clean.text, "");
        fface_engine_free(e);
    }
    assert_int_equal(fface_engine_parse("", 0, "empty", &e, NULL), FFACE_OK);
    assert_int_equal(fface_engine_lint(e, NULL, NULL), 3);
    fface_engine_free(e);
}

/* Inputs read only by a Linear term are read; a zero coefficient reads nothing; disabled variables;
 * an input without terms, or with an empty or reversed range, is not sampled for coverage. */
static void test_lint_linear_and_disabled(void **state)
{
    (void)state;
    fface_engine *e = parse("InputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n"                      /* 1 */
                            "InputVariable: b\n  range: 0 1\n"                                              /* 4 */
                            "InputVariable: c\n  range: 1 1\n  term: t Ramp 0 1\n"                        /* 6 */
                            "InputVariable: d\n  enabled: false\n  term: t Ramp 0 1\n"                     /* 9 */
                            "OutputVariable: o\n  range: 0 10\n  defuzzifier: WeightedAverage\n"          /* 12 */
                            "  term: f Linear 0 2 0 0 1\n"
                            "OutputVariable: off\n  enabled: false\n  range: 0 1\n  defuzzifier: WeightedSum\n" /* 16 */
                            "  term: k Constant 1\n"
                            "RuleBlock: r\n  rule: if a is lo then o is f and off is k\n");
    lint_log log = {"", 0};
    fface_engine_lint(e, collect, &log);
    const char *want[] = {"6:W:input 'c' is read by no rule", "9:W:input 'd' is disabled: rules read it as 0",
                          "9:W:input 'd' is read by no rule", "16:W:output 'off' is disabled: it is never computed",
                          "11:W:term 't' of 'd' is used by no rule"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        if (!strstr(log.text, want[i]))
            fail_msg("missing '%s' in:\n%s", want[i], log.text);
    /* b is read by the Linear term's coefficient 2; c's coefficient is 0; ranges not sampled */
    assert_null(strstr(log.text, "input 'b' is read by no rule"));
    assert_null(strstr(log.text, "input 'b': no term covers"));
    assert_null(strstr(log.text, "input 'c': no term covers"));
    fface_engine_free(e);
}

/* rules_tol_bound turns fuzzylite's tolerant x >= v and x <= v into plain comparisons: check
 * them against the tolerant tests themselves on every double within 40 ulps of v, v -+ macheps
 * and the bounds, and on the infinities and NaN, for parameters small, large and extreme. */
static void test_tolerance_bounds(void **state)
{
    (void)state;
    const double vs[] = {0.0, 0.2, -0.2, 1.0, -1.0, 1e-6, -1e-6, 5e-7, 1e-300, 3.0, 1e10, 1e300, -DBL_MAX, DBL_MAX};
    for (size_t k = 0; k < sizeof vs / sizeof *vs; k++) {
        double v = vs[k], ge = rules_tol_bound(v), le = -rules_tol_bound(-v);
        const double centres[] = {v, v - RULES_MACHEPS, v + RULES_MACHEPS, ge, le};
        for (size_t c = 0; c < 5; c++) {
            double x = centres[c];
            for (int i = 0; i < 40; i++)
                x = nextafter(x, -INFINITY);
            for (int i = 0; i < 80; i++, x = nextafter(x, INFINITY)) {
                assert_int_equal(x >= ge, rules_is_ge(x, v));
                assert_int_equal(x <= le, rules_is_le(x, v));
            }
        }
        const double odd[] = {INFINITY, -INFINITY};
        for (size_t i = 0; i < 2; i++) {
            assert_int_equal(odd[i] >= ge, rules_is_ge(odd[i], v));
            assert_int_equal(odd[i] <= le, rules_is_le(odd[i], v));
        }
    }
    /* the bound of 0.2 lies near 0.2 - macheps (by an ulp or so), and the double below it fails */
    assert_true(fabs(rules_tol_bound(0.2) - (0.2 - RULES_MACHEPS)) < 1e-15);
    assert_false(rules_is_ge(nextafter(rules_tol_bound(0.2), 0.0), 0.2));
}

/* One input, one rule whose activation is exactly 0.5 at x = 0.5 (Triangle 0 1 2), under
 * 'activation: Threshold OP 0.5': the comparison at the threshold itself decides (issue #16: a
 * mutant turning <= into < went uncaught). An empty second block must change nothing (clang's
 * UBSan caught NULL + 0 in its evaluation). */
static double threshold_output(const char *op, int empty_block)
{
    char text[1024];
    snprintf(text, sizeof text,
             "Engine: t\nInputVariable: x\n  range: 0 2\n  term: a Triangle 0 1 2\n"
             "OutputVariable: y\n  range: 0 1\n  aggregation: none\n"
             "  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n  term: one Constant 1\n"
             "RuleBlock: b\n  conjunction: Minimum\n  activation: Threshold %s 0.5\n"
             "  rule: if x is a then y is one\n%s",
             op, empty_block ? "RuleBlock: empty\n  enabled: true\n  activation: General\n" : "");
    fface_engine *e = parse(text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double in = 0.5, out = -1;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, NULL), FFACE_OK);
    assert_true(fface_engine_rule_activation(ws, 0) == 0.5);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return out;
}

static void test_threshold_at_the_threshold(void **state)
{
    (void)state;
    const char *fires[] = {"<=", "==", ">="}, *holds[] = {"<", "!=", ">"};
    for (int empty = 0; empty <= 1; empty++)
        for (size_t i = 0; i < 3; i++) {
            assert_true(threshold_output(fires[i], empty) == 1.0);
            assert_true(isnan(threshold_output(holds[i], empty)));
        }
}

/* An engine whose only rule block is empty (so the engine has no rules at all) evaluates to the
 * output's default under every activation method, enabled or not, and so does one whose empty block
 * comes before a block with a rule (issue #16: the evaluation took &rules[first_rule] with no
 * rules, NULL + 0, which clang's UBSan reports and GCC's does not). */
static void test_empty_rule_block(void **state)
{
    (void)state;
    const char *activations[] = {"General", "Highest 1", "Highest 2", "Lowest 1", "First", "Last 2 0.1",
                                 "Threshold >= 0.5", "Threshold < 0.5"};
    for (size_t i = 0; i < sizeof activations / sizeof *activations; i++)
        for (int enabled = 0; enabled <= 1; enabled++)
            for (int ruled = 0; ruled <= 1; ruled++) {
                char text[1024];
                snprintf(text, sizeof text,
                         "Engine: t\nInputVariable: x\n  range: 0 2\n  term: a Triangle 0 1 2\n"
                         "OutputVariable: y\n  range: 0 1\n  default: 0.25\n  aggregation: Maximum\n"
                         "  defuzzifier: Centroid 100\n  term: one Triangle 0 0.5 1\n"
                         "RuleBlock: empty\n  enabled: %s\n  activation: %s\n%s",
                         enabled ? "true" : "false", activations[i],
                         ruled ? "RuleBlock: b\n  implication: Minimum\n  activation: General\n"
                                 "  rule: if x is a then y is one\n"
                               : "");
                fface_engine *e = parse(text);
                assert_int_equal(fface_engine_rule_count(e), (size_t)ruled);
                fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
                assert_non_null(ws);
                double in = 1.5, out = -1;
                assert_int_equal(fface_engine_eval(e, &in, &out, ws, NULL), FFACE_OK);
                if (ruled) {   /* the rule fires at 0.5: the centroid of the clipped, symmetric term */
                    assert_true(fface_engine_rule_activation(ws, 0) == 0.5);
                    assert_close(out, 0.5, 1e-12);
                } else {
                    assert_true(out == 0.25);
                }
                fface_engine_workspace_free(ws);
                fface_engine_free(e);
            }
}

int main(void)
{
    gsl_set_error_handler_off();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_term_class_and_params),
        cmocka_unit_test(test_membership_hand_values),
        cmocka_unit_test(test_tolerance_bounds),
        cmocka_unit_test(test_tsukamoto_inverses),
        cmocka_unit_test(test_norms_and_hedges),
        cmocka_unit_test(test_integral_defuzzifiers_by_hand),
        cmocka_unit_test(test_exact_centroid),
        cmocka_unit_test(test_sampled_centroid_converges),
        cmocka_unit_test(test_takagi_sugeno_and_activation),
        cmocka_unit_test(test_chained_outputs_and_hedged_conclusions),
        cmocka_unit_test(test_eval_rejects_bad_inputs),
        cmocka_unit_test(test_accessors),
        cmocka_unit_test(test_eval_does_not_allocate),
        cmocka_unit_test(test_write_fll_round_trip),
        cmocka_unit_test(test_fld),
        cmocka_unit_test(test_lint),
        cmocka_unit_test(test_lint_linear_and_disabled),
        cmocka_unit_test(test_threshold_at_the_threshold),
        cmocka_unit_test(test_empty_rule_block),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
