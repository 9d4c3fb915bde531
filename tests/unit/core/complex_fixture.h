/* The cmocka fixture the complex module's test programs share (test_complex.c,
 * test_complex_branches.c): the bundled library fuzzified by the default context, a workspace, a
 * result and the default options, made in set-up and freed in tear-down. Included by one test
 * program each, so its functions are static.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TEST_COMPLEX_FIXTURE_H
#define FFACE_TEST_COMPLEX_FIXTURE_H

#include <stdlib.h>

#include "fuzzyface/complex.h"
#include "fuzzyface/face.h"
#include "testutil.h"

typedef struct fixture {
    fface_library *lib;
    fface_complex *ctx;
    fface_complex_workspace *ws;
    fface_complex_result *res;
    fface_complex_opts opts;
} fixture;

static int setup(void **state)
{
    fixture *fx = calloc(1, sizeof *fx);
    fface_error err;
    if (!fx)
        return -1;
    *state = fx;   /* tear-down frees what was made, even after a failure */
    if (fface_library_load_bundled(&fx->lib, &err)) {
        print_error("%s: %s\n", err.file, err.message);
        return -1;
    }
    if (fface_complex_load(fx->lib, NULL, &fx->ctx, &err)) {
        print_error("%s:%ld: %s\n", err.file, err.line, err.message);
        return -1;
    }
    fface_library_fuzzify(fx->lib, fface_complex_fuzzifier(fx->ctx));
    fx->ws = fface_complex_workspace_alloc(fx->ctx);
    fx->res = fface_complex_result_alloc();
    fface_complex_opts_default(&fx->opts);
    return fx->ws && fx->res ? 0 : -1;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    fface_complex_result_free(fx->res);
    fface_complex_workspace_free(fx->ws);
    fface_complex_free(fx->ctx);
    fface_library_free(fx->lib);
    free(fx);
    return 0;
}

/* The bundled expression name (the test fails when the library lacks it). */
static const fface_expr *expr(const fixture *fx, const char *name)
{
    const fface_expr *e = fface_library_find(fx->lib, name);
    if (!e)
        fail_msg("the default library has no expression '%s'", name);
    return e;
}

#endif
