/* The FLL rule engine's evaluation: workspaces, inference and the activation methods, and what the
 * last evaluation did. Inference follows fuzzylite 6.0's Engine::process step by step (rule blocks
 * in order, each rule's antecedent, its activation method, the conclusions, then every output
 * defuzzified in order) so that both give the same numbers; the quirks kept on purpose are listed
 * in rules/README.md. No allocation per evaluation.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/base.h"

/* ---- workspace ---------------------------------------------------------------------------- */

void fface_engine_workspace_free(fface_engine_workspace *ws)
{
    if (!ws)
        return;
    if (ws->act)
        for (size_t j = 0; j < ws->engine->noutputs; j++)
            free(ws->act[j]);
    BASE_FREE(ws->act, ws->nact, ws->in, ws->value, ws->previous, ws->rule_degree, ws->rule_fired, ws->stack,
              ws->heap, ws->mcache, ws->scratch, ws);
}

static void *alloc0(size_t n, size_t el)
{
    return calloc(n ? n : 1, el);
}

fface_engine_workspace *fface_engine_workspace_alloc(const fface_engine *e)
{
    fface_engine_workspace *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->engine = e;
    size_t no = e->noutputs, scratch = 0;
    ws->act = alloc0(no, sizeof *ws->act);
    ws->nact = alloc0(no, sizeof *ws->nact);
    ws->in = alloc0(e->ninputs, sizeof *ws->in);
    ws->value = alloc0(no, sizeof *ws->value);
    ws->previous = alloc0(no, sizeof *ws->previous);
    ws->rule_degree = alloc0(e->nrules, sizeof *ws->rule_degree);
    ws->rule_fired = alloc0(e->nrules, sizeof *ws->rule_fired);
    ws->stack = alloc0(e->max_depth, sizeof *ws->stack);
    ws->heap = alloc0(e->max_block_rules, sizeof *ws->heap);
    ws->mcache = alloc0(e->nslots, sizeof *ws->mcache);
    bool ok = ws->act && ws->nact && ws->in && ws->value && ws->previous && ws->rule_degree && ws->rule_fired &&
              ws->stack && ws->heap && ws->mcache;
    for (size_t j = 0; ok && j < no; j++) {
        ok = (ws->act[j] = alloc0(e->outputs[j].max_activated, sizeof **ws->act)) != NULL;
        size_t s = rules_scratch_size(&e->outputs[j]);
        if (s > scratch)
            scratch = s;
    }
    if (ok && scratch) {
        ws->nscratch = scratch;
        ok = (ws->scratch = malloc(scratch * sizeof *ws->scratch)) != NULL;
    }
    if (!ok) {
        fface_engine_workspace_free(ws);
        return NULL;
    }
    fface_engine_workspace_reset(ws);
    return ws;
}

void fface_engine_workspace_reset(fface_engine_workspace *ws)
{
    const fface_engine *e = ws->engine;
    for (size_t j = 0; j < e->noutputs; j++) {
        ws->value[j] = NAN;
        ws->previous[j] = NAN;
        ws->nact[j] = 0;
    }
    for (size_t i = 0; i < e->ninputs; i++)
        ws->in[i] = NAN;
    for (size_t r = 0; r < e->nrules; r++) {
        ws->rule_degree[r] = 0.0;
        ws->rule_fired[r] = false;
    }
}

/* ---- inference ---------------------------------------------------------------------------- */

/* Activation degree of term t in output j's aggregate so far (fuzzylite: Aggregated::activationDegree). */
static double output_degree(const fface_engine *e, const fface_engine_workspace *ws, size_t j, size_t t)
{
    const rules_var *v = &e->outputs[j];
    double result = 0.0;
    for (size_t k = 0; k < ws->nact[j]; k++)
        if (ws->act[j][k].term == t)
            result = v->aggregation != NORM_NONE ? rules_norm(v->aggregation, result, ws->act[j][k].degree)
                                                 : result + ws->act[j][k].degree;
    return result;
}

