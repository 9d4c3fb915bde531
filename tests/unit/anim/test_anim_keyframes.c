/* Unit tests of the keyframe tracks (keyframes.c): Kochanek-Bartels tangents and Hermite segments
 * against values computed by hand, the hold / end / jump rules, the cursor, the errors, and the
 * expressivity maps with their documented formulas.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>

#include "fuzzyface/anim/keyframes.h"

static fface_keytrack *track_of(const double *t, const double *v, size_t n, fface_tcb tcb)
{
    fface_keytrack *tr = fface_keytrack_alloc(1);
    assert_non_null(tr);
    for (size_t i = 0; i < n; i++) {
        fface_key k = {.t = t[i], .tcb = tcb, .owner = -1, .role = FFACE_KEY_TARGET};
        assert_int_equal(fface_keytrack_add(tr, &k, &v[i]), FFACE_OK);
    }
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    return tr;
}

static double at(const fface_keytrack *tr, double t)
{
    double v;
    assert_int_equal(fface_keytrack_eval(tr, t, NULL, &v), FFACE_OK);
    return v;
}

static void test_hermite(void **state)
{
    (void)state;
    /* h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8 at s = 1/2: 0.5 + 0.1875 + 1.5 - 0.0625. */
    assert_close(fface_hermite(1, 1.5, 3, 0.5, 0.5), 2.125, 1e-15);
    assert_close(fface_hermite(1, 1.5, 3, 0.5, 0), 1, 0);
    assert_close(fface_hermite(1, 1.5, 3, 0.5, 1), 3, 0);
    /* s = 1/4: h00 = 27/32, h10 = 9/64, h01 = 5/32, h11 = -3/64. */
    assert_close(fface_hermite(2, 4, -1, 8, 0.25), 2 * 27.0 / 32 + 4 * 9.0 / 64 - 5.0 / 32 - 8 * 3.0 / 64, 1e-15);
}

static void test_kb_tangents(void **state)
{
    (void)state;
    double ts, td;
    fface_tcb zero = {0, 0, 0};
    /* Catmull-Rom on equal spacing: both tangents (next - prev) / 2. */
    fface_kb_tangents(&zero, 1, 2, 7, 1, 1, &ts, &td);
    assert_close(ts, 3, 1e-15);
    assert_close(td, 3, 1e-15);
    /* Unequal spacing, prev 1 s before, next 2 s after, chords 2 and 1: raw 1.5, scaled 2*2/3 and 2*1/3. */
    fface_kb_tangents(&zero, 0, 2, 3, 1, 2, &ts, &td);
    assert_close(ts, 2, 1e-15);
    assert_close(td, 1, 1e-15);
    /* Tension 0.5 halves; continuity -1 gives the chord after (ts) and before (td); bias +1 the chord before. */
    fface_tcb tense = {0.5, 0, 0}, sharp = {0, -1, 0}, biased = {0, 0, 1}, c1 = {0, 1, 0};
    fface_kb_tangents(&tense, 1, 2, 7, 1, 1, &ts, &td);
    assert_close(ts, 1.5, 1e-15);
    assert_close(td, 1.5, 1e-15);
    fface_kb_tangents(&sharp, 1, 2, 7, 1, 1, &ts, &td);
    assert_close(ts, 5, 1e-15);
    assert_close(td, 1, 1e-15);
    fface_kb_tangents(&c1, 1, 2, 7, 1, 1, &ts, &td);
    assert_close(ts, 1, 1e-15);
    assert_close(td, 5, 1e-15);
    fface_kb_tangents(&biased, 1, 2, 7, 1, 1, &ts, &td);
    assert_close(ts, 1, 1e-15);
    assert_close(td, 1, 1e-15);
}

static void test_track_by_hand(void **state)
{
    (void)state;
    const double t[] = {0, 1, 2, 3}, v[] = {0, 1, 3, 2};
    fface_keytrack *tr = track_of(t, v, 4, (fface_tcb){0, 0, 0});
    /* Key 1: (3 - 0) / 2 = 1.5; key 2: (2 - 1) / 2 = 0.5; the ends have zero tangents. */
    assert_close(at(tr, 1.5), 2.125, 1e-14);
    assert_close(at(tr, 0.5), 0.5 - 0.125 * 1.5, 1e-14);
    assert_close(at(tr, 2.5), 0.5 * 3 + 0.125 * 0.5 + 0.5 * 2, 1e-14);
    assert_close(at(tr, 1), 1, 0);
    assert_close(at(tr, -4), 0, 0);
    assert_close(at(tr, 9), 2, 0);
    fface_keytrack_free(tr);
    tr = track_of(t, v, 4, (fface_tcb){0.5, 0, 0});
    assert_close(at(tr, 1.5), 0.5 + 0.125 * 0.75 + 1.5 - 0.125 * 0.25, 1e-14);
    fface_keytrack_free(tr);
    tr = track_of(t, v, 4, (fface_tcb){0, -1, 0});   /* continuity -1: a straight segment */
    assert_close(at(tr, 1.5), 2, 1e-14);
    assert_close(at(tr, 1.25), 1.5, 1e-14);
    fface_keytrack_free(tr);
}

