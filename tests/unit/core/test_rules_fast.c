/* Unit tests of the rule engine's fast paths against the plain code they replace, bit for bit:
 * Bell's integer powers against libm's pow (also with the x87 precision lowered), Triangle and Trapezoid through tolerance bounds
 * against fuzzylite's tolerant tests, the inline Tsukamoto inverses against rules_term_tsukamoto,
 * and the compiled (flat) rule blocks against the per-rule evaluation on random inputs (degrees,
 * fired flags, aggregates and outputs), on the shipped rule bases, fuzzylite's examples when
 * installed, and engines written to reach every shape of block (padded chains, per-step norms,
 * weights, several conclusions, blocks that stay uncompiled).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <gsl/gsl_rng.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/number.h"
#include "fuzzyface/rules.h"
#include "rules/rules_internal.h"

static fface_engine *parse(const char *text)
{
    fface_engine *e = NULL;
    fface_error err;
    if (fface_engine_parse(text, strlen(text), "test.fll", &e, &err)) {
        char buf[1200];
        fail_msg("%s", fface_error_format(&err, buf, sizeof buf));
    }
    return e;
}

/* The same double, NaN matching NaN (the fast paths must keep NaN where the plain code has it). */
static void assert_same(double fast, double plain, const char *what, double at)
{
    if (isnan(fast) && isnan(plain))
        return;
    if (memcmp(&fast, &plain, sizeof fast) != 0)
        fail_msg("%s at %.17g: fast %.17g, plain %.17g", what, at, fast, plain);
}

/* ---- Bell's powers --------------------------------------------------------------------- */

/* rules_pow_int against pow on 1,280,000 arguments spread over [2^-20, 2^20] (inside and outside
 * the long double range), every exponent of [1, 64], plus exact and special arguments. */
static void test_pow_int_is_pow(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 5);
    for (int n = 1; n <= 64; n++) {
        for (int i = 0; i < 20000; i++) {
            double u = exp2(-20.0 + 40.0 * gsl_rng_uniform(r));
            assert_same(rules_pow_int(u, n), pow(u, (double)n), "pow", u);
        }
        const double odd[] = {0.0, 1.0, 2.0, 0.5, 3.0, 0.1, 0x1p-14, 0x1p14, 0x1.0000000000001p-14, 1e-300, 1e300};
        for (size_t i = 0; i < sizeof odd / sizeof *odd; i++)
            assert_same(rules_pow_int(odd[i], n), pow(odd[i], (double)n), "pow", odd[i]);
    }
    gsl_rng_free(r);
}

#if defined(__GLIBC__) && (defined(__x86_64__) || defined(__i386__))
#include <fpu_control.h>
/* With the x87 precision lowered to 53 bits, long double products round like double ones: the
 * certificate would be wrong, and rules_pow_int must see it and leave every case to pow. */
static void test_pow_int_low_precision(void **state)
{
    (void)state;
    fpu_control_t saved, low;
    _FPU_GETCW(saved);
    low = (fpu_control_t)((saved & ~_FPU_EXTENDED) | _FPU_DOUBLE);
    _FPU_SETCW(low);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 6);
    size_t bad = 0;
    for (int i = 0; i < 200000; i++) {
        double u = exp2(-10.0 + 20.0 * gsl_rng_uniform(r)), a = rules_pow_int(u, 6), b = pow(u, 6.0);
        bad += memcmp(&a, &b, sizeof a) != 0;
    }
    _FPU_SETCW(saved);
    gsl_rng_free(r);
    assert_int_equal(bad, 0);
}
#else
static void test_pow_int_low_precision(void **state)
{
    (void)state;
    skip();
}
#endif

/* A Bell term whose exponent is an integer takes the certified power, one whose exponent is not
 * keeps pow; both give fuzzylite's formula 1 / (1 + |(x - c) / w|^(2 s)). */
static void test_bell_uses_integer_power(void **state)
{
    (void)state;
    fface_engine *e = parse("InputVariable: x\n  range: -10 10\n"
                            "  term: a Bell 0 5 3\n  term: b Bell 1 2 1.25\n  term: c Bell 0 1 40\n");
    const rules_term *t = e->inputs[0].terms;
    assert_int_equal(t[0].pow_n, 6);
    assert_int_equal(t[1].pow_n, 0); /* 2.5 */
    assert_int_equal(t[2].pow_n, 0); /* 80 > 64 */
    for (double x = -10; x <= 10; x += 0.01)
        for (int k = 0; k < 3; k++) {
            const double *p = t[k].p;
            double plain = 1.0 * (1.0 / (1.0 + pow(fabs((x - p[0]) / p[1]), 2.0 * p[2])));
            assert_same(rules_bell(&t[k], x), plain, "bell", x);
        }
    fface_engine_free(e);
}