static double proposition(const fface_engine *e, const fface_engine_workspace *ws, const rules_prop *pr)
{
    const rules_var *v = pr->output ? &e->outputs[pr->var] : &e->inputs[pr->var];
    if (!v->enabled)
        return 0.0;
    size_t h = pr->nhedges;
    double result;
    if (h > 0 && pr->hedges[h - 1] == HEDGE_ANY) {
        result = rules_hedge(HEDGE_ANY, NAN);
        h--;
    } else if (pr->output) {
        result = output_degree(e, ws, pr->var, (size_t)pr->term);
    } else {
        result = ws->mcache[pr->slot];
    }
    while (h > 0)
        result = rules_hedge(pr->hedges[--h], result);
    return result;
}

static double antecedent(const fface_engine *e, fface_engine_workspace *ws, const rules_rule *r,
                         const rules_block *b)
{
    if (r->nnodes == 1)
        return proposition(e, ws, &r->nodes[0].prop);
    double *st = ws->stack;
    size_t sp = 0;
    for (size_t i = 0; i < r->nnodes; i++) {
        const rules_node *n = &r->nodes[i];
        if (n->kind == NODE_PROP) {
            st[sp++] = r->plain_antecedent ? ws->mcache[n->prop.slot] : proposition(e, ws, &n->prop);
            continue;
        }
        double right = st[--sp], left = st[--sp];
        st[sp++] = rules_norm(n->kind == NODE_AND ? b->conjunction : b->disjunction, left, right);
    }
    return st[0];
}

/* A triggered rule's conclusions with hedges: as fuzzylite's Consequent::modify, a conclusion's
 * hedges change the degree passed on to the conclusions after it. */
static void trigger_hedged(const fface_engine *e, fface_engine_workspace *ws, const rules_rule *r, double degree,
                           const rules_block *b)
{
    for (size_t c = 0; c < r->nconcl; c++) {
        const rules_prop *pr = &r->concl[c];
        if (!e->outputs[pr->var].enabled)
            continue;
        for (size_t h = pr->nhedges; h > 0; h--)
            degree = rules_hedge(pr->hedges[h - 1], degree);
        rules_activated *a = &ws->act[pr->var][ws->nact[pr->var]++];
        a->term = (size_t)pr->term;
        a->degree = degree;
        a->implication = b->implication;
    }
}

/* Rule ri of a compiled block fires with its positive degree: its conclusions, read from the
 * block's flat arrays, join the outputs' aggregates. */
static inline void trigger_flat(fface_engine_workspace *ws, size_t ri, const rules_block *b, double degree)
{
    const rules_flat *f = &b->flat;
    const size_t i = ri - b->first_rule;
    ws->rule_fired[ri] = true;
    for (uint32_t c = f->cstart[i]; c < f->cstart[i + 1]; c++) {
        uint32_t j = f->cout[c];
        rules_activated *a = &ws->act[j][ws->nact[j]++];
        a->term = f->cterm[c];
        a->degree = degree;
        a->implication = b->implication;
    }
}

/* Rule ri fires when its degree is positive: its conclusions join the outputs' aggregates. */
static void trigger_rule(const fface_engine *e, fface_engine_workspace *ws, size_t ri, const rules_block *b,
                         double degree)
{
    const rules_rule *r = &e->rules[ri];
    ws->rule_fired[ri] = true;
    if (!r->plain_conclusions) {
        trigger_hedged(e, ws, r, degree, b);
        return;
    }
    for (size_t c = 0; c < r->nconcl; c++) {
        size_t j = r->concl[c].var;
        rules_activated *a = &ws->act[j][ws->nact[j]++];
        a->term = (size_t)r->concl[c].term;
        a->degree = degree;
        a->implication = b->implication;
    }
}

