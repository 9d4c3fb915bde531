/* Rule blocks compiled into flat arrays for the evaluation (see rules_flat in rules_internal.h),
 * and the flags that let the evaluation skip what an engine does not use:
 * each rule's slots, step norms, weight and conclusions laid out contiguously, so that the inner
 * loops of activation.c read a few arrays in order instead of following each rule's structures. The
 * arrays only re-index what the parser built (rules_rule's chain and conclusions): the same
 * memberships are folded with the same norms in the same order, so the degrees are the same.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"
#include "base/base.h"

#include <math.h>
#include <stdlib.h>

void rules_flat_free(rules_flat *f)
{
    BASE_FREE(f->start, f->slot, f->step_op, f->weight, f->cstart, f->cout, f->cterm);
    *f = (rules_flat){0};
}

/* The widest chains that get a fixed width (rules_flat): the evaluation unrolls them. */
#define FLAT_MAX_WIDTH 4

/* The norm of every step after a rule's first in block b, or NORM_NONE when they differ or no
 * rule has a second step. */
static norm_kind block_op(const fface_engine *e, const rules_block *b)
{
    norm_kind op = NORM_NONE;
    bool seen = false;
    for (size_t i = 0; i < b->nrules; i++) {
        const rules_rule *r = &e->rules[b->first_rule + i];
        for (size_t s = 1; s < r->nchain; s++) {
            if (seen && r->chain[s].op != op)
                return NORM_NONE;
            op = r->chain[s].op;
            seen = true;
        }
    }
    return op;
}

/* The fixed width of block b's chains (rules_flat), or 0. */
static uint32_t block_width(const fface_engine *e, const rules_block *b, norm_kind op)
{
    size_t lo = SIZE_MAX, hi = 0;
    for (size_t i = 0; i < b->nrules; i++) {
        size_t n = e->rules[b->first_rule + i].nchain;
        lo = n < lo ? n : lo;
        hi = n > hi ? n : hi;
    }
    if (b->nrules == 0 || hi > FLAT_MAX_WIDTH)
        return 0;
    if (lo == hi || op == TNORM_MINIMUM || op == SNORM_MAXIMUM)
        return (uint32_t)hi;
    return 0;
}

/* Whether block b can be compiled, and how many slots and conclusions its arrays hold. */
static bool flat_eligible(const fface_engine *e, const rules_block *b, uint32_t width, size_t *nslots,
                          size_t *nconcl)
{
    *nslots = *nconcl = 0;
    if (b->reads_outputs)
        return false;
    for (size_t i = 0; i < b->nrules; i++) {
        const rules_rule *r = &e->rules[b->first_rule + i];
        if (!r->chain || !r->plain_conclusions)
            return false;
        *nslots += width ? width : r->nchain;
        *nconcl += r->nconcl;
    }
    /* indices are stored in 32 bits */
    return *nslots < UINT32_MAX && *nconcl < UINT32_MAX && b->nrules < UINT32_MAX;
}

static void flat_fill(const fface_engine *e, const rules_block *b, rules_flat *f)
{
    uint32_t k = 0, c = 0;
    f->unit_weights = true;
    for (size_t i = 0; i < b->nrules; i++) {
        const rules_rule *r = &e->rules[b->first_rule + i];
        f->start[i] = k;
        f->cstart[i] = c;
        f->weight[i] = r->weight;
        f->unit_weights = f->unit_weights && r->weight == 1.0;
        size_t n = f->width ? f->width : r->nchain;
        for (size_t s = 0; s < n; s++, k++) {
            size_t from = s < r->nchain ? s : r->nchain - 1; /* padding repeats the last slot */
            f->slot[k] = (uint32_t)r->chain[from].slot;
            f->step_op[k] = s == 0 ? NORM_NONE : s < r->nchain ? r->chain[s].op : f->op;
        }
        for (size_t q = 0; q < r->nconcl; q++, c++) {
            f->cout[c] = (uint32_t)r->concl[q].var;
            f->cterm[c] = (uint32_t)r->concl[q].term;
        }
    }
    f->start[b->nrules] = k;
    f->cstart[b->nrules] = c;
}

int rules_flat_build(fface_engine *e)
{
    for (size_t i = 0; i < e->ninputs; i++)
        e->lock_inputs = e->lock_inputs || e->inputs[i].lock_range;
    for (size_t j = 0; j < e->noutputs; j++) {
        rules_var *v = &e->outputs[j];
        v->const_weighted = v->enabled && v->defuzz >= DEFUZZ_WEIGHTED_AVERAGE && v->all_constant &&
                            !v->lock_previous && !v->lock_range;
        v->one_kind = v->nterms ? (int)v->terms[0].kind : -1;
        for (size_t t = 1; t < v->nterms; t++)
            if ((int)v->terms[t].kind != v->one_kind)
                v->one_kind = -1;
    }
    for (size_t bi = 0; bi < e->nblocks; bi++) {
        rules_block *b = &e->blocks[bi];
        rules_flat *f = &b->flat;
        /* rules_is_ge_num(d, v) is fuzzylite's tolerant d >= v, which holds exactly from
         * rules_tol_bound(v) on (the threshold is finite); rules_is_positive(d) is d >= macheps */
        b->act_bound = fmax(RULES_MACHEPS, rules_tol_bound(b->act_threshold));
        size_t ns, nc, nr = b->nrules;
        rules_flat_free(f);
        norm_kind op = block_op(e, b);
        uint32_t width = block_width(e, b, op);
        if (!flat_eligible(e, b, width, &ns, &nc))
            continue;
        f->op = op;
        f->width = width;
        f->start = malloc((nr + 1) * sizeof *f->start);
        f->cstart = malloc((nr + 1) * sizeof *f->cstart);
        f->weight = malloc((nr ? nr : 1) * sizeof *f->weight);
        f->slot = malloc((ns ? ns : 1) * sizeof *f->slot);
        f->step_op = malloc((ns ? ns : 1) * sizeof *f->step_op);
        f->cout = malloc((nc ? nc : 1) * sizeof *f->cout);
        f->cterm = malloc((nc ? nc : 1) * sizeof *f->cterm);
        if (!f->start || !f->cstart || !f->weight || !f->slot || !f->step_op || !f->cout || !f->cterm) {
            rules_flat_free(f);
            return FFACE_ENOMEM;
        }
        flat_fill(e, b, f);
        f->ok = true;
    }
    return FFACE_OK;
}
