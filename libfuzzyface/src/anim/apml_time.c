/* Timing of an APML document's communicative functions against its speech (fface_speech_time):
 * from tags over word spans to the fface_cf_list of cf.h.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/speech.h"

#include <stdlib.h>
#include <string.h>

typedef struct sorted_cf {
    fface_cf cf;
    size_t order;    /* document order, the last sort key */
} sorted_cf;

/* Start and end of a tag: its words, or the point after the word before it. */
static void tag_span(const fface_apml_doc *doc, const fface_speech *sp, const fface_apml_tag *t, double *start,
                     double *end)
{
    double before = t->first > 0 ? sp->word_end[t->first - 1] : 0;
    if (t->elem == FFACE_APML_PAUSE) {
        *start = before;
        *end = t->first < doc->nwords ? sp->word_start[t->first] : sp->duration;
    } else if (t->first < t->end) {
        *start = sp->word_start[t->first];
        *end = sp->word_end[t->end - 1];
    } else {
        *start = *end = before;
    }
    if (*end < *start) *end = *start;
}

/* Expressivity of tag k: base, the document's, then every enclosing tag's and its own. The
 * attributes were checked by the reader, so parsing cannot fail here. */
static fface_expressivity tag_expressivity(const fface_apml_doc *doc, size_t k, fface_expressivity doc_expr)
{
    long chain[64];
    int n = 0;
    for (long p = (long)k; p >= 0 && n < 64; p = doc->tags[p].parent) chain[n++] = p;
    fface_expressivity e = doc_expr;
    for (int i = n - 1; i >= 0; i--)
        if (doc->tags[chain[i]].expressivity[0]) fface_expressivity_parse(doc->tags[chain[i]].expressivity, &e, NULL);
    return e;
}

static fface_cf make_cf(fface_cf_kind kind, const char *type, const fface_apml_tag *t, double start, double end,
                        fface_expressivity e)
{
    fface_cf cf = {.kind = kind, .start = start, .end = end, .accent = start, .expr = e, .depth = t->depth,
                   .line = t->line, .intensity = t->intensity};
    snprintf(cf.type, sizeof cf.type, "%s", type);
    return cf;
}

/* The functions of one tag (a theme/rheme gives one per function attribute besides its own). */
static size_t tag_functions(const fface_apml_tag *t, double s, double e, fface_expressivity x, const fface_speech *sp,
                            fface_cf *out)
{
    size_t n = 0;
    switch (t->elem) {
    case FFACE_APML_TURNALLOCATION: out[n++] = make_cf(FFACE_CF_TURN, t->type, t, s, e, x); break;
    case FFACE_APML_PERFORMATIVE: out[n++] = make_cf(FFACE_CF_PERFORMATIVE, t->type, t, s, e, x); break;
    case FFACE_APML_THEME:
    case FFACE_APML_RHEME:
        out[n++] = make_cf(t->elem == FFACE_APML_THEME ? FFACE_CF_THEME : FFACE_CF_RHEME, "", t, s, e, x);
        if (t->affect[0]) out[n++] = make_cf(FFACE_CF_AFFECT, t->affect, t, s, e, x);
        if (t->belief_relation[0]) out[n++] = make_cf(FFACE_CF_BELIEF_RELATION, t->belief_relation, t, s, e, x);
        if (t->certainty[0]) out[n++] = make_cf(FFACE_CF_CERTAINTY, t->certainty, t, s, e, x);
        if (t->metacognitive[0]) out[n++] = make_cf(FFACE_CF_METACOGNITIVE, t->metacognitive, t, s, e, x);
        break;
    case FFACE_APML_EMPHASIS:
        out[n] = make_cf(FFACE_CF_EMPHASIS, t->pitchaccent, t, s, e, x);
        out[n].level = t->level;
        if (t->first < t->end) out[n].accent = sp->word_accent[t->first];
        snprintf(out[n].deictic, sizeof out[n].deictic, "%s", t->deictic);
        snprintf(out[n].adjectival, sizeof out[n].adjectival, "%s", t->adjectival);
        n++;
        break;
    case FFACE_APML_BOUNDARY: out[n++] = make_cf(FFACE_CF_BOUNDARY, t->type, t, s, s, x); break;
    case FFACE_APML_PAUSE: out[n++] = make_cf(FFACE_CF_PAUSE, "", t, s, e, x); break;
    }
    return n;
}

static int cmp_cf(const void *pa, const void *pb)
{
    const sorted_cf *a = pa, *b = pb;
    if (a->cf.start != b->cf.start) return a->cf.start < b->cf.start ? -1 : 1;
    if (a->cf.depth != b->cf.depth) return a->cf.depth < b->cf.depth ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

int fface_speech_time(const fface_apml_doc *doc, const fface_speech *sp, const fface_expressivity *base,
                      fface_cf_list *out, fface_error *err)
{
    memset(out, 0, sizeof *out);
    if (sp->nwords != doc->nwords)
        return fface_error_set(err, FFACE_EINVAL, doc->name, 0, 0, "the speech has %zu words, the document %zu",
                               sp->nwords, doc->nwords);
    fface_expressivity doc_expr = base ? *base : fface_expressivity_neutral();
    int rc = fface_expressivity_check(&doc_expr, err);
    if (rc) return rc;
    if (doc->expressivity[0]) fface_expressivity_parse(doc->expressivity, &doc_expr, NULL);
    /* At most five functions per tag (a theme with all four function attributes). */
    sorted_cf *all = malloc((doc->ntags ? doc->ntags : 1) * 5 * sizeof *all);
    if (!all) return fface_error_set(err, FFACE_ENOMEM, doc->name, 0, 0, "out of memory");
    size_t n = 0;
    for (size_t k = 0; k < doc->ntags; k++) {
        double s, e;
        tag_span(doc, sp, &doc->tags[k], &s, &e);
        fface_cf cfs[5];
        size_t m = tag_functions(&doc->tags[k], s, e, tag_expressivity(doc, k, doc_expr), sp, cfs);
        for (size_t i = 0; i < m; i++, n++) all[n] = (sorted_cf){.cf = cfs[i], .order = n};
    }
    qsort(all, n, sizeof *all, cmp_cf);
    out->items = malloc((n ? n : 1) * sizeof *out->items);
    if (!out->items) {
        free(all);
        return fface_error_set(err, FFACE_ENOMEM, doc->name, 0, 0, "out of memory");
    }
    for (size_t i = 0; i < n; i++) out->items[i] = all[i].cf;
    free(all);
    out->n = n;
    out->duration = sp->duration;
    out->speaker = doc->nwords > 0;
    snprintf(out->lang, sizeof out->lang, "%s", doc->lang);
    return FFACE_OK;
}