/* Small enough to be inlined where it is called: the rule's own path is out of line. */
static inline void trigger(const fface_engine *e, fface_engine_workspace *ws, size_t ri, const rules_block *b)
{
    double degree = ws->rule_degree[ri];
    if (!rules_is_positive(degree))
        return;
    if (b->flat.ok)
        trigger_flat(ws, ri, b, degree);
    else
        trigger_rule(e, ws, ri, b, degree);
}

/* The norms rule bases use most, inline; the others through rules_norm. */
static inline double norm_fast(norm_kind k, double a, double b)
{
    if (k == TNORM_MINIMUM)
        return rules_op_min(a, b);
    if (k == SNORM_MAXIMUM)
        return rules_op_max(a, b);
    if (k == TNORM_ALGEBRAIC_PRODUCT)
        return a * b;
    return rules_norm(k, a, b);
}

/* The antecedent folded along its chain: the postfix program's operations in its order. */
static inline double chain_degree(const rules_rule *r, const double *m)
{
    double d = m[r->chain[0].slot];
    for (size_t k = 1; k < r->nchain; k++)
        d = norm_fast(r->chain[k].op, d, m[r->chain[k].slot]);
    return d;
}

static double activate_rule(const fface_engine *e, fface_engine_workspace *ws, size_t ri, const rules_block *b)
{
    const rules_rule *r = &e->rules[ri];
    ws->rule_fired[ri] = false;
    if (r->chain)
        return ws->rule_degree[ri] = r->weight * chain_degree(r, ws->mcache);
    if (r->simple_antecedent)
        return ws->rule_degree[ri] = r->weight * (r->input_enabled ? ws->mcache[r->nodes[0].prop.slot] : 0.0);
    return ws->rule_degree[ri] = r->weight * antecedent(e, ws, r, b);
}

/* The degrees of a compiled block, every step folded with op (a constant where inlined, so that
 * each norm gets a loop of its own); NORM_NONE reads each step's own norm. */
static inline void flat_degrees_op(const rules_flat *f, size_t n, const double *restrict m, double *restrict deg,
                                   bool *restrict fired, norm_kind op)
{
    const uint32_t *restrict start = f->start, *restrict slot = f->slot;
    for (size_t i = 0; i < n; i++) {
        uint32_t k = start[i], end = start[i + 1];
        double d = m[slot[k]];
        for (k++; k < end; k++)
            d = norm_fast(op != NORM_NONE ? op : f->step_op[k], d, m[slot[k]]);
        deg[i] = f->unit_weights ? d : f->weight[i] * d;
        fired[i] = false;
    }
}

/* The degrees of a compiled block of fixed width W (a constant where inlined: the fold is
 * unrolled), every step folded with op. */
static inline void flat_degrees_fixed(const rules_flat *f, size_t n, const double *restrict m, double *restrict deg,
                                      bool *restrict fired, norm_kind op, uint32_t w, bool unit)
{
    const uint32_t *restrict slot = f->slot;
    const double *restrict weight = f->weight;
    for (size_t i = 0; i < n; i++, slot += w) {
        double d = m[slot[0]];
        for (uint32_t k = 1; k < w; k++)
            d = norm_fast(op, d, m[slot[k]]);
        deg[i] = unit ? d : weight[i] * d;
        fired[i] = false;
    }
}

static void flat_degrees_any(const rules_flat *f, size_t n, const double *m, double *deg, bool *fired);

/* flat_degrees_fixed with the width, the norm and the weights' test as constants: one loop each
 * for the shapes rule bases have most (a width of 1, 2 or 3 folded with Minimum). */
