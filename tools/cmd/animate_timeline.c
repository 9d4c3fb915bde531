/* The JSON timeline of `fuzzyface animate`: words, phonemes, timed communicative functions, the head
 * moves with their keyframes, the gaze intervals and the expressions shown, all in seconds.
 * Written a piece at a time: the long arrays (one element per word, phoneme, function, move, key,
 * interval) are built and dumped an element at a time, in jansson's own layout (JSON_INDENT(1)), so
 * the file is the one json_dumpf gives of the whole tree without the tree being held.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "cmd/animate_timeline.h"

#include <jansson.h>

#define FLAGS (JSON_INDENT(1) | JSON_REAL_PRECISION(10) | JSON_ENCODE_ANY)

/* ==== jansson's indented layout, a piece at a time ==== */

typedef struct jw {
    FILE *fp;
    int depth;
    size_t count[16];   /* members or elements written at each open level */
    int failed;
} jw;

static void jw_newline(jw *w)
{
    fputc('\n', w->fp);
    for (int i = 0; i < w->depth; i++) fputc(' ', w->fp);
}

static void jw_open(jw *w, char c)
{
    fputc(c, w->fp);
    if (w->depth + 1 >= 16) w->failed = 1;
    else w->count[++w->depth] = 0;
}

static void jw_close(jw *w, char c)
{
    size_t n = w->count[w->depth--];
    if (n) jw_newline(w);
    fputc(c, w->fp);
}

/* Before an element of an array, or a member of an object. */
static void jw_next(jw *w)
{
    if (w->count[w->depth]++) fputc(',', w->fp);
    jw_newline(w);
}

/* A value dumped by jansson, indented as deep as it sits; v is stolen (NULL: out of memory). */
static void jw_value(jw *w, json_t *v)
{
    char *text = v ? json_dumps(v, FLAGS) : NULL;
    json_decref(v);
    if (!text) {
        w->failed = 1;
        return;
    }
    for (const char *c = text; *c; c++) {
        if (*c == '\n') jw_newline(w);   /* strings carry their line breaks escaped: these are layout */
        else fputc(*c, w->fp);
    }
    free(text);
}

static void jw_key(jw *w, const char *key)
{
    jw_next(w);
    jw_value(w, json_string(key));
    fputs(": ", w->fp);
}

static void jw_member(jw *w, const char *key, json_t *v)
{
    jw_key(w, key);
    jw_value(w, v);
}

/* An array of n elements, element(from, i) making the i-th (NULL: out of memory). */
static void jw_array(jw *w, const void *from, size_t n, json_t *(*element)(const void *from, size_t i))
{
    jw_open(w, '[');
    for (size_t i = 0; i < n; i++) {
        jw_next(w);
        jw_value(w, element(from, i));
    }
    jw_close(w, ']');
}

static json_t *word_json(const void *from, size_t i)
{
    const animate_timeline *t = from;
    const fface_speech *sp = t->speech;
    return json_pack("{s:s, s:f, s:f, s:f}", "text", t->doc->words[i].text, "start", sp->word_start[i], "end",
                     sp->word_end[i], "accent", sp->word_accent[i]);
}

static json_t *phoneme_json(const void *from, size_t i)
{
    const fface_phoneme *ph = &((const fface_speech *)from)->phonemes[i];
    return json_pack("[s, f, f]", ph->name, ph->start, ph->end);
}

static json_t *expressivity_json(const fface_expressivity *e)
{
    return json_pack("{s:f, s:f, s:f, s:f, s:f, s:f}", "OAC", e->oac, "SPC", e->spc, "TMP", e->tmp, "FLD", e->fld,
                     "PWR", e->pwr, "REP", e->rep);
}