static void test_holds_and_jumps(void **state)
{
    (void)state;
    const double t[] = {0, 1, 2, 3}, v[] = {0, 5, 5, 0};
    fface_keytrack *tr = track_of(t, v, 4, (fface_tcb){0, 0, 0});
    for (double x = 1; x <= 2; x += 0.125)
        assert_close(at(tr, x), 5, 0);   /* the sustain does not bulge */
    assert_close(at(tr, 0.5), 2.5, 1e-15);
    fface_keytrack_free(tr);
    const double tj[] = {0, 1, 1, 2}, vj[] = {0, 4, -4, 0};
    tr = track_of(tj, vj, 4, (fface_tcb){0, 0, 0});
    assert_close(at(tr, 0.999999), 4, 1e-9);
    assert_close(at(tr, 1), -4, 0);
    assert_close(at(tr, 1.5), -2, 1e-15);
    fface_keytrack_free(tr);
}

static void test_multichannel_cursor(void **state)
{
    (void)state;
    fface_keytrack *tr = fface_keytrack_alloc(3);
    for (int i = 0; i < 40; i++) {
        fface_key k = {.t = 0.25 * i + (i % 3) * 0.05, .owner = i, .role = FFACE_KEY_TARGET};
        double v[3] = {sin(i), cos(3.0 * i), i % 5};
        assert_int_equal(fface_keytrack_add(tr, &k, v), FFACE_OK);
    }
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    size_t cursor = 0;
    for (double x = -0.5; x < 11; x += 0.01) {
        double a[3], b[3];
        assert_int_equal(fface_keytrack_eval(tr, x, &cursor, a), FFACE_OK);
        assert_int_equal(fface_keytrack_eval(tr, x, NULL, b), FFACE_OK);
        for (int c = 0; c < 3; c++)
            assert_close(a[c], b[c], 0);
    }
    cursor = 30;   /* a cursor past t still finds the right segment */
    double a[3];
    assert_int_equal(fface_keytrack_eval(tr, 0.3, &cursor, a), FFACE_OK);
    assert_true(cursor <= 1);
    fface_keytrack_free(tr);
}

static void test_edit_and_errors(void **state)
{
    (void)state;
    assert_string_equal(fface_key_role_name(FFACE_KEY_REST), "rest");
    assert_string_equal(fface_key_role_name(FFACE_KEY_TARGET), "target");
    assert_string_equal(fface_key_role_name(FFACE_KEY_SETTLE), "settle");
    assert_string_equal(fface_key_role_name(3), "?");
    assert_string_equal(fface_key_role_name(-1), "?");
    assert_null(fface_keytrack_alloc(0));
    assert_null(fface_keytrack_alloc(5000));
    fface_keytrack_free(NULL);
    fface_keytrack *tr = fface_keytrack_alloc(1);
    double v = 1, out = -1, nan = NAN;
    assert_int_equal(fface_keytrack_eval(tr, 0, NULL, &out), FFACE_EINVAL);   /* not prepared */
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    assert_int_equal(fface_keytrack_eval(tr, 0, NULL, &out), FFACE_OK);
    assert_close(out, 0, 0);   /* empty: zeros */
    fface_key k = {.t = 2, .tcb = {5, -7, 0}};
    assert_int_equal(fface_keytrack_add(tr, &k, &v), FFACE_OK);
    assert_close(tr->key[0].tcb.tension, 1, 0);       /* clamped */
    assert_close(tr->key[0].tcb.continuity, -1, 0);
    assert_int_equal(tr->prepared, 0);
    k.t = 1;
    assert_int_equal(fface_keytrack_add(tr, &k, &v), FFACE_EINVAL);   /* earlier than the last */
    k.t = NAN;
    assert_int_equal(fface_keytrack_add(tr, &k, &v), FFACE_EINVAL);
    k.t = 3;
    assert_int_equal(fface_keytrack_add(tr, &k, &nan), FFACE_EINVAL);
    assert_int_equal(tr->n, 1);
    v = 7;
    assert_int_equal(fface_keytrack_add(tr, &k, &v), FFACE_OK);
    fface_keytrack_values(tr, 1)[0] = 9;
    assert_null(fface_keytrack_values(tr, 2));
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    assert_close(at(tr, 3), 9, 0);
    assert_int_equal(fface_keytrack_eval(tr, INFINITY, NULL, &out), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_remove(tr, 0), FFACE_OK);
    assert_int_equal(fface_keytrack_remove(tr, 1), FFACE_EINVAL);
    assert_int_equal(tr->n, 1);
    assert_close(tr->key[0].t, 3, 0);
    /* NULL track, key or values; a NULL output; an infinite time; removal and values on NULL */
    assert_int_equal(fface_keytrack_add(NULL, &k, &v), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_add(tr, NULL, &v), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_add(tr, &k, NULL), FFACE_EINVAL);
    k.t = INFINITY;
    assert_int_equal(fface_keytrack_add(tr, &k, &v), FFACE_EINVAL);
    assert_int_equal(tr->n, 1);
    assert_int_equal(fface_keytrack_prepare(tr), FFACE_OK);
    assert_int_equal(fface_keytrack_eval(tr, 3, NULL, NULL), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_eval(NULL, 3, NULL, &out), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_eval(tr, NAN, NULL, &out), FFACE_EINVAL);
    assert_int_equal(fface_keytrack_remove(NULL, 0), FFACE_EINVAL);
    assert_null(fface_keytrack_values(NULL, 0));
    assert_int_equal(fface_keytrack_prepare(NULL), FFACE_EINVAL);
    /* two keys at the same time: the value steps there (a zero-length segment) */
    fface_keytrack *step = fface_keytrack_alloc(1);
    fface_key a = {.t = 0}, b = {.t = 1}, c = {.t = 1}, d = {.t = 2};
    double va = 0, vb = 10, vc = 20, vd = 20;
    assert_int_equal(fface_keytrack_add(step, &a, &va), FFACE_OK);
    assert_int_equal(fface_keytrack_add(step, &b, &vb), FFACE_OK);
    assert_int_equal(fface_keytrack_add(step, &c, &vc), FFACE_OK);
    assert_int_equal(fface_keytrack_add(step, &d, &vd), FFACE_OK);
    assert_int_equal(fface_keytrack_prepare(step), FFACE_OK);
    size_t cursor = 99;   /* a hint past the end is ignored */
    assert_int_equal(fface_keytrack_eval(step, 1.5, &cursor, &out), FFACE_OK);
    assert_close(out, 20, 1e-12);
    assert_int_equal(fface_keytrack_eval(step, 0.999999, NULL, &out), FFACE_OK);
    assert_close(out, 10, 1e-3);
    fface_keytrack_free(step);
    fface_keytrack_free(tr);
}