/* ---- Triangle and Trapezoid ------------------------------------------------------------ */

/* Every double within 30 ulps of each parameter, of each parameter -+ macheps and of the
 * tolerance bounds, and a sweep of the range: the bounded forms take fuzzylite's branches. */
static void check_finite_forms(const rules_term *t)
{
    size_t np = t->kind == TERM_TRIANGLE ? 3 : 4;
    for (size_t i = 0; i < np; i++) {
        if (!isfinite(t->p[i]))
            continue;
        const double centres[] = {t->p[i], t->p[i] - RULES_MACHEPS, t->p[i] + RULES_MACHEPS, t->tol_ge[i], t->tol_le[i]};
        for (size_t c = 0; c < 5; c++) {
            double x = centres[c];
            for (int k = 0; k < 30; k++)
                x = nextafter(x, -INFINITY);
            for (int k = 0; k < 60; k++, x = nextafter(x, INFINITY)) {
                if (t->kind == TERM_TRIANGLE)
                    assert_same(rules_triangle_finite(t, x), rules_triangle(t, x), t->name, x);
                else
                    assert_same(rules_trapezoid_finite(t, x), rules_trapezoid(t, x), t->name, x);
            }
        }
    }
    for (double x = -12; x <= 12; x += 1.0 / 64) {
        if (t->kind == TERM_TRIANGLE)
            assert_same(rules_triangle_finite(t, x), rules_triangle(t, x), t->name, x);
        else
            assert_same(rules_trapezoid_finite(t, x), rules_trapezoid(t, x), t->name, x);
    }
    const double far[] = {-DBL_MAX, DBL_MAX, -1e300, 1e300};
    for (size_t k = 0; k < 4; k++) {
        if (t->kind == TERM_TRIANGLE)
            assert_same(rules_triangle_finite(t, far[k]), rules_triangle(t, far[k]), t->name, far[k]);
        else
            assert_same(rules_trapezoid_finite(t, far[k]), rules_trapezoid(t, far[k]), t->name, far[k]);
    }
}

static void test_triangle_trapezoid_bounds(void **state)
{
    (void)state;
    fface_engine *e = parse("InputVariable: x\n  range: -10 10\n"
                            "  term: t1 Triangle -1 0.2 3\n"
                            "  term: t2 Triangle 0.2 0.2 0.2000005\n"
                            "  term: t3 Triangle -inf 0 1 0.5\n"
                            "  term: t4 Triangle -1 0 inf\n"
                            "  term: t5 Triangle 1 1 1\n"
                            "  term: z1 Trapezoid -1 0 0.1 2 0.8\n"
                            "  term: z2 Trapezoid -inf -inf 1 3\n"
                            "  term: z3 Trapezoid 0 1 inf inf\n"
                            "  term: z4 Trapezoid 0.3 0.3 0.3 0.3\n"
                            "  term: z5 Trapezoid 0 0.0000004 0.0000008 5\n");
    for (size_t k = 0; k < e->inputs[0].nterms; k++)
        check_finite_forms(&e->inputs[0].terms[k]);
    fface_engine_free(e);
}

/* ---- Tsukamoto's inverses -------------------------------------------------------------- */

static void test_tsukamoto_inline(void **state)
{
    (void)state;
    fface_engine *e = parse("OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage Tsukamoto\n"
                            "  term: s1 SShape 0 0.25\n  term: s2 SShape 0.7 1 0.9\n"
                            "  term: z1 ZShape 0.3 0.6\n  term: z2 ZShape -1 2 0.5\n"
                            "  term: c1 Concave 0.5 0.4\n  term: c2 Concave 0.24 0.25\n"
                            "  term: c3 Concave 0.9 1 0.7\n  term: c4 Concave 0.6 0.6\n"
                            "  term: g1 Sigmoid 0.5 -30\n  term: g2 Sigmoid 0.13 30\n  term: g3 Sigmoid 0.2 0\n"
                            "  term: r1 Ramp 0.6 0.4\n  term: r2 Ramp 0 0.25 0.5\n");
    const rules_var *v = &e->outputs[0];
    double ws[4000];
    size_t n = 0;
    for (int i = 0; i <= 2000; i++)
        ws[n++] = -0.25 + 1.5 * i / 2000.0;
    const double centres[] = {0.0, 1.0, RULES_MACHEPS, -RULES_MACHEPS, 1.0 - RULES_MACHEPS, 1.0 + RULES_MACHEPS, 0.5};
    for (size_t c = 0; c < sizeof centres / sizeof *centres; c++) {
        double w = centres[c];
        for (int k = 0; k < 40; k++)
            w = nextafter(w, -INFINITY);
        for (int k = 0; k < 80; k++, w = nextafter(w, INFINITY))
            ws[n++] = w;
    }
    ws[n++] = NAN;
    ws[n++] = INFINITY;
    ws[n++] = -INFINITY;
    ws[n++] = 7.0;
    for (size_t t = 0; t < v->nterms; t++)
        for (size_t i = 0; i < n; i++)
            assert_same(rules_tsukamoto_fast(&v->terms[t], ws[i], v->min, v->max, NULL, 0),
                        rules_term_tsukamoto(&v->terms[t], ws[i], v->min, v->max, NULL, 0), v->terms[t].name, ws[i]);
    fface_engine_free(e);
}

