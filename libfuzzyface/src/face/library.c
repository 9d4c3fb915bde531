/* Expression libraries: the in-memory list, the writer of our XML format (byte-stable: what
 * library_read.c reads back is written again identically);
 * the safe XML reading that every reader shares is base/xml.c. The format is in docs/library.md.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "face/face_internal.h"
#include "fuzzyface/data.h"
#include "fuzzyface/face.h"
#include "base/base.h"
#include "fuzzyface/number.h"

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <libxml/parser.h>
#include <libxml/relaxng.h>
#include <libxml/globals.h>
#include <libxml/xmlerror.h>

fface_library *fface_library_alloc(void)
{
    return calloc(1, sizeof(fface_library));
}

void fface_library_free(fface_library *lib)
{
    if (!lib)
        return;
    for (size_t i = 0; i < lib->n; i++)
        fface_expr_free(&lib->expr[i]);
    BASE_FREE(lib->expr, lib->name, lib->path, lib);
}

int fface_library_set_name(fface_library *lib, const char *name)
{
    char *copy = NULL;
    if (name && !(copy = base_strdup(name)))
        return FFACE_ENOMEM;
    free(lib->name);
    lib->name = copy;
    return FFACE_OK;
}

const fface_expr *fface_library_find(const fface_library *lib, const char *name)
{
    for (size_t i = 0; lib && name && i < lib->n; i++)
        if (strcmp(lib->expr[i].name, name) == 0)
            return &lib->expr[i];
    return NULL;
}

/* Room for one more expression: capacity doubles, so n appends cost O(n) moves in all. */
static int reserve_one(fface_library *lib)
{
    return BASE_GROW(lib->expr, lib->cap, lib->n) ? FFACE_ENOMEM : FFACE_OK;
}

int fface_library_add(fface_library *lib, const fface_expr *e)
{
    if (!e->name || !e->name[0])
        return FFACE_EINVAL;
    if (fface_library_find(lib, e->name))
        return FFACE_EDUP;
    int rc = reserve_one(lib);
    if (rc == FFACE_OK && (rc = fface_expr_copy(&lib->expr[lib->n], e)) == FFACE_OK)
        lib->n++;
    return rc;
}

int fface_library_take(fface_library *lib, fface_expr *e)
{
    int rc = reserve_one(lib);
    if (rc)
        return rc;
    lib->expr[lib->n++] = *e;
    memset(e, 0, sizeof *e);
    return FFACE_OK;
}

/* ==== Writing our format ==== */

#define WRAP_COLUMNS 100

/* Text that XML 1.0 can carry: valid UTF-8 without C0 controls other than tab, newline, return. */
static int writable_text(const char *s)
{
    if (!s)
        return 1;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if (*p < 0x20 && *p != '\t' && *p != '\n' && *p != '\r')
            return 0;
    return xmlCheckUTF8((const unsigned char *)s) != 0;
}

static int writable_name(const char *s)
{
    if (!s || !s[0] || !writable_text(s) || xmlUTF8Strlen((const xmlChar *)s) > 128)
        return 0;
    return strcspn(s, " \t\r\n") == strlen(s);
}

/* An activation the facs attribute can carry and read back the same. */
static int writable_au(const fface_au_act *a)
{
    size_t len = strnlen(a->name, FFACE_AU_NAME_MAX);
    if (len == 0 || len == FFACE_AU_NAME_MAX || strpbrk(a->name, ": \t\r\n&<>\"") || !writable_text(a->name))
        return 0;
    return a->intensity >= 0 && a->intensity <= 1 && fface_side_name(a->side) != NULL;
}

static int check_writable(const fface_library *lib, fface_error *err)
{
    if (lib->name && !writable_name(lib->name))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "the library's name must be 1 to 128 characters of "
                               "UTF-8 without white space");
    for (size_t i = 0; i < lib->n; i++) {
        const fface_expr *e = &lib->expr[i];
        if (!writable_name(e->name))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "expression %zu: its name must be 1 to 128 "
                                   "characters of UTF-8 without white space", i + 1);
        if (!writable_text(e->source) || !writable_text(e->notes))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "expression '%s': source or notes hold control "
                                   "characters or invalid UTF-8", e->name);
        for (size_t j = 0; j < e->n_aus; j++)
            if (!writable_au(&e->aus[j]))
                return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "expression '%s': AU %zu cannot be written "
                                       "(a name of 1 to %d characters without white space or ':', an intensity "
                                       "in [0, 1], a side both, left or right)", e->name, j + 1,
                                       FFACE_AU_NAME_MAX - 1);
    }
    return FFACE_OK;
}

/* XML-escape s. No tab, newline or return reaches here: names hold no white space
 * (check_writable) and texts are collapsed to single spaces first (put_text_element). */
static void put_escaped(FILE *fp, const char *s, int attribute)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", fp); break;
        case '<': fputs("&lt;", fp); break;
        case '>': fputs("&gt;", fp); break;
        case '"': fputs(attribute ? "&quot;" : "\"", fp); break;
        default: fputc(*s, fp);
        }
    }
}

static void put_number_attr(FILE *fp, const char *name, double x)
{
    char buf[40];
    fface_number_format(x, 0, buf, sizeof buf);
    fprintf(fp, " %s=\"%s\"", name, buf);
}