static void test_expressivity_maps(void **state)
{
    (void)state;
    fface_expressivity e = fface_expressivity_neutral();
    assert_close(fface_expressivity_amplitude(&e), 1, 0);
    assert_close(fface_expressivity_duration(&e), 1, 0);
    e.spc = 1;
    e.tmp = 1;
    assert_close(fface_expressivity_amplitude(&e), 1.5, 0);
    assert_close(fface_expressivity_duration(&e), 0.5, 0);
    e.spc = -0.6;
    e.tmp = -0.4;
    assert_close(fface_expressivity_amplitude(&e), 0.7, 1e-15);
    assert_close(fface_expressivity_duration(&e), 1.2, 1e-15);
    e.fld = -0.3;
    e.pwr = 0.7;
    fface_tcb tcb = fface_expressivity_tcb(&e);
    assert_close(tcb.tension, 0.7, 0);
    assert_close(tcb.continuity, -0.3, 0);
    assert_close(tcb.bias, 0, 0);
    assert_close(fface_expressivity_fluidity(&e), 1, 0);
    assert_close(fface_expressivity_overshoot(&e), 0.14, 1e-15);
    e.fld = 0.5;
    e.pwr = -0.5;
    assert_close(fface_expressivity_tcb(&e).continuity, 0, 0);
    assert_close(fface_expressivity_fluidity(&e), 1.5, 0);
    assert_close(fface_expressivity_overshoot(&e), 0, 0);
    const double reps[] = {-1, -0.5, 0, 0.5, 1};
    const int want2[] = {1, 1, 2, 3, 4}, want3[] = {1, 2, 3, 5, 6};
    for (int i = 0; i < 5; i++) {
        e.rep = reps[i];
        assert_int_equal(fface_expressivity_repetitions(&e, 2), want2[i]);
        assert_int_equal(fface_expressivity_repetitions(&e, 3), want3[i]);
        assert_int_equal(fface_expressivity_repetitions(&e, 1), 1);
    }
    e.oac = 0.5;
    assert_true(fface_expressivity_active(&e, 0.5));
    assert_false(fface_expressivity_active(&e, 0.49));
    e.oac = 1;
    assert_true(fface_expressivity_active(&e, 0));
    e.oac = 0;
    assert_false(fface_expressivity_active(&e, 0.99));
    assert_true(fface_expressivity_active(&e, 1));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hermite),           cmocka_unit_test(test_kb_tangents),
        cmocka_unit_test(test_track_by_hand),     cmocka_unit_test(test_holds_and_jumps),
        cmocka_unit_test(test_multichannel_cursor), cmocka_unit_test(test_edit_and_errors),
        cmocka_unit_test(test_expressivity_maps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