/* ---- compiled blocks against the per-rule evaluation ------------------------------------ */

/* Evaluate e twice per input row, once as compiled and once with every block's flat program
 * switched off (the per-rule code, which the oracle test checks against fuzzylite), on random
 * rows in (and a little beyond) the input ranges: everything the workspace reports must match. */
static void compare_flat(const char *name, const char *text, gsl_rng *r, size_t rows)
{
    fface_engine *e = parse(text), *plain = parse(text);
    for (size_t b = 0; b < plain->nblocks; b++)
        plain->blocks[b].flat.ok = false;
    fface_engine_workspace *wf = fface_engine_workspace_alloc(e), *wp = fface_engine_workspace_alloc(plain);
    size_t ni = e->ninputs, no = e->noutputs;
    double *in = calloc(ni + 1, sizeof *in), *of = calloc(no + 1, sizeof *of), *op = calloc(no + 1, sizeof *op);
    assert_true(wf && wp && in && of && op);
    for (size_t k = 0; k < rows; k++) {
        for (size_t i = 0; i < ni; i++) {
            double lo = e->inputs[i].min, hi = e->inputs[i].max;
            if (!isfinite(lo) || !isfinite(hi) || !(lo < hi)) {
                lo = -10;
                hi = 10;
            }
            double span = hi - lo;
            in[i] = lo - 0.05 * span + 1.1 * span * gsl_rng_uniform(r);
        }
        assert_int_equal(fface_engine_eval(e, in, of, wf, NULL), FFACE_OK);
        assert_int_equal(fface_engine_eval(plain, in, op, wp, NULL), FFACE_OK);
        for (size_t j = 0; j < no; j++) {
            assert_same(of[j], op[j], name, in[0]);
            for (size_t t = 0; t < e->outputs[j].nterms; t++)
                assert_same(fface_engine_output_term_degree(wf, j, t), fface_engine_output_term_degree(wp, j, t),
                            name, in[0]);
        }
        for (size_t ru = 0; ru < e->nrules; ru++) {
            assert_same(fface_engine_rule_activation(wf, ru), fface_engine_rule_activation(wp, ru), name, in[0]);
            assert_int_equal(fface_engine_rule_fired(wf, ru), fface_engine_rule_fired(wp, ru));
        }
    }
    free(in);
    free(of);
    free(op);
    fface_engine_workspace_free(wf);
    fface_engine_workspace_free(wp);
    fface_engine_free(plain);
    fface_engine_free(e);
}

/* The text of a file, or NULL when it cannot be read. */
static char *slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    char *buf = malloc(1 << 20);
    size_t n = buf ? fread(buf, 1, (1 << 20) - 1, fp) : 0;
    fclose(fp);
    if (buf)
        buf[n] = '\0';
    return buf;
}

/* Blocks of every shape the compiler distinguishes: widths 1 to 4, chains shorter than the
 * block's width padded (Minimum, Maximum), mixed and/or steps (per-step norms), a product of
 * varying widths, weights, several conclusions per rule, General / First / Last / Highest /
 * Lowest / Threshold, and blocks left to the per-rule code (hedges, an output read, a disabled
 * input). */
