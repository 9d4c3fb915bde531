/* Allocation-failure injection on the core library (oom.h): each public operation is run with its
 * 1st, 2nd, ... allocation failing and must return FFACE_OK or FFACE_ENOMEM, crash nowhere and leak
 * nothing (LeakSanitizer in the sanitizer build).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "oom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>

#include "fuzzyface/fuzzyface.h"

/* What the operations share, made once without injection. */
static struct {
    fface_library *lib;        /* the bundled library, fuzzified by the context's fuzzifier */
    fface_aulib *aus;          /* the bundled AU library */
    fface_complex *ctx;        /* the complex context of lib */
    fface_areamap map;         /* the bundled "masking" map */
    fface_fuzzifier fz;
    fface_simopts sim;
    char path[4096];           /* scratch */
} fx;

static const char *src(const char *relative)
{
    static char buf[8][4096];
    static int k;
    k = (k + 1) % 8;
    return fface_test_src(relative, buf[k], sizeof buf[k]);
}

/* A FILE that throws away what is written (a real one: writes must succeed). */
static FILE *sink(void)
{
    oom_pause();
    FILE *fp = fopen("/dev/null", "w");
    oom_resume();
    assert_non_null(fp);
    return fp;
}

/* ---- libraries ---------------------------------------------------------------------------- */

static const char small_library[] =
    "<?xml version=\"1.0\"?>\n"
    "<library name=\"small\">\n"
    "  <expression name=\"one\">\n"
    "    <source>a source</source>\n"
    "    <notes>some notes</notes>\n"
    "    <fap num=\"3\" name=\"open_jaw\" value=\"120\"/>\n"
    "    <fap num=\"31\"><trapezoid a=\"10\" b=\"20\" c=\"30\" d=\"40\"/></fap>\n"
    "    <fap num=\"51\" value=\"-40\"/>\n"
    "  </expression>\n"
    "  <expression name=\"two\">\n"
    "    <fap num=\"4\" value=\"30\"/>\n"
    "    <fap num=\"33\" value=\"80\"/>\n"
    "  </expression>\n"
    "</library>\n";

static const char au_library[] =
    "<?xml version=\"1.0\"?>\n"
    "<library name=\"aus\">\n"
    "  <expression name=\"smile\">\n"
    "    <au name=\"AU6\" intensity=\"0.5\"/>\n"
    "    <au name=\"AU12\" intensity=\"0.8\" side=\"left\"/>\n"
    "    <fap num=\"3\" value=\"20\"/>\n"
    "    <variant name=\"big\"><au name=\"AU12\" intensity=\"1\"/></variant>\n"
    "  </expression>\n"
    "  <expression name=\"tagged\" facs=\"AU4:0.6 AU7 AU14:1:left\">\n"
    "    <fap num=\"31\" value=\"-50\"/>\n"
    "  </expression>\n"
    "</library>\n";

static int op_library_load_bundled(void *ctx)
{
    (void)ctx;
    fface_library *lib;
    int rc = fface_library_load_bundled(&lib, &oom_err);
    fface_library_free(lib);
    return rc;
}

static int op_library_load_memory(void *ctx)
{
    (void)ctx;
    fface_library *lib;
    int rc = fface_library_load_memory(small_library, strlen(small_library), "small.xml", &lib, &oom_err);
    fface_library_free(lib);
    return rc;
}

static int op_library_load_aus(void *ctx)
{
    (void)ctx;
    fface_library *lib;
    fface_library_opts opts = {.aus = fx.aus};
    int rc = fface_library_load_memory_with(au_library, strlen(au_library), "aus.xml", &opts, &lib, &oom_err);
    fface_library_free(lib);
    return rc;
}

static int op_library_save(void *ctx)
{
    (void)ctx;
    FILE *fp = sink();
    int rc = fface_library_save(fx.lib, fp, &oom_err);
    fclose(fp);
    return rc;
}

static int op_library_edit(void *ctx)
{
    (void)ctx;
    fface_library *lib = fface_library_alloc();
    if (!lib)
        return FFACE_ENOMEM;
    int rc = fface_library_set_name(lib, "edited");
    for (size_t i = 0; !rc && i < fx.lib->n; i++)
        rc = fface_library_add(lib, &fx.lib->expr[i]);
    fface_expr e = {0};
    if (!rc)
        rc = fface_expr_init(&e, "new");
    if (!rc)
        rc = fface_expr_set_source(&e, "made here");
    if (!rc)
        rc = fface_expr_set_notes(&e, "by the test");
    if (!rc)
        rc = fface_expr_set_name(&e, "renamed");
    for (int fap = 3; !rc && fap < 40; fap += 2)
        rc = fface_expr_set_crisp(&e, fap, fap * 10.0);
    fface_set s;
    fface_set_trapezoid(&s, 1, 2, 3, 4, 1, NULL);
    if (!rc)
        rc = fface_expr_set_set(&e, 52, &s);
    if (!rc)
        rc = fface_expr_remove(&e, 5);
    if (!rc)
        rc = fface_library_add(lib, &e);
    fface_expr copy;
    if (!rc && !(rc = fface_expr_copy(&copy, &fx.lib->expr[0])))
        fface_expr_free(&copy);
    size_t added;
    if (!rc)
        rc = fface_library_fill(lib, FFACE_FILL_LIPS | FFACE_FILL_SIDES, &added);
    fface_expr_free(&e);
    fface_library_free(lib);
    return rc;
}