static void flat_degrees(const rules_flat *f, size_t n, const double *m, double *deg, bool *fired)
{
    bool unit = f->unit_weights, min = f->op == TNORM_MINIMUM;
    if (f->width == 1 && unit)
        flat_degrees_fixed(f, n, m, deg, fired, NORM_NONE, 1, true);
    else if (f->width == 1)
        flat_degrees_fixed(f, n, m, deg, fired, NORM_NONE, 1, false);
    else if (f->width == 2 && min && unit)
        flat_degrees_fixed(f, n, m, deg, fired, TNORM_MINIMUM, 2, true);
    else if (f->width == 2 && min)
        flat_degrees_fixed(f, n, m, deg, fired, TNORM_MINIMUM, 2, false);
    else if (f->width == 3 && min && unit)
        flat_degrees_fixed(f, n, m, deg, fired, TNORM_MINIMUM, 3, true);
    else if (f->width == 3 && min)
        flat_degrees_fixed(f, n, m, deg, fired, TNORM_MINIMUM, 3, false);
    else
        flat_degrees_any(f, n, m, deg, fired);
}

static void flat_degrees_any(const rules_flat *f, size_t n, const double *m, double *deg, bool *fired)
{
    switch (f->op) {
    case TNORM_MINIMUM: flat_degrees_op(f, n, m, deg, fired, TNORM_MINIMUM); break;
    case SNORM_MAXIMUM: flat_degrees_op(f, n, m, deg, fired, SNORM_MAXIMUM); break;
    case TNORM_ALGEBRAIC_PRODUCT: flat_degrees_op(f, n, m, deg, fired, TNORM_ALGEBRAIC_PRODUCT); break;
    default: flat_degrees_op(f, n, m, deg, fired, NORM_NONE); break;
    }
}

/* Every rule's degree in one loop, chains inline: valid when the block reads no output (then
 * no trigger can change a degree computed after it). */
static void block_degrees(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    const rules_rule *r = &e->rules[b->first_rule];
    double *deg = ws->rule_degree + b->first_rule;
    if (b->flat.ok) { /* the flags are cleared in the same loop */
        flat_degrees(&b->flat, b->nrules, ws->mcache, deg, ws->rule_fired + b->first_rule);
        return;
    }
    memset(ws->rule_fired + b->first_rule, 0, b->nrules * sizeof *ws->rule_fired);
    for (size_t i = 0; i < b->nrules; i++)
        deg[i] = r[i].chain ? r[i].weight * chain_degree(&r[i], ws->mcache) : activate_rule(e, ws, b->first_rule + i, b);
}

/* The degree of rule ri of block b, computed now unless block_degrees did. */
static inline double degree_of(const fface_engine *e, fface_engine_workspace *ws, size_t ri, const rules_block *b)
{
    return b->reads_outputs ? activate_rule(e, ws, ri, b) : ws->rule_degree[ri];
}

/* std::priority_queue as libstdc++ implements it, so that ties between equal degrees resolve in
 * the order fuzzylite's Highest and Lowest see them. before(a, b) is the queue's comparator. */
static bool before(const fface_engine_workspace *ws, bool highest, size_t a, size_t b)
{
    return highest ? ws->rule_degree[a] < ws->rule_degree[b] : ws->rule_degree[a] > ws->rule_degree[b];
}

static void heap_sift_up(const fface_engine_workspace *ws, bool hi, size_t *h, size_t hole, size_t top, size_t v)
{
    while (hole > top && before(ws, hi, h[(hole - 1) / 2], v)) {
        h[hole] = h[(hole - 1) / 2];
        hole = (hole - 1) / 2;
    }
    h[hole] = v;
}

static size_t heap_pop(const fface_engine_workspace *ws, bool hi, size_t *h, size_t len)
{
    size_t top = h[0];
    if (len < 2)
        return top;
    size_t n = len - 1, v = h[n], hole = 0, second = 0;
    h[n] = top;
    while (n > 0 && second < (n - 1) / 2) {
        second = 2 * (second + 1);
        if (before(ws, hi, h[second], h[second - 1]))
            second--;
        h[hole] = h[second];
        hole = second;
    }
    if ((n & 1) == 0 && n >= 2 && second == (n - 2) / 2) {
        second = 2 * (second + 1);
        h[hole] = h[second - 1];
        hole = second - 1;
    }
    heap_sift_up(ws, hi, h, hole, 0, v);
    return top;
}