static const char shapes_fll[] =
    "InputVariable: a\n  range: 0 1\n  term: lo Triangle 0 0 0.6\n  term: mid Triangle 0.2 0.5 0.8\n"
    "  term: hi Ramp 0.4 1\nInputVariable: b\n  range: 0 1\n  term: lo Trapezoid -1 0 0.3 0.7\n"
    "  term: hi Gaussian 0.8 0.2\nInputVariable: c\n  range: -1 1\n  term: neg Rectangle -1 0\n"
    "  term: pos Bell 0.5 0.4 2\nInputVariable: d\n  enabled: false\n  range: 0 1\n  term: some Ramp 0 1\n"
    "OutputVariable: y\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: 0.5\n"
    "  term: low Triangle 0 0.2 0.5\n  term: high Triangle 0.4 0.8 1\n"
    "OutputVariable: z\n  range: 0 10\n  defuzzifier: WeightedAverage\n  term: k1 Constant 1\n"
    "  term: k2 Constant 7\n  term: k3 Constant 3\n"
    "OutputVariable: w\n  range: 0 10\n  lock-range: true\n  defuzzifier: WeightedSum\n  default: 0\n"
    "  term: k Constant 4\n  term: m Constant -2\n"
    "RuleBlock: padded_min\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n"
    "  activation: General\n"
    "  rule: if a is lo then y is low and z is k1\n"
    "  rule: if a is mid and b is lo then y is high\n"
    "  rule: if a is hi and b is hi and c is pos then y is high and z is k2 with 0.5\n"
    "RuleBlock: padded_max\n  disjunction: Maximum\n  implication: AlgebraicProduct\n  activation: Highest 2\n"
    "  rule: if a is lo or b is hi or c is neg or a is mid then y is low\n"
    "  rule: if c is pos then y is high\n"
    "  rule: if b is lo or a is hi then z is k3\n"
    "RuleBlock: mixed_steps\n  conjunction: AlgebraicProduct\n  disjunction: AlgebraicSum\n"
    "  implication: Minimum\n  activation: First 2 0.1\n"
    "  rule: if a is lo and b is lo or c is pos then z is k1\n"
    "  rule: if a is mid or b is hi then z is k2 and w is k\n"
    "  rule: if b is hi then w is m\n"
    "RuleBlock: product_widths\n  conjunction: AlgebraicProduct\n  implication: Minimum\n  activation: Last 1 0.05\n"
    "  rule: if a is hi and b is hi then w is k\n"
    "  rule: if c is neg then w is m with 0.25\n"
    "  rule: if a is mid and b is lo and c is pos then w is k\n"
    "RuleBlock: lowest\n  conjunction: Minimum\n  activation: Lowest 1\n"
    "  rule: if a is lo and c is neg then z is k3\n  rule: if b is hi then z is k1\n"
    "RuleBlock: threshold\n  conjunction: Minimum\n  activation: Threshold >= 0.3\n"
    "  rule: if a is mid and b is lo then w is k\n  rule: if c is pos then w is m\n"
    "RuleBlock: hedged\n  conjunction: Minimum\n  activation: General\n"
    "  rule: if a is very lo then w is k\n  rule: if a is not hi then z is k2\n"
    "RuleBlock: reads_output\n  conjunction: Minimum\n  activation: General\n"
    "  rule: if z is k1 and a is mid then w is m\n"
    "RuleBlock: disabled_input\n  activation: General\n  rule: if d is some then w is k\n";

static void test_flat_blocks_match(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 11);
    fface_engine *e = parse(shapes_fll);
    /* the shapes above do reach the compiled forms they are meant to */
    const char *flat[] = {"padded_min", "padded_max", "mixed_steps", "product_widths", "lowest", "threshold"};
    for (size_t b = 0; b < e->nblocks; b++) {
        bool want = false;
        for (size_t k = 0; k < 6; k++)
            want = want || strcmp(e->blocks[b].name, flat[k]) == 0;
        assert_int_equal(e->blocks[b].flat.ok, want);
    }
    assert_int_equal(e->blocks[0].flat.width, 3);
    assert_int_equal(e->blocks[1].flat.width, 4);
    assert_int_equal(e->blocks[2].flat.width, 0);
    assert_int_equal(e->blocks[2].flat.op, NORM_NONE);
    assert_int_equal(e->blocks[3].flat.width, 0);
    assert_false(e->blocks[3].flat.unit_weights);
    fface_engine_free(e);
    compare_flat("shapes", shapes_fll, r, 3000);

    const char *files[] = {"rules/sfr_fake.fll", "rules/sfr_felt.fll", "rules/compose.fll",
                           "tests/oracle/engines/hedges.fll", "tests/oracle/engines/norms.fll"};
    for (size_t f = 0; f < sizeof files / sizeof *files; f++) {
        char path[512];
        char *text = slurp(fface_test_src(files[f], path, sizeof path));
        assert_non_null(text);
        compare_flat(files[f], text, r, 2000);
        free(text);
    }
    const char *examples[] = {"mamdani/SimpleDimmer.fll", "mamdani/Laundry.fll", "mamdani/AllTerms.fll",
                              "mamdani/octave/mamdani_tip_calculator.fll", "takagi-sugeno/octave/heart_disease_risk.fll",
                              "tsukamoto/tsukamoto.fll", "mamdani/SimpleDimmerChained.fll"};
    for (size_t f = 0; f < sizeof examples / sizeof *examples; f++) {
        char path[512];
        snprintf(path, sizeof path, "/usr/share/doc/fuzzylite/examples/%s", examples[f]);
        char *text = slurp(path);
        if (!text) {
            printf("# %s: not installed, not compared\n", path);
            continue;
        }
        compare_flat(examples[f], text, r, 500);
        free(text);
    }
    gsl_rng_free(r);
}