static json_t *function_json(const void *from, size_t i)
{
    const fface_cf *cf = &((const fface_cf_list *)from)->items[i];
    json_t *o = json_pack("{s:s, s:s, s:f, s:f, s:I, s:i, s:o}", "kind", fface_cf_kind_name(cf->kind), "type", cf->type,
                          "start", cf->start, "end", cf->end, "line", (json_int_t)cf->line, "depth", cf->depth,
                          "expressivity", expressivity_json(&cf->expr));
    if (o && cf->kind == FFACE_CF_EMPHASIS) {
        static const char *const levels[] = {"none", "weak", "medium", "strong"};
        json_object_set_new(o, "accent", json_real(cf->accent));
        json_object_set_new(o, "level", json_string(levels[cf->level & 3]));
        if (cf->deictic[0]) json_object_set_new(o, "deictic", json_string(cf->deictic));
        if (cf->adjectival[0]) json_object_set_new(o, "adjectival", json_string(cf->adjectival));
    }
    return o;
}

static const char *role_name(int role)
{
    return role == FFACE_KEY_REST ? "rest" : role == FFACE_KEY_SETTLE ? "settle" : "target";
}

/* The keys of a track: channel slots[c] of each key is FAP faps[c]. */
static void keys_json(jw *w, const fface_keytrack *tr, const int *faps, const int *slots, size_t nfaps)
{
    jw_open(w, '[');
    for (size_t i = 0; i < tr->n; i++) {
        const fface_key *k = &tr->key[i];
        json_t *values = json_object();
        for (size_t c = 0; values && c < nfaps; c++) {
            char name[8];
            snprintf(name, sizeof name, "%d", faps[c]);
            json_object_set_new(values, name, json_real(tr->v[i * tr->dim + (size_t)slots[c]]));
        }
        jw_next(w);
        jw_value(w, values ? json_pack("{s:f, s:s, s:i, s:[f, f, f], s:o}", "t", k->t, "role", role_name(k->role),
                                       "owner", k->owner, "tcb", k->tcb.tension, k->tcb.continuity, k->tcb.bias,
                                       "faps", values)
                           : NULL);
    }
    jw_close(w, ']');
}

/* The members a head and a face plan both end with: their keys, then what the coarticulation and
 * the OAC threshold dropped. */
static void plan_keys_json(jw *w, const fface_keytrack *tr, const int *faps, const int *slots, size_t nfaps,
                           size_t deleted, size_t dropped_oac)
{
    jw_key(w, "keys");
    keys_json(w, tr, faps, slots, nfaps);
    jw_member(w, "deleted_by_coarticulation", json_integer((json_int_t)deleted));
    jw_member(w, "dropped_oac", json_integer((json_int_t)dropped_oac));
}

static json_t *move_json(const void *from, size_t i)
{
    const fface_head_move *m = &((const fface_head_plan *)from)->move[i];
    return json_pack("{s:s, s:I, s:I, s:f, s:f, s:f, s:i, s:f, s:f, s:b, s:b}", "movement", m->movement, "function",
                     (json_int_t)m->cf, "line", (json_int_t)m->line, "start", m->start, "end", m->end, "activation",
                     m->activation, "cycles", m->cycles, "amplitude", m->amplitude, "speed", m->speed, "joined_prev",
                     m->joined_prev, "joined_next", m->joined_next);
}

static void head_json(jw *w, const fface_head_plan *h)
{
    jw_open(w, '{');
    jw_key(w, "moves");
    jw_array(w, h, h->n, move_json);
    static const int faps[3] = {48, 49, 50}, slots[3] = {0, 1, 2};
    plan_keys_json(w, h->track, faps, slots, 3, h->deleted, h->dropped_oac);
    jw_member(w, "dropped_overlap", json_integer((json_int_t)h->dropped_overlap));
    jw_member(w, "corrected", json_integer((json_int_t)h->corrected));
    jw_close(w, '}');
}

