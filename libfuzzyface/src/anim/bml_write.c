/* BML out (fface_bml_write): what the planners decided as a BML 1.0 block, written with libxml2's
 * text writer. Standard attributes (lexeme, amount, repetition, target, offsetDirection,
 * offsetAngle, influence, absolute sync times) say it for any realiser; our ff: attributes carry
 * the exact keyframes, so that fuzzyface reads back the same animation.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/bml.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/xmlwriter.h>

#include "fuzzyface/anim/affect.h"
#include "fuzzyface/anim/apml.h"
#include "fuzzyface/number.h"

#define DIM (FFACE_NFAPS + 1)
#define PI 3.14159265358979323846

typedef struct writer {
    xmlTextWriterPtr w;
    int failed;
    const fface_bml_out *o;
    fface_complex_workspace *ws;    /* for the area sources of complex expressions, made when needed */
    fface_complex_result *res;
    fface_error *err;
    int rc;                         /* an error of the complex module (err filled) */
} writer;

static void attr(writer *w, const char *name, const char *value)
{
    if (xmlTextWriterWriteAttribute(w->w, (const xmlChar *)name, (const xmlChar *)value) < 0) w->failed = 1;
}

static void attr_num(writer *w, const char *name, double x)
{
    char buf[40];
    fface_number_format(x, 0, buf, sizeof buf);
    attr(w, name, buf);
}

static void start(writer *w, const char *name)
{
    if (xmlTextWriterStartElement(w->w, (const xmlChar *)name) < 0) w->failed = 1;
}

static void end(writer *w)
{
    if (xmlTextWriterEndElement(w->w) < 0) w->failed = 1;
}

/* Text content, escaped here as xmlTextWriterWriteString escapes it (xmlEncodeSpecialChars: < > & "
 * and CR) and written raw: libxml2 2.9's xmlTextWriterWriteString drops the text and reports
 * success when its copy cannot be allocated, which would leave words out of the BML unnoticed. */
static void text(writer *w, const char *s)
{
    size_t n = 0;
    for (const char *p = s; *p; p++) n += *p == '<' || *p == '>' ? 4 : *p == '&' || *p == '\r' ? 5 : *p == '"' ? 6 : 1;
    char *e = malloc(n + 1);
    if (!e) {
        w->failed = 1;
        return;
    }
    char *q = e;
    for (const char *p = s; *p; p++) {
        const char *rep = *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : *p == '&' ? "&amp;" : *p == '"' ? "&quot;"
                        : *p == '\r' ? "&#13;" : NULL;
        if (rep) {
            size_t k = strlen(rep);
            memcpy(q, rep, k);
            q += k;
        } else {
            *q++ = *p;
        }
    }
    *q = '\0';
    if (xmlTextWriterWriteRaw(w->w, (const xmlChar *)e) < 0) w->failed = 1;
    free(e);
}

/* A growable string for ff:keys. */
typedef struct buf {
    char *s;
    size_t n, cap;
    int failed;
} buf;

/* sep then x in the shortest form that reads back exactly. */
static void put(buf *b, const char *sep, double x)
{
    char num[40], tmp[48];
    fface_number_format(x, 0, num, sizeof num);
    int k = snprintf(tmp, sizeof tmp, "%s%s", sep, num);
    if (k < 0 || b->failed) return;
    if (b->n + (size_t)k + 1 > b->cap) {
        size_t cap = (b->cap ? b->cap * 2 : 256) + (size_t)k;
        char *p = realloc(b->s, cap);
        if (!p) {
            b->failed = 1;
            return;
        }
        b->s = p;
        b->cap = cap;
    }
    memcpy(b->s + b->n, tmp, (size_t)k + 1);
    b->n += (size_t)k;
}

/* Keys [from, to) of tr as ff:keys, channels faps[0..nch) (slots of the track). */
static void keys_attr(writer *w, const fface_keytrack *tr, size_t from, size_t to, const int *slots, size_t nch)
{
    buf b = {0};
    for (size_t i = from; i < to; i++) {
        const fface_key *k = &tr->key[i];
        put(&b, i > from ? " " : "", k->t);
        put(&b, ":", k->tcb.tension);
        put(&b, ":", k->tcb.continuity);
        put(&b, ":", k->tcb.bias);
        put(&b, ":", (double)k->role);
        for (size_t c = 0; c < nch; c++) put(&b, ":", tr->v[i * tr->dim + (size_t)slots[c]]);
    }
    if (b.failed) w->failed = 1;
    else attr(w, "ff:keys", b.s ? b.s : "");
    free(b.s);
}