static int op_aulib(void *ctx)
{
    (void)ctx;
    fface_aulib *a, *m = NULL;
    int rc = fface_aulib_load_bundled(&a, &oom_err);
    if (!rc)
        rc = fface_aulib_merge(a, fx.aus, &m);
    fface_aulib_free(m);
    fface_aulib_free(a);
    return rc;
}

static int op_areas_ranges(void *ctx)
{
    (void)ctx;
    fface_areamap m;
    fface_ranges r;
    int rc = fface_areamap_load_bundled("superposition", &m, &oom_err);
    if (!rc)
        rc = fface_ranges_load("greta2007", &r, &oom_err);
    const fface_library *libs[] = {fx.lib};
    if (!rc)
        rc = fface_ranges_from_libraries(libs, 1, &r);
    return rc;
}

/* ---- similarity --------------------------------------------------------------------------- */

static int count_row(const fface_sim_row *row, void *user)
{
    (void)row;
    ++*(size_t *)user;
    return 0;
}

static int matrix(int threads)
{
    const fface_expr *rows[64];
    size_t n = fx.lib->n < 64 ? fx.lib->n : 64, got = 0;
    for (size_t i = 0; i < n; i++)
        rows[i] = &fx.lib->expr[i];
    int rc = fface_similarity_matrix(rows, n, rows, n, &fx.sim, &fx.map, threads, count_row, &got, &oom_err);
    if (!rc)
        assert_int_equal(got, n);
    return rc;
}

static int op_matrix_1(void *ctx)
{
    (void)ctx;
    return matrix(1);
}

static int op_matrix_2(void *ctx)
{
    (void)ctx;
    return matrix(2);
}

static int op_sim_workspace(void *ctx)
{
    (void)ctx;
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    if (!ws)
        return FFACE_ENOMEM;
    double r, areas[FFACE_MAX_AREAS];
    int rc = fface_similarity(&fx.lib->expr[0], &fx.lib->expr[1], &fx.sim, ws, &r);
    if (!rc)
        rc = fface_similarity_areas(&fx.lib->expr[0], &fx.lib->expr[1], &fx.sim, &fx.map, ws, areas);
    fface_sim_workspace_free(ws);
    return rc;
}

struct cluster {
    gsl_matrix *m;
    gsl_permutation *rows, *cols;
};

static int cluster_setup(void *ctx)
{
    struct cluster *c = ctx;
    size_t n = 9;
    c->m = gsl_matrix_alloc(n, n);
    c->rows = gsl_permutation_alloc(n);
    c->cols = gsl_permutation_alloc(n);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(c->m, i, j, i == j ? 1 : 1.0 / (1.0 + (double)((i * 7 + j * 7) % 5)));
    return FFACE_OK;
}

static void cluster_teardown(void *ctx)
{
    struct cluster *c = ctx;
    gsl_matrix_free(c->m);
    gsl_permutation_free(c->rows);
    gsl_permutation_free(c->cols);
}

static int op_cluster(void *ctx)
{
    struct cluster *c = ctx;
    fface_cluster_merge tree[8];
    int rc = fface_similarity_order(c->m, 1, c->rows, c->cols, tree, &oom_err);
    if (!rc)
        rc = fface_similarity_order(c->m, 0, c->rows, c->cols, NULL, &oom_err);
    return rc;
}

/* ---- complex expressions ------------------------------------------------------------------ */

static int op_complex_load(void *ctx)
{
    (void)ctx;
    fface_complex *c;
    int rc = fface_complex_load(fx.lib, NULL, &c, &oom_err);
    fface_complex_free(c);
    return rc;
}