/* Highest 1 / Lowest 1: after pushes only, the queue's top is the first rule (in file order) of
 * the extreme degree, since a pushed rule climbs past a parent only when strictly before it. So
 * one scan gives the rule the queue would, ties included. */
/* Highest 1 on a block whose degrees are all computed: the same scan, in which a degree is
 * taken when above the best so far, the best starting just below macheps (d > that bound is
 * d >= macheps, which is rules_is_positive, for the first rule taken; NaN is never taken). */
static void activate_highest_one(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    const double *deg = ws->rule_degree + b->first_rule;
    const size_t n = b->nrules;
    size_t best = n;
    double bd = nextafter(RULES_MACHEPS, 0.0);
    for (size_t i = 0; i < n; i++) {
        bool take = deg[i] > bd;
        best = take ? i : best;
        bd = take ? deg[i] : bd;
    }
    if (best < n)
        trigger(e, ws, b->first_rule + best, b);
}

static void activate_one(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    if (b->activation == ACT_HIGHEST && !b->reads_outputs) {
        activate_highest_one(e, ws, b);
        return;
    }
    /* the scan as data flow, not branches (which rule is the extreme one varies from input to
     * input): best holds the first rule until a rule is taken */
    bool hi = b->activation == ACT_HIGHEST, none = true;
    size_t best = b->first_rule;
    double bd = 0.0;
    for (size_t ri = b->first_rule; ri < b->first_rule + b->nrules; ri++) {
        double d = degree_of(e, ws, ri, b);
        bool take = rules_is_positive(d) & (none | (hi ? bd < d : bd > d));
        best = take ? ri : best;
        bd = take ? d : bd;
        none = none & !take;
    }
    if (!none)
        trigger(e, ws, best, b);
}

static void activate_ranked(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    bool hi = b->activation == ACT_HIGHEST;
    size_t len = 0;
    if (b->act_count == 1) {
        activate_one(e, ws, b);
        return;
    }
    for (size_t i = 0; i < b->nrules; i++) {
        size_t ri = b->first_rule + i;
        if (rules_is_positive(degree_of(e, ws, ri, b))) {
            ws->heap[len] = ri;
            heap_sift_up(ws, hi, ws->heap, len, 0, ri);
            len++;
        }
    }
    for (int k = 0; len > 0 && k < b->act_count; k++) {
        trigger(e, ws, ws->heap[0], b);
        heap_pop(ws, hi, ws->heap, len--);
    }
}

static bool threshold_passes(const rules_block *b, double d)
{
    double t = b->act_threshold;
    switch (b->act_cmp) {
    case CMP_LT: return rules_is_lt(d, t);
    case CMP_LE: return rules_is_le(d, t);
    case CMP_EQ: return rules_is_eq(d, t);
    case CMP_NE: return !rules_is_eq(d, t);
    case CMP_GE: return rules_is_ge(d, t);
    default: return rules_is_gt(d, t);
    }
}

/* First 1 / Last 1 on a block that reads no output (every degree is computed already): the
 * first rule in scan order whose degree is positive and at least the threshold (within macheps)
 * fires, and nothing after it. This is activate_block's general scan stopped at its first trigger,
 * with the same tests in the same order, so the same rule fires; only the per-rule dispatch on
 * the activation kind is gone. */
static void activate_first_one(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    const double *deg = ws->rule_degree + b->first_rule;
    const double lo = b->act_bound;
    const size_t n = b->nrules;
    /* the scan as data flow, not a loop exit (where the first passing rule lies varies from
     * input to input): scanned the other way round, the last passing rule seen is the first */
    size_t k = n;
    if (b->activation == ACT_LAST) {
        for (size_t i = 0; i < n; i++)
            k = deg[i] >= lo ? i : k;
    } else {
        for (size_t i = n; i-- > 0;)
            k = deg[i] >= lo ? i : k;
    }
    if (k < n)
        trigger(e, ws, b->first_rule + k, b);
}