static json_t *interval_json(const void *from, size_t i)
{
    const fface_gaze_interval *iv = &((const fface_gaze_plan *)from)->iv[i];
    json_t *o = json_pack("{s:s, s:f, s:f}", "state", iv->state == FFACE_GAZE_LOOKAT ? "LookAt" : "LookAway", "start",
                          iv->start, "end", iv->end);
    if (o && iv->state != FFACE_GAZE_LOOKAT) {
        json_object_set_new(o, "region", json_string(fface_gaze_region_name(iv->region)));
        json_object_set_new(o, "yaw", json_real(iv->yaw));
        json_object_set_new(o, "pitch", json_real(iv->pitch));
        json_object_set_new(o, "function", json_integer(iv->cf));
    }
    return o;
}

static json_t *show_json(const void *from, size_t i)
{
    const fface_affect_show *s = &((const fface_affect_plan *)from)->show[i];
    return json_pack("{s:s, s:I, s:I, s:f, s:f, s:f, s:f, s:f, s:f, s:f, s:b, s:b}", "affect", s->name, "function",
                     (json_int_t)s->cf, "line", (json_int_t)s->line, "start", s->start, "attack", s->attack, "decay",
                     s->decay, "sustain", s->sustain, "release", s->release, "activation", s->activation, "amplitude",
                     s->amplitude, "joined_prev", s->joined_prev, "joined_next", s->joined_next);
}

static void face_json(jw *w, const fface_affect_plan *f)
{
    jw_open(w, '{');
    jw_key(w, "expressions");
    jw_array(w, f, f->n, show_json);
    int faps[FFACE_NFAPS];
    size_t n = 0;
    for (int k = 1; k <= FFACE_NFAPS; k++)
        if (f->used[k]) faps[n++] = k;
    plan_keys_json(w, f->track, faps, faps, n, f->deleted, f->dropped_oac);
    jw_member(w, "dropped_empty", json_integer((json_int_t)f->dropped_empty));
    jw_close(w, '}');
}

int animate_timeline_write(FILE *fp, const animate_timeline *t)
{
    const fface_plan *p = t->plan;
    jw w = {.fp = fp};
    jw_open(&w, '{');
    jw_member(&w, "input", json_string(t->input));
    jw_member(&w, "lang", json_string(t->cfs->lang));
    jw_member(&w, "voice", json_string(t->speech->voice));
    jw_member(&w, "duration", json_real(t->speech->duration));
    jw_member(&w, "fps", json_real(t->fps));
    jw_member(&w, "frames", json_integer((json_int_t)(p ? p->nframes : t->frames)));
    jw_member(&w, "seed", json_integer((json_int_t)t->seed));
    jw_member(&w, "sample_rate", json_integer(t->speech->rate));
    jw_key(&w, "words");
    jw_array(&w, t, t->doc->nwords, word_json);
    jw_key(&w, "phonemes");
    jw_array(&w, t->speech, t->speech->nphonemes, phoneme_json);
    jw_key(&w, "functions");
    jw_array(&w, t->cfs, t->cfs->n, function_json);
    jw_key(&w, "head");
    if (p && p->head) head_json(&w, p->head);
    else jw_value(&w, json_null());
    jw_key(&w, "gaze");
    if (p && p->gaze) jw_array(&w, p->gaze, p->gaze->n, interval_json);
    else jw_value(&w, json_null());
    jw_key(&w, "face");
    if (p && p->face) face_json(&w, p->face);
    else jw_value(&w, json_null());
    jw_member(&w, "consistency", p ? json_pack("{s:[f, f, f], s:I, s:I}", "thresholds", p->th[0], p->th[1], p->th[2],
                                              "corrected", (json_int_t)p->corrected, "passes", (json_int_t)p->passes)
                                   : json_null());
    if (t->extra_key) jw_member(&w, t->extra_key, t->extra ? t->extra : json_null());
    else json_decref(t->extra);
    jw_close(&w, '}');
    fputc('\n', fp);
    return w.failed || ferror(fp) ? -1 : 0;
}