/* ==== Speech ==== */

static void mark(writer *w, const fface_apml_tag *t)
{
    static const char *const levels[] = {"medium", "weak", "medium", "strong"};
    if (t->elem == FFACE_APML_PAUSE) {
        start(w, "ff:pause");
        attr_num(w, "sec", t->sec);
    } else if (t->elem == FFACE_APML_BOUNDARY) {
        start(w, "ff:boundary");
        attr(w, "type", t->type);
    } else {
        start(w, "ff:emphasis");
        attr(w, "level", levels[t->level & 3]);
        attr(w, "x-pitchaccent", t->pitchaccent[0] ? t->pitchaccent : "Hstar");
        attr_num(w, "words", (double)(t->end - t->first));
    }
    end(w);
}

/* The speech's text: before word i its marks and a sync point (ours "w<i>", or the source's). */
static void speech(writer *w, const fface_bml_out *o)
{
    const fface_apml_doc *a = o->speech;
    const fface_bml_doc *src = o->source;
    start(w, "speech");
    attr(w, "id", src && src->speech_id[0] ? src->speech_id : "s1");
    if (a->lang[0]) attr(w, "xml:lang", a->lang);
    start(w, "text");
    xmlTextWriterSetIndent(w->w, 0);   /* mixed content: no white space of ours between the words */
    for (size_t i = 0; i <= a->nwords; i++) {
        for (size_t k = 0; k < a->ntags; k++) {
            const fface_apml_tag *t = &a->tags[k];
            int here = t->first == i && (t->elem == FFACE_APML_PAUSE || t->elem == FFACE_APML_BOUNDARY ||
                                         (t->elem == FFACE_APML_EMPHASIS && t->end > t->first));
            if (here) mark(w, t);
        }
        if (src) {
            for (size_t p = 0; p < src->npoints; p++)
                if (src->points[p].word == i) {
                    start(w, "sync");
                    attr(w, "id", src->points[p].id);
                    end(w);
                }
        } else if (i < a->nwords) {
            char id[32];
            snprintf(id, sizeof id, "w%zu", i);
            start(w, "sync");
            attr(w, "id", id);
            end(w);
        }
        if (i < a->nwords) {
            text(w, a->words[i].text);
            if (i + 1 < a->nwords) text(w, " ");
        }
    }
    end(w);
    xmlTextWriterSetIndent(w->w, 1);
    end(w);
}

/* ==== Tracks of a plan ==== */

/* Sync times of keys [from, to): start the first, end the last, ready / relax the first and last
 * target (attackPeak / relax for a face). */
static void sync_attrs(writer *w, const fface_keytrack *tr, size_t from, size_t to, int face)
{
    size_t first = from, last = to - 1;
    while (first < to && tr->key[first].role == FFACE_KEY_REST) first++;
    while (last > from && tr->key[last].role == FFACE_KEY_REST) last--;
    if (first >= to) first = last = from;
    attr_num(w, "start", tr->key[from].t);
    attr_num(w, face ? "attackPeak" : "ready", tr->key[first].t);
    attr_num(w, "relax", tr->key[last].t);
    attr_num(w, "end", tr->key[to - 1].t);
}

/* The BML lexeme of a head movement of the APML lexicon and its peak (the largest rotation on its
 * axis) as amount, for other realisers; repetition: the number of peaks on that axis' sign. */
static void head_std(writer *w, const char *movement, const fface_keytrack *tr, size_t from, size_t to)
{
    int axis = 0;
    double peak[3] = {0, 0, 0};
    for (size_t i = from; i < to; i++)
        for (int c = 0; c < 3; c++)
            if (fabs(tr->v[i * 3 + (size_t)c]) > fabs(peak[c])) peak[c] = tr->v[i * 3 + (size_t)c];
    for (int c = 1; c < 3; c++)
        if (fabs(peak[c]) > fabs(peak[axis])) axis = c;
    static const char *const lexemes[] = {"NOD", "SHAKE", "TILT"};
    const char *lexeme = movement && strstr(movement, "tilt") ? "TILT" : lexemes[axis];
    int reps = 0;
    for (size_t i = from; i < to; i++) {
        double v = tr->v[i * 3 + (size_t)axis];
        reps += peak[axis] != 0 && v * peak[axis] > 0 && fabs(v) >= 0.5 * fabs(peak[axis]);
    }
    attr(w, "lexeme", lexeme);
    /* amount: the peak against the 20000 units (0.2 rad) of datasets/bml/head.csv at amount 1 */
    double amount = peak[axis] / 20000;
    attr_num(w, "amount", amount > 1 ? 1 : amount < -1 ? -1 : amount);
    attr_num(w, "repetition", reps > 0 ? (lexeme[0] == 'T' ? 1 : reps) : 1);
}