static void activate_block(const fface_engine *e, fface_engine_workspace *ws, const rules_block *b)
{
    if (b->activation == ACT_HIGHEST || b->activation == ACT_LOWEST) {
        activate_ranked(e, ws, b);
        return;
    }
    if (b->activation == ACT_GENERAL && b->flat.ok) {
        for (size_t ri = b->first_rule; ri < b->first_rule + b->nrules; ri++)
            if (rules_is_positive(ws->rule_degree[ri]))
                trigger_flat(ws, ri, b, ws->rule_degree[ri]);
        return;
    }
    if (b->activation == ACT_GENERAL) {
        for (size_t ri = b->first_rule; ri < b->first_rule + b->nrules; ri++) {
            degree_of(e, ws, ri, b);
            trigger(e, ws, ri, b);
        }
        return;
    }
    if ((b->activation == ACT_FIRST || b->activation == ACT_LAST) && b->act_count == 1 && !b->reads_outputs) {
        activate_first_one(e, ws, b);
        return;
    }
    int activated = 0;
    for (size_t i = 0; i < b->nrules; i++) {
        /* First/Last trigger nothing more once act_count rules fired: when the degrees are all
         * computed already, the rest of the scan can be skipped */
        if (activated == b->act_count && !b->reads_outputs &&
            (b->activation == ACT_FIRST || b->activation == ACT_LAST))
            break;
        size_t ri = b->activation == ACT_LAST ? b->first_rule + b->nrules - 1 - i : b->first_rule + i;
        double d = degree_of(e, ws, ri, b);
        if (b->activation == ACT_GENERAL || (b->activation == ACT_THRESHOLD && threshold_passes(b, d))) {
            trigger(e, ws, ri, b);
        } else if ((b->activation == ACT_FIRST || b->activation == ACT_LAST) && activated < b->act_count &&
                   rules_is_positive(d) && rules_is_ge_num(d, b->act_threshold)) {
            trigger(e, ws, ri, b);
            activated++;
        }
    }
}

static double bound(double x, double min, double max)
{
    if (x > max)
        return max;
    if (x < min)
        return min;
    return x;
}

/* rules_weighted when every term is Constant: z is the term's value. */
static inline double weighted_constants(const rules_var *out, const rules_activated *act, size_t nact)
{
    double sum = 0.0, weights = 0.0;
    for (size_t i = 0; i < nact; i++) {
        double w = act[i].degree;
        sum += w * out->terms[act[i].term].p[0];
        weights += w;
    }
    return out->defuzz == DEFUZZ_WEIGHTED_AVERAGE ? sum / weights : sum;
}

/* rules_weighted's Tsukamoto sum with the class of the terms fixed (a constant where inlined),
 * for an output whose terms share one class: the same operations in the same order. */
static inline double weighted_tsukamoto_kind(const rules_var *out, const rules_activated *act, size_t nact,
                                             const double *inputs, size_t ninputs, term_kind k)
{
    double sum = 0.0, weights = 0.0;
    for (size_t i = 0; i < nact; i++) {
        const rules_term *t = &out->terms[act[i].term];
        double w = act[i].degree, z;
        switch (k) {
        case TERM_CONSTANT: z = t->p[0]; break;
        case TERM_RAMP: z = (t->p[1] - t->p[0]) / (1.0 - 0.0) * (w - 0.0) + t->p[0]; break;
        case TERM_SSHAPE: case TERM_ZSHAPE: z = rules_shape_tsukamoto(t, w); break;
        case TERM_SIGMOID: z = rules_sigmoid_tsukamoto(t, w, out->min, out->max); break;
        default: z = rules_tsukamoto_fast(t, w, out->min, out->max, inputs, ninputs); break;
        }
        sum += w * z;
        weights += w;
    }
    return out->defuzz == DEFUZZ_WEIGHTED_AVERAGE ? sum / weights : sum;
}

