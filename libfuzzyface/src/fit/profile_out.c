/* Writing fitted parameters as a profile (the format of datasets/profile.rng, docs/profile.md):
 * only the similarity fields the fit determines; everything a profile leaves out keeps the paper's
 * model. SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/fit.h"
#include "base/text.h"
#include "fuzzyface/number.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* s is never NULL: the name is checked, texts are written only when given, map names are arrays. */
static void put_escaped(FILE *fp, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", fp); break;
        case '<': fputs("&lt;", fp); break;
        case '>': fputs("&gt;", fp); break;
        case '"': fputs("&quot;", fp); break;
        default:
            /* Control characters other than tab and newline are not allowed in XML 1.0. */
            if ((unsigned char)*s >= 0x20 || *s == '\t' || *s == '\n')
                fputc(*s, fp);
        }
    }
}

/* The shortest form that reads back to x exactly. */
static void put_number(FILE *fp, double x)
{
    char buf[40];
    fface_number_format(x, 0, buf, sizeof buf);
    fputs(buf, fp);
}

static int name_ok(const char *s)
{
    if (!s || !*s || strlen(s) > 63)
        return 0;
    for (const char *p = s; *p; p++) {
        int ok = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || *p == '_' ||
                 (p > s && ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.'));
        if (!ok)
            return 0;
    }
    return 1;
}

/* <tag>value</tag> on a line of its own (indented once), unless value is NULL or empty. */
static void put_element(FILE *fp, const char *tag, const char *value)
{
    if (value && *value) {
        fprintf(fp, "  <%s>", tag);
        put_escaped(fp, value);
        fprintf(fp, "</%s>\n", tag);
    }
}

/* name="value" after a space, unless value is NULL or empty. */
static void put_attribute(FILE *fp, const char *name, const char *value)
{
    if (value && *value) {
        fprintf(fp, " %s=\"", name);
        put_escaped(fp, value);
        fputc('"', fp);
    }
}

int fface_fit_profile_write(FILE *fp, const fface_fit_profile *fp_info, fface_error *err)
{
    const fface_fit_profile *f = fp_info;
    if (!fp || !f || !f->params)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "no parameters to write");
    const fface_fitparams *p = f->params;
    if (!name_ok(f->name))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "profile name '%s' is not a name (letters, digits, '_', '-', '.'; at most 63)",
                               f->name ? f->name : "");
    if (!(p->divisor > 0) || !isfinite(p->divisor) || !(p->alpha > 0) || !isfinite(p->alpha))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "divisor and alpha must be positive");
    if (p->n_areas > 0 && (!f->map || f->map->n_areas != p->n_areas))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "area weights without their area map");
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", fp);
    fputs("<!-- Written by `fuzzyface fit` (docs/fit.md): the similarity parameters fitted to human\n"
          "     judgments; every field left out keeps the paper's model. Schema: profile.rng. -->\n", fp);
    fputs("<profile name=\"", fp);
    put_escaped(fp, f->name);
    fputs("\">\n", fp);
    put_element(fp, "description", f->description);
    put_element(fp, "source", f->source);
    fputs("  <similarity", fp);
    put_attribute(fp, "measure", f->measure);
    fputs(" owa=\"", fp);
    if (p->alpha == 1) {
        fputs("mean", fp);
    } else {
        fputs("quantifier:", fp);
        put_number(fp, p->alpha);
    }
    fputs("\">\n    <fuzzification", fp);
    put_attribute(fp, "ranges", f->ranges);
    fputs(" divisor=\"", fp);
    put_number(fp, p->divisor);
    fputs("\"/>\n", fp);
    if (p->n_areas > 0) {
        fputs("    <area-weights map=\"", fp);
        put_escaped(fp, f->map->name);
        fputs("\" other=\"1\">\n", fp);
        for (int a = 0; a < p->n_areas; a++) {
            fputs("      <area name=\"", fp);
            put_escaped(fp, f->map->area_name[a]);
            fputs("\" weight=\"", fp);
            put_number(fp, p->area_weight[a]);
            fputs("\"/>\n", fp);
        }
        fputs("    </area-weights>\n", fp);
    }
    fputs("  </similarity>\n</profile>\n", fp);
    if (fflush(fp) || ferror(fp))
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "write error");
    return FFACE_OK;
}