static int op_complex_ops(void *ctx)
{
    (void)ctx;
    fface_complex_workspace *ws = fface_complex_workspace_alloc(fx.ctx);
    fface_complex_result *res = fface_complex_result_alloc();
    int rc = ws && res ? FFACE_OK : FFACE_ENOMEM;
    fface_complex_opts o;
    fface_complex_opts_default(&o);
    o.undecided = FFACE_UNDECIDED_RANDOM;
    const fface_expr *joy = fface_library_find(fx.lib, "joy"), *anger = fface_library_find(fx.lib, "anger");
    assert_non_null(joy);
    assert_non_null(anger);
    FILE *fp = sink();
    if (!rc)
        rc = fface_complex_masked(fx.ctx, anger, joy, &o, ws, res, &oom_err);
    if (!rc)
        rc = fface_complex_explain(fx.ctx, res, fp);
    if (!rc)
        rc = fface_complex_summary(fx.ctx, res, fp);
    if (!rc)
        rc = fface_complex_fake(fx.ctx, joy, &o, ws, res, &oom_err);
    if (!rc)
        rc = fface_complex_inhibited(fx.ctx, anger, &o, ws, res, &oom_err);
    if (!rc)
        rc = fface_complex_qualified(fx.ctx, anger, joy, &o, ws, res, &oom_err);
    if (!rc)
        rc = fface_complex_modulated(fx.ctx, joy, 1.5, &o, ws, res, &oom_err);
    fclose(fp);
    fface_fap_anim *anim = NULL;
    fface_envelope env;
    fface_envelope_default(&env);
    if (!rc)
        rc = fface_complex_animate(joy, &env, &anim, &oom_err);
    fface_fap_anim_free(anim);
    fface_complex_result_free(res);
    fface_complex_workspace_free(ws);
    return rc;
}

/* ---- rules -------------------------------------------------------------------------------- */

static int engine(const char *relative)
{
    fface_engine *e;
    int rc = fface_engine_load(src(relative), &e, &oom_err);
    if (rc)
        return rc;
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    if (!ws)
        rc = FFACE_ENOMEM;
    double in[16] = {0.2, 0.9, -0.3, 0.5, 0.1, 0.7, 0.4, 0.3}, out[16];
    if (!rc)
        rc = fface_engine_eval(e, in, out, ws, &oom_err);
    FILE *fp = sink();
    if (!rc)
        rc = fface_engine_write_fll(e, fp);
    fclose(fp);
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    return rc;
}

static int op_engine_compose(void *ctx)
{
    (void)ctx;
    return engine("rules/compose.fll");
}

static int op_engine_sfr(void *ctx)
{
    (void)ctx;
    return engine("rules/sfr_felt.fll");
}

/* ---- OWA ---------------------------------------------------------------------------------- */

static int op_owa(void *ctx)
{
    (void)ctx;
    fface_owa o;
    assert_int_equal(fface_owa_parse("orness:0.3", &o, NULL), FFACE_OK);
    double w[20], v[20], r;
    for (int i = 0; i < 20; i++)
        v[i] = i / 20.0;
    int rc = fface_owa_weights(&o, 20, w, &oom_err);
    fface_owa_workspace *ws = fface_owa_workspace_alloc(20);
    if (!rc && !ws)
        rc = FFACE_ENOMEM;
    if (!rc)
        rc = fface_owa_apply(&o, v, 20, ws, &r);
    fface_owa_workspace_free(ws);
    return rc;
}

#define CASE(fn) {#fn, NULL, op_##fn, NULL}

static void test_library(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(library_load_bundled), CASE(library_load_memory), CASE(library_load_aus),
                                     CASE(library_save), CASE(library_edit), CASE(aulib), CASE(areas_ranges)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static void test_similarity(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(matrix_1), CASE(matrix_2), CASE(sim_workspace)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
    struct cluster c;
    oom_run(&(oom_case){"cluster", cluster_setup, op_cluster, cluster_teardown}, &c);
}

static void test_complex(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(complex_load), CASE(complex_ops)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static void test_rules(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(engine_compose), CASE(engine_sfr), CASE(owa)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static int setup(void **state)
{
    (void)state;
    fface_error err;
    if (fface_library_load_bundled(&fx.lib, &err) || fface_aulib_load_bundled(&fx.aus, &err) ||
        fface_complex_load(fx.lib, NULL, &fx.ctx, &err) || fface_areamap_load_bundled("masking", &fx.map, &err)) {
        print_error("%s:%ld: %s\n", err.file, err.line, err.message);
        return -1;
    }
    fx.fz = *fface_complex_fuzzifier(fx.ctx);
    fface_library_fuzzify(fx.lib, &fx.fz);
    fface_simopts_default(&fx.sim);
    fx.sim.fuzzifier = &fx.fz;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    fface_complex_free(fx.ctx);
    fface_aulib_free(fx.aus);
    fface_library_free(fx.lib);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_library),
        cmocka_unit_test(test_similarity),
        cmocka_unit_test(test_complex),
        cmocka_unit_test(test_rules),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