static double weighted_tsukamoto(const rules_var *out, const rules_activated *act, size_t nact,
                                 const double *inputs, size_t ninputs)
{
    switch (out->one_kind) {
    case TERM_RAMP: return weighted_tsukamoto_kind(out, act, nact, inputs, ninputs, TERM_RAMP);
    case TERM_SSHAPE: return weighted_tsukamoto_kind(out, act, nact, inputs, ninputs, TERM_SSHAPE);
    case TERM_ZSHAPE: return weighted_tsukamoto_kind(out, act, nact, inputs, ninputs, TERM_ZSHAPE);
    case TERM_SIGMOID: return weighted_tsukamoto_kind(out, act, nact, inputs, ninputs, TERM_SIGMOID);
    case TERM_CONCAVE: return weighted_tsukamoto_kind(out, act, nact, inputs, ninputs, TERM_CONCAVE);
    default: return rules_weighted(out, act, nact, inputs, ninputs);
    }
}

static void defuzzify_output(const fface_engine *e, fface_engine_workspace *ws, size_t j)
{
    const rules_var *v = &e->outputs[j];
    if (!v->enabled)
        return;
    /* the last finite value is read only by lock-previous */
    if (v->lock_previous && isfinite(ws->value[j]))
        ws->previous[j] = ws->value[j];
    double result;
    if (ws->nact[j] > 0 && v->defuzz >= DEFUZZ_WEIGHTED_AVERAGE && v->all_constant)
        result = weighted_constants(v, ws->act[j], ws->nact[j]);
    else if (ws->nact[j] > 0 && v->defuzz >= DEFUZZ_WEIGHTED_AVERAGE && v->wtype != WEIGHTED_TAKAGI_SUGENO &&
             v->one_kind >= 0)
        result = weighted_tsukamoto(v, ws->act[j], ws->nact[j], ws->in, e->ninputs);
    else if (ws->nact[j] > 0 && v->defuzz >= DEFUZZ_WEIGHTED_AVERAGE)
        result = rules_weighted(v, ws->act[j], ws->nact[j], ws->in, e->ninputs);
    else if (ws->nact[j] > 0)
        result = rules_defuzzify(v, ws->act[j], ws->nact[j], ws->in, e->ninputs, ws->scratch, ws->nscratch);
    else if (v->lock_previous && !isnan(ws->previous[j]))
        result = ws->previous[j];
    else
        result = v->default_value;
    ws->value[j] = v->lock_range ? bound(result, v->min, v->max) : result;
}

/* Every membership an antecedent reads, once, class by class (the inputs are finite here, so
 * the piecewise-linear functions need no NaN test). */
static void memberships(const fface_engine *e, fface_engine_workspace *ws)
{
    const rules_term *const *tp = e->slot_tp;
    const size_t *var = e->slot_var;
    const double *in = ws->in;
    double *m = ws->mcache;
    size_t s = 0;
    for (; s < e->slot_end[TERM_TRIANGLE]; s++)
        m[s] = rules_triangle_finite(tp[s], in[var[s]]);
    for (; s < e->slot_end[TERM_TRAPEZOID]; s++)
        m[s] = rules_trapezoid_finite(tp[s], in[var[s]]);
    for (; s < e->slot_end[TERM_RECTANGLE]; s++)
        m[s] = rules_rectangle(tp[s], in[var[s]]);
    for (; s < e->slot_end[TERM_RAMP]; s++)
        m[s] = rules_ramp(tp[s], in[var[s]]);
    for (; s < e->slot_end[TERM_LINEAR]; s++)
        m[s] = rules_term_membership(tp[s], in[var[s]], in, e->ninputs);
    for (; s < e->slot_end[TERM_GAUSSIAN]; s++)
        m[s] = rules_gaussian(tp[s], in[var[s]]);
    for (; s < e->slot_end[TERM_BELL]; s++)
        m[s] = rules_bell(tp[s], in[var[s]]);
    for (; s < e->nslots; s++)
        m[s] = rules_term_membership(tp[s], in[var[s]], in, e->ninputs);
}

