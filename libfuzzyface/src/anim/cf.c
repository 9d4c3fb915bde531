/* Communicative-function lists and the expressivity parameters they carry.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/cf.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The parameters in the order of MODEL.md §7, with their ranges. */
static const struct {
    const char *name;
    size_t offset;
    double min, max;
} params[] = {
    {"OAC", offsetof(fface_expressivity, oac), 0.0, 1.0},
    {"SPC", offsetof(fface_expressivity, spc), -1.0, 1.0},
    {"TMP", offsetof(fface_expressivity, tmp), -1.0, 1.0},
    {"FLD", offsetof(fface_expressivity, fld), -1.0, 1.0},
    {"PWR", offsetof(fface_expressivity, pwr), -1.0, 1.0},
    {"REP", offsetof(fface_expressivity, rep), -1.0, 1.0},
};
enum { NPARAMS = sizeof params / sizeof params[0] };

static double *param_slot(fface_expressivity *e, int i) { return (double *)((char *)e + params[i].offset); }

fface_expressivity fface_expressivity_neutral(void)
{
    fface_expressivity e = {.oac = 0.5};
    return e;
}

static int find_param(const char *name, size_t len)
{
    for (int i = 0; i < NPARAMS; i++)
        if (strlen(params[i].name) == len && strncasecmp(params[i].name, name, len) == 0) return i;
    return -1;
}

static int is_separator(char c) { return c == ',' || isspace((unsigned char)c); }

int fface_expressivity_parse(const char *text, fface_expressivity *inout, fface_error *err)
{
    fface_expressivity e = *inout;
    int seen[NPARAMS] = {0};
    const char *p = text;
    for (;;) {
        while (*p && is_separator(*p)) p++;
        if (!*p) break;
        const char *name = p;
        while (*p && *p != '=' && !is_separator(*p)) p++;
        long col = (long)(name - text) + 1;
        int i = find_param(name, (size_t)(p - name));
        if (i < 0)
            return fface_error_set(err, FFACE_ENOTFOUND, NULL, 0, col,
                                   "unknown expressivity parameter '%.*s' (expected OAC, SPC, TMP, FLD, PWR or REP)",
                                   (int)(p - name), name);
        if (*p != '=')
            return fface_error_set(err, FFACE_EPARSE, NULL, 0, col, "expected '=' after %s", params[i].name);
        if (seen[i]) return fface_error_set(err, FFACE_EDUP, NULL, 0, col, "%s given twice", params[i].name);
        seen[i] = 1;
        char *end;
        double v = strtod(++p, &end);
        if (end == p || !isfinite(v) || (*end && !is_separator(*end)))
            return fface_error_set(err, FFACE_EPARSE, NULL, 0, (long)(p - text) + 1,
                                   "%s: expected a number", params[i].name);
        if (v < params[i].min || v > params[i].max)
            return fface_error_set(err, FFACE_ERANGE, NULL, 0, (long)(p - text) + 1,
                                   "%s = %g is outside [%g, %g]", params[i].name, v, params[i].min, params[i].max);
        *param_slot(&e, i) = v;
        p = end;
    }
    *inout = e;
    return FFACE_OK;
}

int fface_expressivity_check(const fface_expressivity *e, fface_error *err)
{
    fface_expressivity copy = *e;
    for (int i = 0; i < NPARAMS; i++) {
        double v = *param_slot(&copy, i);
        if (!(v >= params[i].min && v <= params[i].max))
            return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "%s = %g is outside [%g, %g]", params[i].name, v,
                                   params[i].min, params[i].max);
    }
    return FFACE_OK;
}

void fface_cf_list_clear(fface_cf_list *list)
{
    if (!list) return;
    free(list->items);
    memset(list, 0, sizeof *list);
}

const char *fface_cf_kind_name(fface_cf_kind kind)
{
    static const char *const names[] = {
        [FFACE_CF_TURN] = "turnallocation", [FFACE_CF_PERFORMATIVE] = "performative",
        [FFACE_CF_THEME] = "theme",         [FFACE_CF_RHEME] = "rheme",
        [FFACE_CF_AFFECT] = "affect",       [FFACE_CF_CERTAINTY] = "certainty",
        [FFACE_CF_METACOGNITIVE] = "meta-cognitive", [FFACE_CF_BELIEF_RELATION] = "belief-relation",
        [FFACE_CF_EMPHASIS] = "emphasis",   [FFACE_CF_BOUNDARY] = "boundary",
        [FFACE_CF_PAUSE] = "pause",
    };
    if ((unsigned)kind < sizeof names / sizeof names[0] && names[kind]) return names[kind];
    return "unknown";
}
