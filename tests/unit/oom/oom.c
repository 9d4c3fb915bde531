/* Allocation-failure injection: the wrapped allocators and the runner of oom.h.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "oom.h"

#include <execinfo.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <libxml/globals.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlmemory.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_filter.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

fface_error oom_err;

static atomic_int armed;       /* counting (and failing) allocations */
static atomic_long counter;    /* allocations of this attempt */
static atomic_long fail_at;    /* the one that fails (1-based) */
static atomic_int injected;    /* it has happened */
static atomic_int libs_armed;  /* the case's libs: libxml2's and the other libraries' allocations too */
static long trace_at = -1;
static atomic_int tracing;     /* OOM_TRACE applies to this case (OOM_TRACE_CASE, default all) */
static int persistent;         /* OOM_PERSISTENT=1: every allocation from the Nth on fails */
#define OOM_EXHAUSTIVE 1000
#define OOM_SAMPLES 250     /* OOM_TRACE=N: print the stack of the failing allocation at N */

/* Count one allocation; 1 when it is the one to fail. */
static int should_fail(void)
{
    if (!atomic_load(&armed))
        return 0;
    long k = atomic_fetch_add(&counter, 1) + 1, at = atomic_load(&fail_at);
    if (k != at && !(persistent && k > at))
        return 0;
    atomic_store(&injected, 1);
    if (k == trace_at && atomic_load(&tracing)) {
        void *frames[32];
        int n = backtrace(frames, 32);
        fprintf(stderr, "oom: allocation %ld fails here:\n", k);
        backtrace_symbols_fd(frames, n, STDERR_FILENO);
    }
    return 1;
}

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
char *__real_strdup(const char *s);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
char *__wrap_strdup(const char *s);

void *__wrap_malloc(size_t n)
{
    return should_fail() ? NULL : __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t size)
{
    return should_fail() ? NULL : __real_calloc(n, size);
}

void *__wrap_realloc(void *p, size_t n)
{
    return should_fail() ? NULL : __real_realloc(p, n);
}

char *__wrap_strdup(const char *s)
{
    return should_fail() ? NULL : __real_strdup(s);
}

/* libxml2's allocator (xmlMemSetup) and the others of oom_lib_malloc: glibc's underneath, so that
 * memory they allocated before the setup is freed alike. */
static int lib_should_fail(void)
{
    return atomic_load(&libs_armed) && should_fail();
}

void *oom_lib_malloc(size_t n)
{
    return lib_should_fail() ? NULL : __real_malloc(n);
}

static void *oom_lib_realloc(void *p, size_t n)
{
    return lib_should_fail() ? NULL : __real_realloc(p, n);
}

static char *oom_lib_strdup(const char *s)
{
    return lib_should_fail() ? NULL : __real_strdup(s);
}

/* libxml2's generic error messages ("Memory allocation failed ...") are not printed. */
static void quiet(void *ctx, const char *fmt, ...)
{
    (void)ctx;
    (void)fmt;
}

/* GSL's allocators report through gsl_error (the tests turn its handler off) and return NULL. */
#define OOM_GSL_WRAP(type, name, params, args) \
    type *__real_##name params; \
    type *__wrap_##name params; \
    type *__wrap_##name params \
    { \
        if (should_fail()) \
            GSL_ERROR_NULL("injected allocation failure", GSL_ENOMEM); \
        return __real_##name args; \
    }
OOM_GSL_WRAP(gsl_vector, gsl_vector_alloc, (size_t n), (n))
OOM_GSL_WRAP(gsl_vector, gsl_vector_calloc, (size_t n), (n))
OOM_GSL_WRAP(gsl_matrix, gsl_matrix_alloc, (size_t n1, size_t n2), (n1, n2))
OOM_GSL_WRAP(gsl_matrix, gsl_matrix_calloc, (size_t n1, size_t n2), (n1, n2))
OOM_GSL_WRAP(gsl_rng, gsl_rng_alloc, (const gsl_rng_type *t), (t))
OOM_GSL_WRAP(gsl_root_fsolver, gsl_root_fsolver_alloc, (const gsl_root_fsolver_type *t), (t))
OOM_GSL_WRAP(gsl_multimin_fminimizer, gsl_multimin_fminimizer_alloc,
             (const gsl_multimin_fminimizer_type *t, size_t n), (t, n))
