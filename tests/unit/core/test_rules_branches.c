/* Unit tests of rule-engine paths the shipped rule bases never take (defuzz.c, activation.c):
 * one output concluded on by blocks of different implications, so that the sampled Centroid folds
 * each term with its own pair of norms (the general fold, not the fast one), checked against the
 * Centroid computed here from the definitions; and the evaluation's argument checks.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/rules.h"

static fface_engine *parse(const char *text)
{
    fface_engine *e = NULL;
    fface_error err;
    if (fface_engine_parse(text, strlen(text), "t.fll", &e, &err))
        fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    return e;
}

static double tri(double x, double a, double b, double c)
{
    if (x < a || x > c)
        return 0;
    if (x == b)
        return 1;
    return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

typedef enum { MIN, PROD, EINSTEIN } tnorm;
typedef enum { MAX, ASUM } snorm;

static double t_of(tnorm t, double a, double b)
{
    return t == MIN ? fmin(a, b) : t == PROD ? a * b : (a * b) / (2.0 - (a + b - a * b));
}

static const char *const tname[] = {"Minimum", "AlgebraicProduct", "EinsteinProduct"};
static const char *const sname[] = {"Maximum", "AlgebraicSum"};

/* x = 0.3: "low" (Ramp 1 0) fires 0.7 in block a, "high" (Ramp 0 1) 0.3 in block b. */
static void check_mixed(snorm s, tnorm ta, tnorm tb)
{
    char text[1200];
    snprintf(text, sizeof text,
             "InputVariable: x\n  range: 0 1\n  term: low Ramp 1 0\n  term: high Ramp 0 1\n"
             "OutputVariable: o\n  range: 0 1\n  aggregation: %s\n  defuzzifier: Centroid 100\n"
             "  term: lo Triangle 0 0.25 0.5\n  term: hi Triangle 0.5 0.75 1\n"
             "RuleBlock: a\n  implication: %s\n  rule: if x is low then o is lo\n"
             "RuleBlock: b\n  implication: %s\n  rule: if x is high then o is hi\n",
             sname[s], tname[ta], tname[tb]);
    fface_engine *e = parse(text);
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    double in = 0.3, out = NAN;
    fface_error err;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_OK);
    double area = 0, xc = 0;
    for (int i = 0; i < 100; i++) {
        double x = (i + 0.5) * 0.01;
        double m1 = t_of(ta, tri(x, 0, 0.25, 0.5), 0.7), m2 = t_of(tb, tri(x, 0.5, 0.75, 1), 0.3);
        double y = s == MAX ? fmax(m1, m2) : m1 + m2 - m1 * m2;
        xc += y * x;
        area += y;
    }
    if (fabs(out - xc / area) > 1e-12)
        fail_msg("%s with %s and %s: %.17g, expected %.17g", sname[s], tname[ta], tname[tb], out, xc / area);
    /* the aggregate is what the terms say, at a point of each term */
    double m_lo = fface_engine_output_membership(ws, 0, 0.2), m_hi = fface_engine_output_membership(ws, 0, 0.8);
    assert_close(m_lo, t_of(ta, 0.8, 0.7), 1e-15);
    assert_close(m_hi, t_of(tb, 0.8, 0.3), 1e-15);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

static void test_mixed_implications(void **state)
{
    (void)state;
    check_mixed(MAX, MIN, EINSTEIN);
    check_mixed(MAX, PROD, EINSTEIN);
    check_mixed(ASUM, MIN, EINSTEIN);
    check_mixed(MAX, EINSTEIN, MIN);
    check_mixed(MAX, MIN, PROD);    /* both fast pairs, of two kinds */
    check_mixed(ASUM, EINSTEIN, PROD);
}

static void test_eval_refusals(void **state)
{
    (void)state;
    fface_engine *e = parse("InputVariable: x\n  range: 0 1\n  term: low Ramp 1 0\n"
                            "OutputVariable: o\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n"
                            "  term: lo Triangle 0 0.25 0.5\n"
                            "RuleBlock: a\n  implication: Minimum\n  rule: if x is low then o is lo\n");
    fface_engine *other = parse("InputVariable: x\n  range: 0 1\n");
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e), *wo = fface_engine_workspace_alloc(other);
    double in = 0.3, out = 0;
    fface_error err;
    assert_int_equal(fface_engine_eval(NULL, &in, &out, ws, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval(e, NULL, &out, ws, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval(e, &in, NULL, ws, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval(e, &in, &out, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_engine_eval(e, &in, &out, wo, &err), FFACE_EINVAL);   /* another engine's workspace */
    /* inputs must be finite */
    in = NAN;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "input 'x' is nan: expected a finite number");
    in = -INFINITY;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "input 'x' is -inf: expected a finite number");
    /* the term degree of a term or an output that is not there */
    in = 0.3;
    assert_int_equal(fface_engine_eval(e, &in, &out, ws, &err), FFACE_OK);
    assert_close(fface_engine_output_term_degree(ws, 0, 0), 0.7, 1e-15);
    assert_true(isnan(fface_engine_output_term_degree(ws, 0, 1)));
    assert_true(isnan(fface_engine_output_term_degree(ws, 1, 0)));
    assert_true(isnan(fface_engine_output_membership(ws, 1, 0.5)));
    fface_engine_workspace_free(ws);
    fface_engine_workspace_free(wo);
    fface_engine_free(e);
    fface_engine_free(other);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mixed_implications),
        cmocka_unit_test(test_eval_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