/* ==== Faces as FACS action units ==== */

/* The run's peak against expression e: the largest value of keys [from, to) on e's strongest FAP
 * over that FAP's apex value (the factor the planner shows e with), in [0, 1]. */
static double peak_of(const fface_expr *e, const fface_keytrack *tr, size_t from, size_t to)
{
    int f = 0;
    double apex = 0, peak = 0;
    for (size_t k = 0; k < e->n; k++)
        if (!fface_affect_fap_reserved(e->v[k].fap) && fabs(e->v[k].value) > fabs(apex)) {
            apex = e->v[k].value;
            f = e->v[k].fap;
        }
    for (size_t i = from; f && i < to; i++) peak = fmax(peak, tr->v[i * tr->dim + (size_t)f] / apex);
    return peak > 1 ? 1 : peak;
}

/* The FACS number of an AU name ("AU12", "AU43E"), or 0 for a name of another form. */
static int au_number(const char *name)
{
    if ((name[0] != 'A' && name[0] != 'a') || (name[1] != 'U' && name[1] != 'u') || !isdigit((unsigned char)name[2]))
        return 0;
    char *end;
    long n = strtol(name + 2, &end, 10);
    return n >= 1 && n <= 99 && (!*end || (isupper((unsigned char)*end) && !end[1])) ? (int)n : 0;
}

/* The strongest FAP the activation moves (the largest |value| on its side, the lowest number of
 * equals; eyes and head left out), or 0 when the AU library lacks it or it moves none. */
static int main_fap(const fface_aulib *aus, const fface_au_act *a)
{
    long i = fface_aulib_find(aus, a->name);
    int faps[FFACE_NFAPS], best = 0;
    double values[FFACE_NFAPS], top = 0;
    size_t n = i < 0 ? 0 : fface_aulib_faps(aus, (size_t)i, faps, values, FFACE_NFAPS);
    for (size_t k = 0; k < n && k < FFACE_NFAPS; k++)
        if (fface_side_moves(a->side, faps[k]) && !fface_affect_fap_reserved(faps[k]) && fabs(values[k]) > top) {
            top = fabs(values[k]);
            best = faps[k];
        }
    return best;
}

/* One <ext:faceFacs> per AU of e (sync times of keys [from, to), amount intensity x peak), sharing
 * the ff:track of the keys; with a result res, only the AUs whose strongest FAP lies in an area
 * res shows from `source` (ff:source names it). */
static void facs_of(writer *w, const char *id, const fface_expr *e, const fface_complex_result *res, int source,
                    const fface_keytrack *tr, size_t from, size_t to, double peak)
{
    static const char *const sides[] = {"BOTH", "LEFT", "RIGHT"};
    const fface_areamap *map = res ? fface_complex_areamap(w->o->complex) : NULL;
    for (size_t k = 0; k < e->n_aus; k++) {
        const fface_au_act *a = &e->aus[k];
        int au = au_number(a->name);
        if (!au) continue;
        if (map) {
            int area = fface_areamap_area_of(map, main_fap(w->o->aus, a));
            if (area < 0 || (size_t)area >= res->n_areas || res->area[area].source != source) continue;
        }
        char fid[64];
        snprintf(fid, sizeof fid, "%s_au%zu%s", id, k + 1, source == FFACE_SOURCE_FELT ? "felt" : source ? "fake" : "");
        start(w, "ext:faceFacs");
        attr(w, "id", fid);
        attr_num(w, "au", au);
        attr(w, "side", sides[a->side >= 0 && a->side <= 2 ? a->side : 0]);
        double amount = a->intensity * peak;
        attr_num(w, "amount", amount > 1 ? 1 : amount < 0 ? 0 : amount);
        sync_attrs(w, tr, from, to, 1);
        attr(w, "ff:track", "face");
        if (res) attr(w, "ff:source", fface_source_name(source));
        end(w);
    }
}

/* The faceFacs of a complex expression's area sources: the felt and the fake expression's AUs
 * where their areas are shown. Nothing without the library, the AU library and the context. */
