/* Private infrastructure every module of the library shares (strings, growable arrays, whole
 * files, matrices); never installed, never exported. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_BASE_H
#define FFACE_BASE_H

#include <stddef.h>
#include <gsl/gsl_matrix.h>
#include "fuzzyface/error.h"

/* Duplicate a string; NULL on allocation failure (strdup is POSIX, not C11). */
char *base_strdup(const char *s);
/* A malloc'ed copy of the n bytes at p (n > 0); NULL on allocation failure. */
void *base_memdup(const void *p, size_t n);

/* Make room for element n of the array *arr of elements of size el and capacity *cap (used
 * n): the capacity doubles (8 at first) and new slots are zeroed. 0, or -1 when memory runs out
 * (then *arr and *cap are untouched). BASE_GROW(p, cap, n) for a typed pointer p. */
int base_grow(void **arr, size_t *cap, size_t n, size_t el);
#define BASE_GROW(p, cap, n) base_grow((void **)&(p), &(cap), (n), sizeof *(p))

/* Free each of the n pointers of p (NULL ones too): the owned buffers of a destructor in one
 * statement. BASE_FREE(a, b, ...) for a list of pointers to non-const objects. */
void base_free_all(void *const *p, size_t n);
#define BASE_FREE(...) \
    base_free_all((void *const[]){__VA_ARGS__}, sizeof((void *const[]){__VA_ARGS__}) / sizeof(void *))

/* Read the whole file path into a NUL-terminated buffer (caller frees), refusing one larger than
 * max bytes. FFACE_EIO ("cannot open: <reason>", "read error"), FFACE_ERANGE ("file larger than
 * <max> bytes"), FFACE_ENOMEM; err names the file. */
int base_slurp(const char *path, size_t max, char **data, size_t *len, fface_error *err);

/* The full path of a file of the data directory (fface_data_path), or FFACE_ERANGE. */
int base_data_file(const char *relative, char *path, size_t n, fface_error *err);

/* The end of a constructor (a failed one cleans up after itself): status rc 0 hands obj over to
 * *out, any other status destroys it with destroy(obj). Evaluates to rc. */
#define BASE_HAND_OVER(rc, out, obj, destroy) ((rc) ? (destroy(obj), (rc)) : (*(out) = (obj), (rc)))

/* The file and bundled-file loaders every reader of a document in memory has, written once.
 * BASE_DEFINE_LOAD defines `int fn(const char *path, type **out, fface_error *err)`: *out = NULL,
 * read path whole (at most max bytes: base_slurp's errors), then
 * parse(data, len, path, out, err) on it. BASE_DEFINE_LOAD_BUNDLED defines
 * `int fn(type **out, fface_error *err)`: *out = NULL, then load(<data directory>/relative, out, err),
 * or FFACE_ERANGE when that path does not fit. */
#define BASE_DEFINE_LOAD(fn, type, parse, max) \
    int fn(const char *path, type **out, fface_error *err) \
    { \
        char *data; \
        size_t len; \
        *out = NULL; \
        int rc = base_slurp(path, (max), &data, &len, err); \
        if (rc) \
            return rc; \
        rc = parse(data, len, path, out, err); \
        free(data); \
        return rc; \
    }
#define BASE_DEFINE_LOAD_BUNDLED(fn, type, load, relative) \
    int fn(type **out, fface_error *err) \
    { \
        char path[4096]; \
        *out = NULL; \
        if (base_data_file((relative), path, sizeof path, err)) \
            return FFACE_ERANGE; \
        return load(path, out, err); \
    }

/* FFACE_EINVAL unless m is non-empty and every value finite. */
int base_matrix_finite(const gsl_matrix *m, fface_error *err);

#endif