/* FLD rows are written in batches, with a magnitude repeated within a row copied from its first
 * text: the file is what formatting each number of each row on its own gives, past several
 * batches, with repeated and negated values, blank lines and comments kept, and the rows before a
 * bad one written. */
static void test_fld_batches_and_repeats(void **state)
{
    (void)state;
    fface_engine *e = parse("Engine: t\nInputVariable: a\n  range: -1 1\n  term: lo Ramp 1 -1\n  term: hi Ramp -1 1\n"
                            "InputVariable: b\n  range: -1 1\n  term: hi Ramp -1 1\n"
                            "InputVariable: c\n  range: -1 1\n  term: hi Ramp -1 1\n"
                            "OutputVariable: y\n  range: -1 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: nan\n"
                            "  term: lo Triangle -1 -0.5 0\n  term: hi Triangle 0 0.5 1\n"
                            "OutputVariable: z\n  range: -1 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: 0.25\n"
                            "  term: hi Triangle 0 0.5 1\n"
                            "RuleBlock: r\n  conjunction: Minimum\n  implication: Minimum\n  activation: General\n  rule: if a is lo then y is lo\n  rule: if b is hi then y is hi\n"
                            "  rule: if c is hi then z is hi\n");
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    assert_non_null(ws);
    char *in_text = NULL, *want = NULL, *got = NULL;
    size_t in_len = 0, want_len = 0, got_len = 0;
    FILE *in = open_memstream(&in_text, &in_len), *expect = open_memstream(&want, &want_len);
    fprintf(expect, "a b c y z\n");
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    char num[64];
    for (int row = 0; row < 6000; row++) {   /* about 450 KB of output: several batches */
        double v[3], out[2];
        v[0] = gsl_rng_uniform(rng) * 2 - 1;
        v[1] = row % 3 == 0 ? -v[0] : row % 3 == 1 ? v[0] : gsl_rng_uniform(rng);   /* repeats, +-, or not */
        v[2] = row % 5 == 0 ? 0.0 : row % 5 == 1 ? -0.0 : v[row % 2];
        for (int k = 0; k < 3; k++)
            fprintf(in, "%s%.17g", k ? " " : "", v[k]);
        fputc('\n', in);
        assert_int_equal(fface_engine_eval(e, v, out, ws, NULL), FFACE_OK);
        double all[5] = {v[0], v[1], v[2], out[0], out[1]};
        for (int k = 0; k < 5; k++) {
            fface_number_format(all[k], 0, num, sizeof num);
            fprintf(expect, "%s%s", k ? " " : "", num);
        }
        fputc('\n', expect);
        if (row % 1000 == 999) {   /* a comment (dropped) and a blank line (kept) */
            fputs("# note\n\n", in);
            fputc('\n', expect);
        }
    }
    fputs("1 2 x\n", in);   /* a bad row at the end: the rows before it are written */
    fclose(in);
    fclose(expect);
    FILE *inf = fmemopen(in_text, in_len, "r"), *out = open_memstream(&got, &got_len);
    size_t rows = 0;
    fface_error err;
    assert_int_equal(fface_engine_eval_fld(e, inf, "t.fld", out, -1, ws, &rows, &err), FFACE_EPARSE);
    fclose(inf);
    fclose(out);
    assert_int_equal(rows, 6000);
    assert_int_equal(err.line, 6000 + 6 * 2 + 1);
    assert_int_equal(got_len, want_len);
    assert_memory_equal(got, want, want_len);
    gsl_rng_free(rng);
    free(in_text);
    free(want);
    free(got);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pow_int_is_pow),
        cmocka_unit_test(test_pow_int_low_precision),
        cmocka_unit_test(test_bell_uses_integer_power),
        cmocka_unit_test(test_triangle_trapezoid_bounds),
        cmocka_unit_test(test_tsukamoto_inline),
        cmocka_unit_test(test_flat_blocks_match),
        cmocka_unit_test(test_fld_batches_and_repeats),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