static void complex_facs(writer *w, const char *id, const char *name, const fface_keytrack *tr, size_t from, size_t to)
{
    const fface_bml_out *o = w->o;
    fface_apml_affect_kind kind;
    char x[64], y[64], norm[64];
    fface_error perr;
    if (!o->library || !o->aus || !o->complex || w->rc || fface_apml_affect_parse(name, &kind, x, y, norm, &perr)) return;
    const fface_expr *ex = fface_library_find(o->library, x), *ey = kind == FFACE_APML_AFFECT_MASKED ? fface_library_find(o->library, y) : NULL;
    if (!ex || (kind == FFACE_APML_AFFECT_MASKED && !ey)) return;
    fface_complex_opts dflt;
    fface_complex_opts_default(&dflt);
    const fface_complex_opts *co = o->complex_opts ? o->complex_opts : &dflt;
    if (!w->res) w->res = fface_complex_result_alloc();
    if (!w->ws) w->ws = fface_complex_workspace_alloc(o->complex);
    if (!w->res || !w->ws) {
        w->rc = fface_error_set(w->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
        return;
    }
    w->rc = kind == FFACE_APML_AFFECT_MASKED ? fface_complex_masked(o->complex, ex, ey, co, w->ws, w->res, w->err)
            : kind == FFACE_APML_AFFECT_FAKE ? fface_complex_fake(o->complex, ex, co, w->ws, w->res, w->err)
                                             : fface_complex_inhibited(o->complex, ex, co, w->ws, w->res, w->err);
    if (w->rc) return;
    const fface_expr *felt = kind == FFACE_APML_AFFECT_FAKE ? NULL : ex;
    const fface_expr *fake = kind == FFACE_APML_AFFECT_MASKED ? ey : kind == FFACE_APML_AFFECT_FAKE ? ex : NULL;
    double peak = peak_of(&w->res->expr, tr, from, to);
    if (felt) facs_of(w, id, felt, w->res, FFACE_SOURCE_FELT, tr, from, to, peak);
    if (fake) facs_of(w, id, fake, w->res, FFACE_SOURCE_FAKE, tr, from, to, peak);
}

/* One element per run of keys of one owner. */
static void plan_track(writer *w, const fface_keytrack *tr, int face, const char *const *names, size_t nnames,
                       const unsigned char *used)
{
    int slots[DIM];
    size_t nch = 0;
    char faps[DIM * 4] = "";
    if (face) {
        for (int f = 1; f < DIM; f++)
            if (used[f] && !fface_affect_fap_reserved(f)) {
                size_t len = strlen(faps);
                snprintf(faps + len, sizeof faps - len, "%s%d", nch ? " " : "", f);
                slots[nch++] = f;
            }
        if (nch == 0) return;   /* expressions that move nothing (neutral): nothing to say */
    } else {
        for (int c = 0; c < 3; c++) slots[nch++] = c;
    }
    size_t count = 0;
    for (size_t i = 0; i < tr->n;) {
        size_t j = i;
        int owner = tr->key[i].owner;
        while (j < tr->n && tr->key[j].owner == owner) j++;
        const char *name = owner >= 0 && (size_t)owner < nnames ? names[owner] : NULL;
        char id[32];
        snprintf(id, sizeof id, "%s%zu", face ? "face" : "head", ++count);
        /* an expression of the library is a faceLexeme other realisers may know by its name, or,
         * written as AUs, our FAP extension and its faceFacs; a complex one (no realiser but ours
         * knows it) our FAP extension, and the faceFacs of its area sources */
        const fface_expr *e = face && name && w->o->library ? fface_library_find(w->o->library, name) : NULL;
        int complex = face && name && !strncmp(name, "complex:", 8);
        int lexeme = face && name && name[0] && !complex && !(e && e->n_aus);
        start(w, !face ? "head" : lexeme ? "faceLexeme" : "ff:faceFap");
        attr(w, "id", id);
        if (lexeme) {
            attr(w, "lexeme", name);
            attr(w, "amount", "1");
        } else if (face) {
            attr(w, "ff:expression", name ? name : "");
        } else {
            head_std(w, name, tr, i, j);
        }
        sync_attrs(w, tr, i, j, face);
        attr(w, "ff:track", face ? "face" : "head");
        if (face) attr(w, "ff:faps", faps);
        keys_attr(w, tr, i, j, slots, nch);
        end(w);
        if (e && e->n_aus && !complex) facs_of(w, id, e, NULL, 0, tr, i, j, peak_of(e, tr, i, j));
        if (complex) complex_facs(w, id, name, tr, i, j);
        i = j;
    }
}

/* offsetDirection and offsetAngle of an eye rotation (the nearest of the eight directions). */
static void gaze_std(writer *w, double yaw, double pitch)
{
    static const char *const dirs[] = {"LEFT", "DOWNLEFT", "DOWN", "DOWNRIGHT", "RIGHT", "UPRIGHT", "UP", "UPLEFT"};
    double deg = atan2(pitch, yaw) * 180 / PI;   /* 0 = LEFT (yaw +), 90 = DOWN (pitch +) */
    int k = (int)lround(deg / 45);
    attr(w, "offsetDirection", dirs[((k % 8) + 8) % 8]);
    double angle = hypot(yaw, pitch) / 1e5 * 180 / PI;
    attr_num(w, "offsetAngle", angle > 90 ? 90 : angle);
}

static void plan_gaze(writer *w, const fface_bml_out *o)
{
    size_t count = 0;
    for (size_t i = 0; i < o->ngaze; i++) {
        const fface_gaze_interval *iv = &o->gaze[i];
        if (iv->state == FFACE_GAZE_LOOKAT) continue;
        char id[32];
        snprintf(id, sizeof id, "gaze%zu", ++count);
        start(w, "gaze");
        attr(w, "id", id);
        attr(w, "target", "camera");
        attr(w, "influence", "EYES");
        gaze_std(w, iv->yaw, iv->pitch);
        attr_num(w, "start", iv->start);
        attr_num(w, "end", iv->end);
        attr_num(w, "ff:yaw", iv->yaw);
        attr_num(w, "ff:pitch", iv->pitch);
        end(w);
    }
}

/* ==== A BML realisation ==== */

static void behaviour_syncs(writer *w, const fface_bml_behaviour *b)
{
    for (int s = 0; s < FFACE_BML_NSYNC; s++) {
        const char *name = fface_bml_sync_name(b->kind, s);
        if (name) attr_num(w, name, b->t[s]);
    }
}

/* The ff:keys a behaviour was read with, as they were. */
static void own_keys(writer *w, const fface_bml_behaviour *b)
{
    int face = b->kind != FFACE_BML_HEAD && b->kind != FFACE_BML_GAZE;
    size_t dim = face ? b->nfaps : 3;
    buf k = {0};
    char faps[DIM * 4] = "";
    for (size_t c = 0; face && c < b->nfaps; c++) {
        size_t len = strlen(faps);
        snprintf(faps + len, sizeof faps - len, "%s%d", c ? " " : "", b->fap[c]);
    }
    for (size_t i = 0; i < b->nkeys; i++) {
        const fface_bml_key *x = &b->keys[i];
        put(&k, i ? " " : "", x->t);
        put(&k, ":", x->tcb.tension);
        put(&k, ":", x->tcb.continuity);
        put(&k, ":", x->tcb.bias);
        put(&k, ":", (double)x->role);
        for (size_t c = 0; c < dim; c++) put(&k, ":", x->v[c]);
    }
    attr(w, "ff:track", b->track);
    if (face) attr(w, "ff:faps", faps);
    if (k.failed) w->failed = 1;
    else attr(w, "ff:keys", k.s ? k.s : "");
    free(k.s);
}

static void realised_behaviour(writer *w, const fface_bml_out *o, size_t i)
{
    const fface_bml_behaviour *b = &o->source->items[i];
    long t = o->realised->behaviour_track[i];
    if (t < 0 && b->kind != FFACE_BML_GAZE && !b->nkeys) return;   /* skipped (a warning said so) */
    static const char *const elems[] = {[FFACE_BML_FACELEXEME] = "faceLexeme", [FFACE_BML_FACEFACS] = "faceFacs",
                                        [FFACE_BML_FACEFAP] = "ff:faceFap", [FFACE_BML_HEAD] = "head",
                                        [FFACE_BML_GAZE] = "gaze"};
    int au_layer = t >= 0 && o->realised->track_is_face[t] == 2 && !b->covered;
    start(w, b->kind == FFACE_BML_FACEFACS ? "ext:faceFacs" : elems[b->kind]);
    attr(w, "id", b->id);
    if (b->kind == FFACE_BML_FACEFACS) {
        attr_num(w, "au", b->au);
        attr(w, "side", b->side);
    }
    if (b->kind == FFACE_BML_FACELEXEME || b->kind == FFACE_BML_HEAD) attr(w, "lexeme", b->lexeme);
    if (b->kind == FFACE_BML_FACEFAP && b->lexeme[0]) attr(w, "ff:expression", b->lexeme);
    if (b->kind != FFACE_BML_GAZE) attr_num(w, "amount", b->amount);
    if (b->kind == FFACE_BML_HEAD) attr_num(w, "repetition", b->repetition);
    if (b->kind == FFACE_BML_GAZE) {
        attr(w, "target", b->target);
        attr(w, "influence", b->influence);
        gaze_std(w, b->yaw, b->pitch);
        attr_num(w, "ff:yaw", b->yaw);
        attr_num(w, "ff:pitch", b->pitch);
    }
    behaviour_syncs(w, b);
    if (b->nkeys) {
        own_keys(w, b);
    } else if (b->covered) {
        attr(w, "ff:track", b->track);   /* the keys of that track realise it */
    } else if (au_layer) {
        /* the AU layer: its sync times give it back (the AU rule combines it with the others) */
    } else if (t >= 0) {
        const fface_keytrack *tr = o->realised->tracks[t];
        int face = o->realised->track_is_face[t];
        int slots[DIM];
        size_t nch = 0;
        char faps[DIM * 4] = "";
        for (int f = face ? 1 : 0; f < (face ? DIM : 3); f++) {
            int moved = !face;
            for (size_t k = 0; face && k < tr->n && !moved; k++) moved = tr->v[k * tr->dim + (size_t)f] != 0;
            if (!moved || (face && fface_affect_fap_reserved(f))) continue;
            if (face) {
                size_t len = strlen(faps);
                snprintf(faps + len, sizeof faps - len, "%s%d", nch ? " " : "", f);
            }
            slots[nch++] = f;
        }
        attr(w, "ff:track", b->id);
        if (face) attr(w, "ff:faps", faps);
        keys_attr(w, tr, 0, tr->n, slots, nch);
    }
    end(w);
}

int fface_bml_write(FILE *fp, const fface_bml_out *o, fface_error *err)
{
    xmlBufferPtr xb = xmlBufferCreate();
    writer w = {.w = xb ? xmlNewTextWriterMemory(xb, 0) : NULL, .o = o, .err = err};
    if (!w.w) {
        xmlBufferFree(xb);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    xmlTextWriterSetIndent(w.w, 1);
    xmlTextWriterSetIndentString(w.w, (const xmlChar *)"  ");
    if (xmlTextWriterStartDocument(w.w, NULL, "UTF-8", NULL) < 0) w.failed = 1;
    if (xmlTextWriterWriteComment(w.w, (const xmlChar *)" BML 1.0 written by fuzzyface animate (docs/animate-input.md). "
                                                    "ff: attributes carry the exact keyframes; other realisers may ignore them. ") < 0)
        w.failed = 1;
    start(&w, "bml");
    attr(&w, "xmlns", FFACE_BML_NS);
    attr(&w, "xmlns:ext", FFACE_BML_EXT_NS);
    attr(&w, "xmlns:ff", FFACE_BML_FF_NS);
    attr(&w, "id", o->id ? o->id : "fuzzyface");
    attr_num(&w, "ff:duration", o->duration);
    if (o->speech && (o->speech->nwords || o->speech->ntags)) speech(&w, o);
    if (o->source && o->realised) {
        for (size_t i = 0; i < o->source->n; i++) realised_behaviour(&w, o, i);
    } else {
        if (o->head) plan_track(&w, o->head, 0, o->head_names, o->nhead, NULL);
        plan_gaze(&w, o);
        if (o->face) plan_track(&w, o->face, 1, o->face_names, o->nface, o->face_used);
    }
    end(&w);
    if (xmlTextWriterEndDocument(w.w) < 0) w.failed = 1;
    xmlFreeTextWriter(w.w);
    fface_complex_workspace_free(w.ws);
    fface_complex_result_free(w.res);
    int rc = w.rc ? w.rc
             : w.failed ? fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "cannot write the BML (out of memory)") : FFACE_OK;
    if (!rc && fwrite(xmlBufferContent(xb), 1, (size_t)xmlBufferLength(xb), fp) != (size_t)xmlBufferLength(xb))
        rc = fface_error_set(err, FFACE_EIO, NULL, 0, 0, "cannot write the BML");
    xmlBufferFree(xb);
    return rc;
}
