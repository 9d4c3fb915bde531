/* Small helpers shared by modules: strings, growable arrays, whole files, matrices.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "base/base.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/data.h"

char *base_strdup(const char *s)
{
    return base_memdup(s, strlen(s) + 1);
}

void *base_memdup(const void *p, size_t n)
{
    void *copy = malloc(n);
    if (copy)
        memcpy(copy, p, n);
    return copy;
}

int base_grow(void **arr, size_t *cap, size_t n, size_t el)
{
    if (n < *cap)
        return 0;
    size_t nc = *cap ? *cap * 2 : 8;
    void *q = realloc(*arr, nc * el);
    if (!q)
        return -1;
    memset((char *)q + *cap * el, 0, (nc - *cap) * el);
    *arr = q;
    *cap = nc;
    return 0;
}

void base_free_all(void *const *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(p[i]);
}

/* The buffer never holds more than max + 1 bytes: one byte past max is enough to refuse the file. */
static int read_all(FILE *fp, const char *path, size_t max, char **data, size_t *len, fface_error *err)
{
    size_t cap = max < 65536 ? max + 1 : 65536, n = 0, got;
    char *buf = malloc(cap + 1);
    while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
        n += got;
        if (n > max) {
            free(buf);
            return fface_error_set(err, FFACE_ERANGE, path, 0, 0, "file larger than %zu bytes", max);
        }
        if (n == cap) {
            size_t bigger_cap = cap > max / 2 ? max + 1 : 2 * cap;
            char *bigger = realloc(buf, bigger_cap + 1);
            if (!bigger)
                free(buf);
            buf = bigger;
            cap = bigger_cap;
        }
    }
    if (!buf)
        return fface_error_set(err, FFACE_ENOMEM, path, 0, 0, "out of memory reading the file");
    if (ferror(fp)) {
        free(buf);
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "read error");
    }
    buf[n] = '\0';
    *data = buf;
    *len = n;
    return FFACE_OK;
}

int base_slurp(const char *path, size_t max, char **data, size_t *len, fface_error *err)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open: %s", strerror(errno));
    int rc = read_all(fp, path, max, data, len, err);
    fclose(fp);
    return rc;
}

int base_data_file(const char *relative, char *path, size_t n, fface_error *err)
{
    if (fface_data_path(relative, path, n))
        return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "data directory path too long");
    return FFACE_OK;
}

int base_matrix_finite(const gsl_matrix *m, fface_error *err)
{
    if (!m || m->size1 == 0 || m->size2 == 0)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "matrix is empty");
    for (size_t i = 0; i < m->size1; i++)
        for (size_t j = 0; j < m->size2; j++)
            if (!isfinite(gsl_matrix_get(m, i, j)))
                return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "matrix value (%zu,%zu) is not a finite number",
                                       i, j);
    return FFACE_OK;
}