/* Words of text (white space collapsed already; cut into words in place) on lines of at most
 * WRAP_COLUMNS after indent. */
static void put_wrapped(FILE *fp, char *copy, int indent)
{
    int col = 0;
    for (char *word = copy, *next; word && *word; word = next) {
        next = strchr(word, ' ');
        if (next)
            *next++ = '\0';
        int len = (int)strlen(word);
        if (col > 0 && col + 1 + len > WRAP_COLUMNS) {
            fputc('\n', fp);
            col = 0;
        }
        if (col == 0)
            col = fprintf(fp, "%*s", indent, "");
        else
            col += fprintf(fp, " ");
        put_escaped(fp, word, 0);
        col += len;
    }
}

/* <source>/<notes>: on one line when it fits, else wrapped between lines of their own. 0, or -1
 * when out of memory (nothing written). */
static int put_text_element(FILE *fp, const char *tag, const char *text)
{
    if (!text)
        return 0;
    char *copy = base_strdup(text);
    if (!copy)
        return -1;
    base_xml_collapse_space(copy);
    if (!copy[0]) {
        free(copy);
        return 0;
    }
    if (4 + 2 * (strlen(tag) + 2) + 1 + strlen(copy) <= WRAP_COLUMNS) {
        fprintf(fp, "    <%s>", tag);
        put_escaped(fp, copy, 0);
        fprintf(fp, "</%s>\n", tag);
    } else {
        fprintf(fp, "    <%s>\n", tag);
        put_wrapped(fp, copy, 6);
        fprintf(fp, "\n    </%s>\n", tag);
    }
    free(copy);
    return 0;
}

static void put_set(FILE *fp, const fface_set *s)
{
    double a, b, c, d, h;
    if (fface_set_as_trapezoid(s, &a, &b, &c, &d, &h)) {
        fputs("<trapezoid", fp);
        put_number_attr(fp, "a", a);
        put_number_attr(fp, "b", b);
        put_number_attr(fp, "c", c);
        put_number_attr(fp, "d", d);
        if (h != 1.0)
            put_number_attr(fp, "h", h);
        fputs("/></fap>\n", fp);
        return;
    }
    fputs("\n      <polyline>\n", fp);
    for (unsigned i = 0; i < s->n; i++) {
        fputs("        <point", fp);
        put_number_attr(fp, "x", s->p[i].x);
        put_number_attr(fp, "mu", s->p[i].mu);
        fputs("/>\n", fp);
    }
    fputs("      </polyline>\n    </fap>\n", fp);
}

static void put_fap(FILE *fp, const fface_fapvalue *v)
{
    const fface_fap_info *info = fface_fap_by_number(v->fap);
    fprintf(fp, "    <fap num=\"%d\"", v->fap);
    if (info)
        fprintf(fp, " name=\"%s\"", info->name);
    if (v->kind == FFACE_VALUE_CRISP) {
        put_number_attr(fp, "value", v->value);
        fputs("/>\n", fp);
        return;
    }
    fputc('>', fp);
    put_set(fp, &v->set);
}

/* facs="AU6:0.6 AU12 AU14:1:left": intensity left out when 1 on both sides, side when both. */
static void put_facs(FILE *fp, const fface_expr *e)
{
    if (!e->n_aus)
        return;
    fputs("\" facs=\"", fp);
    for (size_t j = 0; j < e->n_aus; j++) {
        const fface_au_act *a = &e->aus[j];
        char num[40];
        fface_number_format(a->intensity, 0, num, sizeof num);
        fprintf(fp, "%s%s", j ? " " : "", a->name);
        if (a->intensity != 1.0 || a->side != FFACE_SIDE_BOTH)
            fprintf(fp, ":%s", num);
        if (a->side != FFACE_SIDE_BOTH)
            fprintf(fp, ":%s", fface_side_name(a->side));
    }
}

/* 0, or -1 when out of memory. */
static int put_expression(FILE *fp, const fface_expr *e)
{
    fputs("  <expression name=\"", fp);
    put_escaped(fp, e->name, 1);
    put_facs(fp, e);
    if (!e->source && !e->notes && e->n == 0) {
        fputs("\"/>\n", fp);
        return 0;
    }
    fputs("\">\n", fp);
    if (put_text_element(fp, "source", e->source) || put_text_element(fp, "notes", e->notes))
        return -1;
    for (size_t j = 0; j < e->n; j++)
        put_fap(fp, &e->v[j]);
    fputs("  </expression>\n", fp);
    return 0;
}

int fface_library_save(const fface_library *lib, FILE *fp, fface_error *err)
{
    int rc = check_writable(lib, err);
    if (rc)
        return rc;
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<library name=\"", fp);
    put_escaped(fp, lib->name ? lib->name : "unnamed", 1);
    fputs(lib->n ? "\">\n" : "\"/>\n", fp);
    for (size_t i = 0; i < lib->n; i++)
        if (put_expression(fp, &lib->expr[i]))
            return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory writing expression '%.200s'",
                                   lib->expr[i].name);
    if (lib->n)
        fputs("</library>\n", fp);
    if (fflush(fp) || ferror(fp))
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "write error");
    return FFACE_OK;
}