OOM_GSL_WRAP(gsl_filter_median_workspace, gsl_filter_median_alloc, (size_t k), (k))
OOM_GSL_WRAP(gsl_filter_gaussian_workspace, gsl_filter_gaussian_alloc, (size_t k), (k))

int oom_injected(void)
{
    return atomic_load(&injected);
}

static atomic_int paused_armed;

void oom_pause(void)
{
    atomic_store(&paused_armed, atomic_exchange(&armed, 0));
}

void oom_resume(void)
{
    atomic_store(&armed, atomic_load(&paused_armed));
}

long oom_run(const oom_case *c, void *ctx)
{
    static int init;
    if (!init) {
        init = 1;
        gsl_set_error_handler_off();
        xmlMemSetup(free, oom_lib_malloc, oom_lib_realloc, oom_lib_strdup);
        xmlSetGenericErrorFunc(NULL, quiet);
        const char *t = getenv("OOM_TRACE");
        trace_at = t && *t ? atol(t) : -1;
        const char *p = getenv("OOM_PERSISTENT");
        persistent = p && *p && strcmp(p, "0") != 0;
        void *warm[1];
        backtrace(warm, 1);   /* loads what backtrace needs before any allocation fails */
    }
    const char *v = getenv("OOM_VERBOSE"), *all_libs = getenv("OOM_LIBS"), *tc = getenv("OOM_TRACE_CASE");
    atomic_store(&tracing, !tc || !*tc || strcmp(tc, c->name) == 0);
    int libs = c->libs || (all_libs && *all_libs && strcmp(all_libs, "0") != 0);
    int verbose = v && *v && strcmp(v, "0") != 0;
    long ignored = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    /* Every N up to OOM_EXHAUSTIVE, then steps of N / OOM_SAMPLES (an operation of many thousands
     * of allocations, a JSON document of the face model, would take N^2). */
    for (long n = 1; n < 10000000; n += n < OOM_EXHAUSTIVE ? 1 : n / OOM_SAMPLES) {
        if (c->setup && c->setup(ctx) != FFACE_OK)
            fail_msg("%s: setup failed", c->name);
        fface_error_clear(&oom_err);
        atomic_store(&counter, 0);
        atomic_store(&injected, 0);
        atomic_store(&fail_at, n);
        atomic_store(&libs_armed, libs);
        atomic_store(&armed, 1);
        int rc = c->op(ctx);
        atomic_store(&armed, 0);
        atomic_store(&libs_armed, 0);
        long made = atomic_load(&counter);
        int inj = atomic_load(&injected);
        fface_error e = oom_err;
        if (c->teardown)
            c->teardown(ctx);
        if (!inj) {
            if (rc != FFACE_OK)
                fail_msg("%s: status %d (%s) with no allocation failing (%ld allocations): %s", c->name, rc,
                         fface_strerror(rc), made, e.message);
            clock_gettime(CLOCK_MONOTONIC, &t1);
            if (verbose)
                print_message("%s: %ld allocations, %ld failures ignored, %.2f s\n", c->name, made, ignored,
                              (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
            return made;
        }
        if (rc == FFACE_OK) {
            ignored++;
            if (verbose)
                print_message("%s: allocation %ld of %ld failed, status FFACE_OK\n", c->name, n, made);
        } else if (rc != FFACE_ENOMEM) {
            fail_msg("%s: allocation %ld (of %ld) failed: status %d (%s), expected FFACE_ENOMEM: %s", c->name, n,
                     made, rc, fface_strerror(rc), e.message);
        } else if (e.code && e.code != rc) {
            fail_msg("%s: allocation %ld failed: status %d but the report says %d (%s)", c->name, n, rc, e.code,
                     e.message);
        }
    }
    fail_msg("%s: does not end", c->name);
    return -1;
}
