/* Allocation-failure injection for the unit tests (tests/unit/oom/), as SQLite's malloc tests do:
 * the test programs are linked with -Wl,--wrap for malloc, calloc, realloc and strdup and for
 * GSL's allocators, so every allocation the library makes goes through oom.c, which can make the
 * Nth one fail. oom_run runs an operation for N = 1, 2, ... until it completes without reaching
 * its Nth allocation, and checks at each N that it returned FFACE_OK or FFACE_ENOMEM (an error
 * report, when the operation fills one, agreeing), without crashing; the sanitizer build's
 * LeakSanitizer checks that nothing leaked. Allocations libxml2, libsndfile, espeak-ng or cairo
 * make inside their own shared objects are not seen (only the calls of the library's code are).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TEST_OOM_H
#define FFACE_TEST_OOM_H

#include "testutil.h"

#include "fuzzyface/error.h"

/* The report an operation may fill (cleared before each run): when the operation fails and the
 * report holds a code, that code must be the status. */
extern fface_error oom_err;

/* One operation under test. setup (may be NULL) runs unarmed before each attempt and prepares
 * ctx; op runs with the Nth allocation failing and returns a status (FFACE_OK, FFACE_ENOMEM, or
 * what else it gets: anything else is a failure of the test); teardown (may be NULL) runs
 * unarmed after op and frees what setup and op made. */
typedef struct oom_case {
    const char *name;
    int (*setup)(void *ctx);
    int (*op)(void *ctx);
    void (*teardown)(void *ctx);
    int libs;   /* 1: the allocations of libxml2 (xmlMemSetup) and of the libraries a test hands
                   oom_lib_malloc (jansson's json_set_alloc_funcs) count and fail too */
} oom_case;

/* Run c with allocation N = 1, 2, ... failing (every N up to 1000, then steps of N / 250), until
 * one attempt made fewer than N allocations (it must then have returned FFACE_OK). Returns the number of allocations of the full run.
 * OOM_VERBOSE=1 in the environment prints each case's count and the N at which a failed
 * allocation still gave FFACE_OK (a fallback, or an error ignored: worth a look); OOM_TRACE=N prints
 * the stack of allocation N of each case, or of case OOM_TRACE_CASE only (addr2line -e PROGRAM
 * turns the offsets into lines);
 * OOM_LIBS=1 sets libs in every case; OOM_PERSISTENT=1 makes every allocation from the Nth on fail
 * (as after memory ran out for good: error paths that allocate fail too). */
long oom_run(const oom_case *c, void *ctx);

/* Within an operation: 1 while an injected failure has happened in this attempt. */
int oom_injected(void);

/* Pause and resume the injection inside op (allocations in between neither count nor fail). */
void oom_pause(void);
void oom_resume(void);

/* Allocators for the libraries a test hands them (json_set_alloc_funcs(oom_lib_malloc, free)):
 * they count and fail only in a case with libs set. */
void *oom_lib_malloc(size_t n);

/* A pointer result as a status: FFACE_OK or FFACE_ENOMEM. */
#define OOM_NONNULL(p) ((p) ? FFACE_OK : FFACE_ENOMEM)

#endif
