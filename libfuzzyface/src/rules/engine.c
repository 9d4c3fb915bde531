/* The FLL rule engine's life cycle and what it says about itself: loading a file, freeing, and the
 * accessors of its variables, terms, rules and blocks.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/base.h"

int fface_engine_load(const char *path, fface_engine **engine, fface_error *err)
{
    fface_error_clear(err);
    if (!path || !engine)
        return fface_error_set(err, FFACE_EINVAL, path, 0, 0, "no path or no engine to fill");
    *engine = NULL;
    char *buf;
    size_t len;
    int rc = base_slurp(path, FFACE_FLL_MAX_BYTES, &buf, &len, err);
    if (rc)
        return rc;
    rc = fface_engine_parse(buf, len, path, engine, err);
    free(buf);
    return rc;
}

void fface_engine_free(fface_engine *engine)
{
    rules_engine_destroy(engine);
}

const char *fface_engine_name(const fface_engine *e) { return e->name; }
const char *fface_engine_description(const fface_engine *e) { return e->description ? e->description : ""; }
size_t fface_engine_input_count(const fface_engine *e) { return e->ninputs; }
size_t fface_engine_output_count(const fface_engine *e) { return e->noutputs; }

const char *fface_engine_input_name(const fface_engine *e, size_t i)
{
    return i < e->ninputs ? e->inputs[i].name : NULL;
}

const char *fface_engine_output_name(const fface_engine *e, size_t i)
{
    return i < e->noutputs ? e->outputs[i].name : NULL;
}

static long index_of(const rules_var *v, size_t n, const char *name)
{
    for (size_t i = 0; name && i < n; i++)
        if (strcmp(v[i].name, name) == 0)
            return (long)i;
    return -1;
}

long fface_engine_input_index(const fface_engine *e, const char *name)
{
    return index_of(e->inputs, e->ninputs, name);
}

long fface_engine_output_index(const fface_engine *e, const char *name)
{
    return index_of(e->outputs, e->noutputs, name);
}

static const rules_var *var_of(const fface_engine *e, bool output, size_t i)
{
    if (output)
        return i < e->noutputs ? &e->outputs[i] : NULL;
    return i < e->ninputs ? &e->inputs[i] : NULL;
}

int fface_engine_range(const fface_engine *e, bool output, size_t i, double *min, double *max)
{
    const rules_var *v = var_of(e, output, i);
    if (!v)
        return FFACE_EINVAL;
    *min = v->min;
    *max = v->max;
    return FFACE_OK;
}

size_t fface_engine_term_count(const fface_engine *e, bool output, size_t i)
{
    const rules_var *v = var_of(e, output, i);
    return v ? v->nterms : 0;
}

const char *fface_engine_term_name(const fface_engine *e, bool output, size_t i, size_t t)
{
    const rules_var *v = var_of(e, output, i);
    return v && t < v->nterms ? v->terms[t].name : NULL;
}

double fface_engine_term_membership(const fface_engine *e, bool output, size_t i, size_t t, double x)
{
    const rules_var *v = var_of(e, output, i);
    if (!v || t >= v->nterms || v->terms[t].kind == TERM_LINEAR)
        return NAN;
    return rules_term_membership(&v->terms[t], x, NULL, 0);
}

const char *fface_engine_term_class(const fface_engine *e, bool output, size_t i, size_t t)
{
    const rules_var *v = var_of(e, output, i);
    return v && t < v->nterms ? rules_term_class(v->terms[t].kind) : NULL;
}

size_t fface_engine_term_params(const fface_engine *e, bool output, size_t i, size_t t, double *params, size_t cap)
{
    const rules_var *v = var_of(e, output, i);
    if (!v || t >= v->nterms)
        return 0;
    const rules_term *term = &v->terms[t];
    bool listed = term->kind == TERM_DISCRETE || term->kind == TERM_LINEAR;
    const double *p = listed ? term->xy : term->p;
    size_t np = listed ? term->nxy : term->np, n = np + (term->has_height ? 1 : 0);
    for (size_t k = 0; k < n && k < cap; k++)
        params[k] = k < np ? p[k] : term->height;
    return n;
}

size_t fface_engine_rule_count(const fface_engine *e) { return e->nrules; }

const char *fface_engine_rule_text(const fface_engine *e, size_t r)
{
    return r < e->nrules ? e->rules[r].text : NULL;
}

long fface_engine_rule_line(const fface_engine *e, size_t r)
{
    return r < e->nrules ? e->rules[r].line : 0;
}

size_t fface_engine_rule_block(const fface_engine *e, size_t r)
{
    return r < e->nrules ? e->rules[r].block : 0;
}

size_t fface_engine_block_count(const fface_engine *e) { return e->nblocks; }

const char *fface_engine_block_name(const fface_engine *e, size_t b)
{
    return b < e->nblocks ? e->blocks[b].name : NULL;
}

bool fface_engine_rule_concludes(const fface_engine *e, size_t r, size_t output)
{
    if (r >= e->nrules)
        return false;
    for (size_t c = 0; c < e->rules[r].nconcl; c++)
        if (e->rules[r].concl[c].var == output)
            return true;
    return false;
}

static void free_var(rules_var *v)
{
    rules_grid_free(v);
    BASE_FREE(v->name, v->description);
    for (size_t t = 0; t < v->nterms; t++)
        BASE_FREE(v->terms[t].name, v->terms[t].xy);
    free(v->terms);
}

void rules_engine_destroy(fface_engine *e)
{
    if (!e)
        return;
    for (size_t i = 0; i < e->ninputs; i++)
        free_var(&e->inputs[i]);
    for (size_t i = 0; i < e->noutputs; i++)
        free_var(&e->outputs[i]);
    for (size_t b = 0; b < e->nblocks; b++) {
        BASE_FREE(e->blocks[b].name, e->blocks[b].description);
        rules_flat_free(&e->blocks[b].flat);
    }
    for (size_t r = 0; r < e->nrules; r++)
        BASE_FREE(e->rules[r].text, e->rules[r].nodes, e->rules[r].concl, e->rules[r].chain);
    BASE_FREE(e->slot_var, e->slot_tp, e->slot_term, e->inputs, e->outputs, e->blocks, e->rules, e->name,
              e->description, e->file, e);
}