int fface_engine_eval(const fface_engine *e, const double *inputs, double *outputs, fface_engine_workspace *ws,
                      fface_error *err)
{
    if (!e || !inputs || !outputs || !ws || ws->engine != e)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "engine, inputs, outputs and a workspace of this engine are needed");
    /* one test for all the inputs (they are finite but in a bad call) */
    bool finite = true;
    for (size_t i = 0; i < e->ninputs; i++)
        finite = finite & (fabs(inputs[i]) <= DBL_MAX);
    for (size_t i = 0; !finite && i < e->ninputs; i++)
        if (!isfinite(inputs[i]))
            return fface_error_set(err, FFACE_EINVAL, e->file, 0, 0, "input '%s' is %g: expected a finite number",
                                   e->inputs[i].name, inputs[i]);
    if (e->lock_inputs)
        for (size_t i = 0; i < e->ninputs; i++) {
            const rules_var *v = &e->inputs[i];
            ws->in[i] = v->lock_range ? bound(inputs[i], v->min, v->max) : inputs[i];
        }
    else
        memcpy(ws->in, inputs, e->ninputs * sizeof *ws->in);
    /* every membership an antecedent reads, once */
    memberships(e, ws);
    for (size_t j = 0; j < e->noutputs; j++)
        ws->nact[j] = 0;
    /* activate_rule sets the degree and clears the flag of every rule of an enabled block */
    for (size_t b = 0; b < e->nblocks; b++) {
        const rules_block *bl = &e->blocks[b];
        if (bl->nrules == 0)
            continue;   /* nothing to activate; the rule arrays may be NULL (no NULL + 0) */
        if (bl->enabled) {
            if (!bl->reads_outputs)
                block_degrees(e, ws, bl);
            activate_block(e, ws, bl);
            continue;
        }
        for (size_t r = bl->first_rule; r < bl->first_rule + bl->nrules; r++) {
            ws->rule_degree[r] = 0.0;
            ws->rule_fired[r] = false;
        }
    }
    for (size_t j = 0; j < e->noutputs; j++) {
        if (e->outputs[j].const_weighted && ws->nact[j] > 0)
            ws->value[j] = weighted_constants(&e->outputs[j], ws->act[j], ws->nact[j]);
        else
            defuzzify_output(e, ws, j);
        outputs[j] = ws->value[j];
    }
    return FFACE_OK;
}

/* ---- what the last evaluation did --------------------------------------------------------- */

double fface_engine_rule_activation(const fface_engine_workspace *ws, size_t r)
{
    return r < ws->engine->nrules ? ws->rule_degree[r] : NAN;
}

bool fface_engine_rule_fired(const fface_engine_workspace *ws, size_t r)
{
    return r < ws->engine->nrules && ws->rule_fired[r];
}

double fface_engine_input_value(const fface_engine_workspace *ws, size_t i)
{
    return i < ws->engine->ninputs ? ws->in[i] : NAN;
}

double fface_engine_output_term_degree(const fface_engine_workspace *ws, size_t j, size_t t)
{
    const fface_engine *e = ws->engine;
    if (j >= e->noutputs || t >= e->outputs[j].nterms)
        return NAN;
    return output_degree(e, ws, j, t);
}

double fface_engine_output_membership(const fface_engine_workspace *ws, size_t j, double x)
{
    const fface_engine *e = ws->engine;
    if (j >= e->noutputs || e->outputs[j].aggregation == NORM_NONE)
        return NAN;
    return rules_aggregate_membership(&e->outputs[j], ws->act[j], ws->nact[j], x, ws->in, e->ninputs);
}
