/* BML 1.0 reader (bml.h): safe parse, the block, its speech with sync points (and our ff: marks),
 * and the behaviours with their attributes and sync constraints. Behaviours we do not realise,
 * elements of other namespaces and attributes we do not use each leave one warning.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/bml.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>

#include "anim_xml.h"
#include "base/xml.h"
#include "base/base.h"

#define MAX_KEYS 4096

typedef struct reader {
    fface_bml_doc *doc;
    size_t cap_items, cap_points, cap_words, cap_tags;
    fface_error *err;
} reader;

static const char *const kind_names[] = {
    [FFACE_BML_SPEECH] = "speech", [FFACE_BML_FACELEXEME] = "faceLexeme", [FFACE_BML_FACEFACS] = "faceFacs",
    [FFACE_BML_FACEFAP] = "ff:faceFap", [FFACE_BML_HEAD] = "head", [FFACE_BML_GAZE] = "gaze"};

const char *fface_bml_kind_name(fface_bml_kind kind)
{
    return (unsigned)kind < sizeof kind_names / sizeof *kind_names ? kind_names[kind] : "?";
}

static const char *const sync_names[FFACE_BML_NSYNC] = {"start", "ready", "strokeStart", "stroke",
                                                        "strokeEnd", "relax", "end"};

const char *fface_bml_sync_name(fface_bml_kind kind, int slot)
{
    if (slot < 0 || slot >= FFACE_BML_NSYNC) return NULL;
    switch (kind) {
    case FFACE_BML_HEAD: return sync_names[slot];
    case FFACE_BML_SPEECH: return slot == FFACE_BML_START || slot == FFACE_BML_END ? sync_names[slot] : NULL;
    case FFACE_BML_GAZE:
        return slot == FFACE_BML_START || slot == FFACE_BML_READY || slot == FFACE_BML_RELAX || slot == FFACE_BML_END
                   ? sync_names[slot] : NULL;
    default:
        if (slot == FFACE_BML_READY) return "attackPeak";
        return slot == FFACE_BML_START || slot == FFACE_BML_RELAX || slot == FFACE_BML_END ? sync_names[slot] : NULL;
    }
}

int fface_bml_sniff(const char *data, size_t len)
{
    char root[16];
    fface__xml_root_name(data, len, root, sizeof root);
    return strcmp(root, "bml") == 0;
}

#define warn FFACE__DOC_WARN

static int oom(reader *r) { return fface_error_set(r->err, FFACE_ENOMEM, r->doc->name, 0, 0, "out of memory"); }

/* ==== Names and namespaces ==== */

static const char *ns_of(xmlNodePtr node) { return node->ns && node->ns->href ? (const char *)node->ns->href : ""; }
static int in_bml(xmlNodePtr node) { return !strcmp(ns_of(node), FFACE_BML_NS) || !node->ns; }
static int in_ff(xmlNodePtr node) { return !strcmp(ns_of(node), FFACE_BML_FF_NS); }
static int in_ext(xmlNodePtr node) { return !strcmp(ns_of(node), FFACE_BML_EXT_NS); }
static int is_bml(xmlNodePtr node, const char *name)
{
    return node && node->type == XML_ELEMENT_NODE && in_bml(node) && !strcmp((const char *)node->name, name);
}
static int is_ff(xmlNodePtr node, const char *name)
{
    return node && node->type == XML_ELEMENT_NODE && in_ff(node) && !strcmp((const char *)node->name, name);
}

/* The value of attribute name: without a namespace, or in ours (ff != 0). */
static char *attr(xmlNodePtr node, const char *name, int ff)
{
    return (char *)(ff ? xmlGetNsProp(node, (const xmlChar *)name, (const xmlChar *)FFACE_BML_FF_NS)
                       : xmlGetNoNsProp(node, (const xmlChar *)name));
}

static int copy_attr(reader *r, xmlNodePtr node, const char *name, int ff, char *dst, size_t n, const char *dflt)
{
    return fface__attr_copy(attr(node, name, ff), node, name, dst, n, dflt, r->doc->name, r->err);
}

static int number_attr(reader *r, xmlNodePtr node, const char *name, int ff, double lo, double hi, double *x)
{
    return fface__attr_number(attr(node, name, ff), node, name, lo, hi, x, r->doc->name, r->err);
}

/* One of `values` (NULL-terminated), "" accepted when dflt is used. FFACE_ENOTFOUND otherwise. */
static int enum_attr(reader *r, xmlNodePtr node, const char *name, const char *const *values, char *dst, size_t n,
                     const char *dflt)
{
    int rc = copy_attr(r, node, name, 0, dst, n, dflt);
    if (rc || !dst[0]) return rc;
    char list[256] = "";
    for (size_t i = 0; values[i]; i++) {
        if (!strcmp(dst, values[i])) return FFACE_OK;
        size_t len = strlen(list);
        snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", values[i]);
    }
    return fface_error_set(r->err, FFACE_ENOTFOUND, r->doc->name, base_xml_line(node), 0,
                           "<%s> %s '%s' is not one of %s", (const char *)node->name, name, dst, list);
}

/* ==== Attributes we do not use: one warning each ==== */

static int known_attr(const xmlAttr *a, const char *const *known)
{
    if (a->ns && a->ns->href && !strcmp((const char *)a->ns->href, FFACE_BML_FF_NS)) return 1;   /* checked where used */
    if (a->ns && a->ns->prefix && !strcmp((const char *)a->ns->prefix, "xml")) return 1;           /* xml:lang */
    if (a->ns) return 0;
    for (size_t i = 0; known[i]; i++)
        if (!strcmp((const char *)a->name, known[i])) return 1;
    return 0;
}

static int warn_attrs(reader *r, xmlNodePtr node, const char *id, const char *const *known)
{
    for (const xmlAttr *a = node->properties; a; a = a->next) {
        if (known_attr(a, known)) continue;
        const char *prefix = a->ns && a->ns->prefix ? (const char *)a->ns->prefix : "";
        if (warn(r->doc, base_xml_line(node), "<%s id=\"%s\"> attribute %s%s%s ignored", (const char *)node->name, id,
                 prefix, prefix[0] ? ":" : "", (const char *)a->name))
            return oom(r);
    }
    return FFACE_OK;
}

/* ==== The speech ==== */

static int add_text(reader *r, const char *s)
{
    return fface__apml_add_text(r->doc->speech, &r->cap_words, s) ? oom(r) : FFACE_OK;
}

static int add_tag(reader *r, const fface_apml_tag *t)
{
    return fface__apml_add_tag(r->doc->speech, &r->cap_tags, t) ? oom(r) : FFACE_OK;
}

static const fface_bml_point *find_point(const fface_bml_doc *d, const char *id)
{
    for (size_t i = 0; i < d->npoints; i++)
        if (!strcmp(d->points[i].id, id)) return &d->points[i];
    return NULL;
}

static int add_point(reader *r, xmlNodePtr node)
{
    fface_bml_doc *d = r->doc;
    fface_bml_point p = {.word = d->speech->nwords, .line = base_xml_line(node)};
    int rc = copy_attr(r, node, "id", 0, p.id, sizeof p.id, "");
    if (rc) return rc;
    if (!p.id[0])
        return fface_error_set(r->err, FFACE_ESCHEMA, d->name, p.line, 0, "<sync> lacks the required attribute 'id'");
    const fface_bml_point *old = find_point(d, p.id);
    if (old || !strcmp(p.id, "start") || !strcmp(p.id, "end"))
        return fface_error_set(r->err, FFACE_EDUP, d->name, p.line, 0, "sync point '%s' already given%s", p.id,
                               old ? "" : " (start and end are the speech's own)");
    if (base_grow((void **)&d->points, &r->cap_points, d->npoints, sizeof *d->points)) return oom(r);
    d->points[d->npoints++] = p;
    return FFACE_OK;
}

static fface_apml_tag mark_tag(reader *r, xmlNodePtr node, fface_apml_elem elem)
{
    fface_apml_tag t = {.elem = elem, .first = r->doc->speech->nwords, .depth = 1, .line = base_xml_line(node),
                        .parent = -1, .intensity = 1, .duration = 1, .delay = 1};
    t.end = t.first;
    return t;
}

/* Our marks inside the text: ff:pause sec, ff:boundary type, ff:emphasis level x-pitchaccent words. */
static int add_mark(reader *r, xmlNodePtr node, int *emph_words)
{
    static const char *const types[] = {"L", "H", "LL", "HH", "LH", "HL", NULL};
    static const char *const levels[] = {"weak", "medium", "strong", NULL};
    static const char *const accents[] = {"Hstar", "Lstar", "LplusHstar", "LstarplusH", "HstarplusL", "HplusLstar", NULL};
    int rc;
    if (is_ff(node, "pause")) {
        fface_apml_tag t = mark_tag(r, node, FFACE_APML_PAUSE);
        t.sec = -1;
        if ((rc = number_attr(r, node, "sec", 0, 0, FFACE_APML_MAX_PAUSE, &t.sec))) return rc;
        if (t.sec < 0)
            return fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, t.line, 0, "<ff:pause> lacks the attribute 'sec'");
        return add_tag(r, &t);
    }
    if (is_ff(node, "boundary")) {
        fface_apml_tag t = mark_tag(r, node, FFACE_APML_BOUNDARY);
        return (rc = enum_attr(r, node, "type", types, t.type, sizeof t.type, "LL")) ? rc : add_tag(r, &t);
    }
    if (is_ff(node, "emphasis")) {
        fface_apml_tag t = mark_tag(r, node, FFACE_APML_EMPHASIS);
        char level[16];
        double words = 1;
        if ((rc = enum_attr(r, node, "level", levels, level, sizeof level, "medium")) ||
            (rc = enum_attr(r, node, "x-pitchaccent", accents, t.pitchaccent, sizeof t.pitchaccent, "Hstar")) ||
            (rc = number_attr(r, node, "words", 0, 1, 1e6, &words)))
            return rc;
        if (*emph_words > 0)
            return fface_error_set(r->err, FFACE_EINVAL, r->doc->name, t.line, 0, "<ff:emphasis> inside another one");
        t.level = !strcmp(level, "strong") ? FFACE_CF_LEVEL_STRONG : !strcmp(level, "weak") ? FFACE_CF_LEVEL_WEAK
                                                                                            : FFACE_CF_LEVEL_MEDIUM;
        *emph_words = (int)words;
        t.end = t.first + (size_t)words;   /* checked against the words once the text is read */
        return add_tag(r, &t);
    }
    return fface_error_set(r->err, FFACE_ENOTFOUND, r->doc->name, base_xml_line(node), 0,
                           "unknown element <ff:%s> in a speech text", (const char *)node->name);
}

static int read_text(reader *r, xmlNodePtr text)
{
    int rc = FFACE_OK, emph = 0;
    for (xmlNodePtr c = text->children; c && !rc; c = c->next) {
        if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
            size_t before = r->doc->speech->nwords;
            rc = add_text(r, (const char *)c->content);
            emph -= (int)(r->doc->speech->nwords - before);
        } else if (is_bml(c, "sync")) {
            rc = add_point(r, c);
        } else if (c->type == XML_ELEMENT_NODE && in_ff(c)) {
            rc = add_mark(r, c, &emph);
        } else if (c->type == XML_ELEMENT_NODE) {
            rc = warn(r->doc, base_xml_line(c), "<%s> inside the speech text ignored", (const char *)c->name) ? oom(r)
                                                                                                            : FFACE_OK;
        }
    }
    fface_apml_doc *a = r->doc->speech;
    for (size_t i = 0; !rc && i < a->ntags; i++)
        if (a->tags[i].end > a->nwords)
            rc = fface_error_set(r->err, FFACE_ERANGE, r->doc->name, a->tags[i].line, 0,
                                 "<ff:emphasis> covers more words than the text has after it");
    return rc;
}

static int read_speech(reader *r, xmlNodePtr node, const char *id)
{
    fface_bml_doc *d = r->doc;
    long line = base_xml_line(node);
    if (d->speech_id[0])
        return fface_error_set(r->err, FFACE_EUNSUPPORTED, d->name, line, 0,
                               "a second <speech> ('%s'; the first, '%s', is on line %ld): one speech per block", id,
                               d->speech_id, d->speech_line);
    snprintf(d->speech_id, sizeof d->speech_id, "%s", id);
    d->speech_line = line;
    static const char *const known[] = {"id", "start", NULL};
    int rc = warn_attrs(r, node, id, known);
    char *start = attr(node, "start", 0);
    double s = 0;
    if (!rc && start && (base_xml_number(start, &s) || s < 0 || s > FFACE_APML_MAX_PAUSE))
        rc = fface_error_set(r->err, FFACE_EUNSUPPORTED, d->name, line, 0,
                             "<speech id=\"%s\"> start '%s': a speech starts at seconds in [0, %g], not at a reference",
                             id, start, FFACE_APML_MAX_PAUSE);
    xmlFree(start);
    if (!rc && s > 0) {   /* a late start: silence before the first word */
        fface_apml_tag t = mark_tag(r, node, FFACE_APML_PAUSE);
        t.sec = s;
        rc = add_tag(r, &t);
    }
    xmlChar *lang = xmlNodeGetLang(node);
    if (lang) snprintf(d->speech->lang, sizeof d->speech->lang, "%s", (const char *)lang);
    xmlFree(lang);
    int texts = 0;
    for (xmlNodePtr c = base_xml_element(node->children); c && !rc; c = base_xml_element(c->next)) {
        if (is_bml(c, "text") && !texts++) rc = read_text(r, c);
        else if (warn(d, base_xml_line(c), "<speech id=\"%s\"> child <%s> ignored (the speech is its <text>)", id,
                      (const char *)c->name))
            rc = oom(r);
    }
    if (!rc && !texts)
        rc = fface_error_set(r->err, FFACE_ESCHEMA, d->name, line, 0, "<speech id=\"%s\"> has no <text>", id);
    return rc;
}

/* ==== Behaviours ==== */

static int read_syncs(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    for (int s = 0; s < FFACE_BML_NSYNC; s++) {
        const char *name = fface_bml_sync_name(b->kind, s);
        char *v = name ? attr(node, name, 0) : NULL;
        if (!v) continue;
        fface_error perr;
        fface_error_clear(&perr);
        fface_bml_sync *y = &b->sync[s];
        y->set = 1;
        int rc = fface__time_parse(v, y->ref, sizeof y->ref, &y->offset, &perr);
        xmlFree(v);
        if (rc)
            return fface_error_set(r->err, rc, r->doc->name, b->line, 0, "<%s id=\"%s\"> %s: %s",
                                   (const char *)node->name, b->id, name, perr.message);
        if (!y->ref[0] && y->offset < 0)
            return fface_error_set(r->err, FFACE_EINVAL, r->doc->name, b->line, 0, "<%s id=\"%s\"> %s = %g s is before 0",
                                   (const char *)node->name, b->id, name, y->offset);
    }
    return FFACE_OK;
}

/* ff:keys: "t:tension:continuity:bias:role:v1:...:vdim" separated by blanks, times nondecreasing. */
static int read_keys(reader *r, xmlNodePtr node, fface_bml_behaviour *b, size_t dim)
{
    char *v = attr(node, "keys", 1);
    if (!v) return FFACE_OK;
    long line = base_xml_line(node);
    int rc = FFACE_OK;
    size_t cap = 0;
    char *save = NULL;
    for (char *tok = strtok_r(v, " \t\r\n", &save); tok && !rc; tok = strtok_r(NULL, " \t\r\n", &save)) {
        if (b->nkeys >= MAX_KEYS) {
            rc = fface_error_set(r->err, FFACE_ERANGE, r->doc->name, line, 0, "<%s id=\"%s\"> more than %d ff:keys",
                                 (const char *)node->name, b->id, MAX_KEYS);
            break;
        }
        if (base_grow((void **)&b->keys, &cap, b->nkeys, sizeof *b->keys) ||
            !(b->keys[b->nkeys].v = calloc(dim ? dim : 1, sizeof(double)))) {
            rc = oom(r);
            break;
        }
        fface_bml_key *k = &b->keys[b->nkeys++];
        double f[5 + FFACE_NFAPS];
        size_t nf = 0;
        char *save2 = NULL;
        for (char *p = strtok_r(tok, ":", &save2); p; p = strtok_r(NULL, ":", &save2)) {
            if (nf >= 5 + dim || base_xml_number(p, &f[nf])) {
                nf = (size_t)-1;
                break;
            }
            nf++;
        }
        if (nf != 5 + dim || f[0] < 0 || (b->nkeys > 1 && f[0] < b->keys[b->nkeys - 2].t) ||
            (f[4] != 0 && f[4] != 1 && f[4] != 2)) {
            rc = fface_error_set(r->err, FFACE_EPARSE, r->doc->name, line, 0,
                                 "<%s id=\"%s\"> ff:keys: key %zu is not t:tension:continuity:bias:role and %zu values "
                                 "(times >= 0 and nondecreasing, role 0, 1 or 2)", (const char *)node->name, b->id,
                                 b->nkeys, dim);
            break;
        }
        k->t = f[0];
        k->tcb = (fface_tcb){f[1], f[2], f[3]};
        k->role = (int)f[4];
        memcpy(k->v, f + 5, dim * sizeof *k->v);
    }
    xmlFree(v);
    return rc;
}

/* ff:faps="3 4 31": the channels of a face track's keys. */
static int read_fap_list(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    char *v = attr(node, "faps", 1);
    if (!v) return FFACE_OK;
    int rc = FFACE_OK;
    char *save = NULL;
    for (char *tok = strtok_r(v, " \t\r\n", &save); tok && !rc; tok = strtok_r(NULL, " \t\r\n", &save)) {
        double x;
        if (base_xml_number(tok, &x) || x != floor(x) || x < 1 || x > FFACE_NFAPS || b->nfaps >= FFACE_NFAPS)
            rc = fface_error_set(r->err, FFACE_ERANGE, r->doc->name, b->line, 0,
                                 "<ff:faceFap id=\"%s\"> ff:faps: '%s' is not a FAP number 1..%d", b->id, tok, FFACE_NFAPS);
        else
            b->fap[b->nfaps++] = (int)x;
    }
    xmlFree(v);
    return rc;
}

static int read_face_fap(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    int rc = read_fap_list(r, node, b);
    if (!rc) rc = read_keys(r, node, b, b->nfaps);
    if (!rc && b->nkeys == 0 && b->nfaps > 0)
        return fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0, "<ff:faceFap id=\"%s\"> ff:faps without ff:keys",
                               b->id);
    if (!rc) rc = copy_attr(r, node, "expression", 1, b->lexeme, sizeof b->lexeme, "");
    for (xmlNodePtr c = base_xml_element(node->children); c && !rc; c = base_xml_element(c->next)) {
        if (!is_ff(c, "fap"))
            return fface_error_set(r->err, FFACE_ENOTFOUND, r->doc->name, base_xml_line(c), 0,
                                   "<ff:faceFap id=\"%s\"> takes <ff:fap num value> children, not <%s>", b->id,
                                   (const char *)c->name);
        if (b->nkeys)
            return fface_error_set(r->err, FFACE_EINVAL, r->doc->name, base_xml_line(c), 0,
                                   "<ff:faceFap id=\"%s\"> has both ff:keys and <ff:fap> targets", b->id);
        double num = -1, value = NAN;
        if ((rc = number_attr(r, c, "num", 0, 1, FFACE_NFAPS, &num)) || (rc = number_attr(r, c, "value", 0, -1e5, 1e5, &value)))
            return rc;
        if (num < 1 || num != floor(num) || isnan(value))   /* num < 1: absent (number_attr keeps -1) */
            return fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, base_xml_line(c), 0,
                                   "<ff:fap> needs num (an integer FAP number) and value");
        for (size_t i = 0; i < b->nfaps; i++)
            if (b->fap[i] == (int)num)
                return fface_error_set(r->err, FFACE_EDUP, r->doc->name, base_xml_line(c), 0, "FAP %d given twice", (int)num);
        if (b->nfaps >= FFACE_NFAPS) return fface_error_set(r->err, FFACE_ERANGE, r->doc->name, b->line, 0, "too many FAPs");
        b->fap[b->nfaps] = (int)num;
        b->value[b->nfaps++] = value;
    }
    if (!rc && b->nfaps == 0 && b->nkeys == 0)
        rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0, "<ff:faceFap id=\"%s\"> moves no FAP", b->id);
    return rc;
}

static int read_head(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    static const char *const lexemes[] = {"NOD", "SHAKE", "TILT", "TILT_LEFT", "TILT_RIGHT", NULL};
    double rep = 1;
    b->amount = 0.5;
    int rc = enum_attr(r, node, "lexeme", lexemes, b->lexeme, sizeof b->lexeme, "");
    if (!rc && !b->lexeme[0])
        rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0, "<head id=\"%s\"> lacks the required attribute 'lexeme'", b->id);
    if (!rc) rc = number_attr(r, node, "amount", 0, -1, 1, &b->amount);
    if (!rc) rc = number_attr(r, node, "repetition", 0, 1, 20, &rep);
    if (!rc && rep != floor(rep))
        rc = fface_error_set(r->err, FFACE_ERANGE, r->doc->name, b->line, 0, "<head id=\"%s\"> repetition %g is not an integer", b->id, rep);
    b->repetition = (int)rep;
    if (!rc) rc = read_keys(r, node, b, 3);
    return rc;
}

static int read_gaze(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    static const char *const influences[] = {"EYES", "HEAD", "NECK", "SHOULDER", "WAIST", "WHOLE", NULL};
    static const char *const dirs[] = {"RIGHT", "LEFT", "UP", "DOWN", "UPRIGHT", "UPLEFT", "DOWNLEFT", "DOWNRIGHT", NULL};
    int rc = copy_attr(r, node, "target", 0, b->target, sizeof b->target, "");
    if (!rc && !b->target[0])
        rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0, "<gaze id=\"%s\"> lacks the required attribute 'target'", b->id);
    if (!rc) rc = enum_attr(r, node, "influence", influences, b->influence, sizeof b->influence, "EYES");
    if (!rc) rc = enum_attr(r, node, "offsetDirection", dirs, b->direction, sizeof b->direction, "");
    if (!rc) rc = number_attr(r, node, "offsetAngle", 0, 0, 90, &b->angle);
    if (!rc) rc = read_keys(r, node, b, 3);   /* the head's part, in BML we wrote */
    double yaw = NAN, pitch = NAN;
    if (!rc) rc = number_attr(r, node, "yaw", 1, -1e5, 1e5, &yaw);
    if (!rc) rc = number_attr(r, node, "pitch", 1, -1e5, 1e5, &pitch);
    if (!rc && isnan(yaw) != isnan(pitch))
        rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0, "<gaze id=\"%s\"> ff:yaw and ff:pitch go together", b->id);
    b->exact_eyes = !isnan(yaw);
    b->yaw = b->exact_eyes ? yaw : 0;
    b->pitch = b->exact_eyes ? pitch : 0;
    return rc;
}

static int read_face(reader *r, xmlNodePtr node, fface_bml_behaviour *b)
{
    static const char *const sides[] = {"BOTH", "LEFT", "RIGHT", NULL};
    b->amount = 0.5;
    int rc = number_attr(r, node, "amount", 0, 0, 1, &b->amount);
    if (rc) return rc;
    if (b->kind == FFACE_BML_FACELEXEME) {
        rc = copy_attr(r, node, "lexeme", 0, b->lexeme, sizeof b->lexeme, "");
        if (!rc && !b->lexeme[0])
            rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0,
                                 "<faceLexeme id=\"%s\"> lacks the required attribute 'lexeme'", b->id);
        if (!rc) rc = read_fap_list(r, node, b);
        return rc ? rc : read_keys(r, node, b, b->nfaps);
    }
    double au = -1;
    rc = number_attr(r, node, "au", 0, 1, 99, &au);
    if (!rc && (au < 0 || au != floor(au)))
        rc = fface_error_set(r->err, FFACE_ESCHEMA, r->doc->name, b->line, 0,
                             "<faceFacs id=\"%s\"> needs au, an action unit number 1..99", b->id);
    b->au = (int)au;
    return rc ? rc : enum_attr(r, node, "side", sides, b->side, sizeof b->side, "BOTH");
}

/* Known behaviours of BML 1.0 that this realiser leaves out, and why. */
static const char *const unrealised[][2] = {
    {"gesture", "a hand gesture (fuzzyface animates a face and a head, no arms)"},
    {"pointing", "a pointing gesture (no arms)"},
    {"posture", "a body posture (no body)"},
    {"postureShift", "a body posture (no body)"},
    {"locomotion", "locomotion (no body)"},
    {"gazeShift", "a lasting change of the rest gaze (not supported: use <gaze>)"},
    {"headDirectionShift", "a lasting change of the rest head pose (not supported)"},
    {"faceShift", "a lasting change of the rest face (not supported)"},
    {"wait", "waiting on events (no event system)"},
    {"constraint", "block constraints (use sync references)"},
};

static const char *behaviour_known_attrs[] = {"id", "start", "ready", "strokeStart", "stroke", "strokeEnd", "relax",
                                             "end", "attackPeak", "lexeme", "amount", "repetition", "au", "side",
                                             "target", "influence", "offsetDirection", "offsetAngle", NULL};

static int add_behaviour(reader *r, xmlNodePtr node, fface_bml_kind kind, const char *id)
{
    fface_bml_doc *d = r->doc;
    if (base_grow((void **)&d->items, &r->cap_items, d->n, sizeof *d->items)) return oom(r);
    fface_bml_behaviour *b = &d->items[d->n++];
    memset(b, 0, sizeof *b);
    b->kind = kind;
    b->line = base_xml_line(node);
    b->repetition = 1;
    b->amount = 1;
    snprintf(b->id, sizeof b->id, "%s", id);
    int rc = read_syncs(r, node, b);
    if (!rc) rc = copy_attr(r, node, "track", 1, b->track, sizeof b->track, id);
    if (rc) return rc;
    switch (kind) {
    case FFACE_BML_HEAD: rc = read_head(r, node, b); break;
    case FFACE_BML_GAZE: rc = read_gaze(r, node, b); break;
    case FFACE_BML_FACEFAP: rc = read_face_fap(r, node, b); break;
    default: rc = read_face(r, node, b); break;
    }
    return rc ? rc : warn_attrs(r, node, id, behaviour_known_attrs);
}

static int id_taken(const fface_bml_doc *d, const char *id, long *line)
{
    if (d->speech_id[0] && !strcmp(d->speech_id, id)) {
        *line = d->speech_line;
        return 1;
    }
    for (size_t i = 0; i < d->n; i++)
        if (!strcmp(d->items[i].id, id)) {
            *line = d->items[i].line;
            return 1;
        }
    return 0;
}

static int read_element(reader *r, xmlNodePtr c);

static int read_children(reader *r, xmlNodePtr parent)
{
    int rc = FFACE_OK;
    for (xmlNodePtr c = base_xml_element(parent->children); c && !rc; c = base_xml_element(c->next))
        rc = read_element(r, c);
    return rc;
}

static int read_element(reader *r, xmlNodePtr c)
{
    fface_bml_doc *d = r->doc;
    long line = base_xml_line(c);
    const char *name = (const char *)c->name;
    if (is_bml(c, "required")) return read_children(r, c);   /* its behaviours are ours anyway */
    if (!in_bml(c) && !in_ff(c) && !(in_ext(c) && !strcmp(name, "faceFacs")))
        return warn(d, line, "<%s:%s> skipped: an extension of another namespace (%s)",
                    c->ns->prefix ? (const char *)c->ns->prefix : "", name, ns_of(c)) ? oom(r) : FFACE_OK;
    char id[FFACE_BML_NAME];
    int rc = copy_attr(r, c, "id", 0, id, sizeof id, "");
    if (rc) return rc;
    for (size_t i = 0; in_bml(c) && i < sizeof unrealised / sizeof *unrealised; i++)
        if (!strcmp(name, unrealised[i][0]))
            return warn(d, line, "<%s id=\"%s\"> skipped: %s", name, id, unrealised[i][1]) ? oom(r) : FFACE_OK;
    /* ff: 1 our namespace, 0 BML's; faceFacs of the core extensions' namespace (or of BML's) */
    static const struct { const char *name; int ff; fface_bml_kind kind; } kinds[] = {
        {"speech", 0, FFACE_BML_SPEECH},   {"faceLexeme", 0, FFACE_BML_FACELEXEME}, {"faceFacs", 0, FFACE_BML_FACEFACS},
        {"head", 0, FFACE_BML_HEAD},       {"gaze", 0, FFACE_BML_GAZE},             {"faceFap", 1, FFACE_BML_FACEFAP}};
    for (size_t i = 0; i < sizeof kinds / sizeof *kinds; i++) {
        if (strcmp(name, kinds[i].name) || kinds[i].ff != in_ff(c)) continue;
        long old;
        if (!id[0])
            return fface_error_set(r->err, FFACE_ESCHEMA, d->name, line, 0, "<%s> lacks the required attribute 'id'", name);
        if (strchr(id, ':'))
            return fface_error_set(r->err, FFACE_ESCHEMA, d->name, line, 0, "<%s> id '%s' contains ':'", name, id);
        if (id_taken(d, id, &old))
            return fface_error_set(r->err, FFACE_EDUP, d->name, line, 0, "<%s> id '%s' already given on line %ld", name, id, old);
        return kinds[i].kind == FFACE_BML_SPEECH ? read_speech(r, c, id) : add_behaviour(r, c, kinds[i].kind, id);
    }
    return fface_error_set(r->err, FFACE_ENOTFOUND, d->name, line, 0, "unknown %s behaviour <%s%s>",
                           in_ff(c) ? "fuzzyface extension" : "BML", in_ff(c) ? "ff:" : "", name);
}

static int read_block(reader *r, xmlDocPtr xml)
{
    fface_bml_doc *d = r->doc;
    xmlNodePtr root = xmlDocGetRootElement(xml);
    if (!root || strcmp((const char *)root->name, "bml") || !in_bml(root))
        return fface_error_set(r->err, FFACE_ESCHEMA, d->name, root ? base_xml_line(root) : 0, 0,
                               "the root element is <%s>%s, not <bml> of %s", root ? (const char *)root->name : "",
                               root && root->ns ? " of another namespace" : "", FFACE_BML_NS);
    int rc = copy_attr(r, root, "id", 0, d->id, sizeof d->id, "");
    if (!rc && !d->id[0]) rc = warn(d, base_xml_line(root), "<bml> has no id (BML 1.0 requires one)") ? oom(r) : FFACE_OK;
    d->duration = -1;
    if (!rc) rc = number_attr(r, root, "duration", 1, 0, 1e5, &d->duration);
    static const char *const known[] = {"id", "characterId", NULL};
    if (!rc) rc = warn_attrs(r, root, d->id, known);
    xmlChar *lang = xmlNodeGetLang(root);
    if (lang) snprintf(d->speech->lang, sizeof d->speech->lang, "%s", (const char *)lang);
    xmlFree(lang);
    return rc ? rc : read_children(r, root);
}

void fface_bml_free(fface_bml_doc *doc)
{
    if (!doc) return;
    for (size_t i = 0; i < doc->n; i++) {
        for (size_t k = 0; k < doc->items[i].nkeys; k++) free(doc->items[i].keys[k].v);
        free(doc->items[i].keys);
    }
    fface_apml_free(doc->speech);
    BASE_FREE(doc->items, doc->points, doc->warnings, doc->name, doc);
}

int fface_bml_read_memory(const char *data, size_t len, const char *name, fface_bml_doc **out, fface_error *err)
{
    *out = NULL;
    if (!name) name = "<memory>";
    fface_bml_doc *d = calloc(1, sizeof *d);
    if (d) {
        d->name = base_strdup(name);
        d->speech = calloc(1, sizeof *d->speech);
    }
    if (!d || !d->name || !d->speech || !(d->speech->name = base_strdup(name))) {
        fface_bml_free(d);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    reader r = {.err = err, .doc = d};
    xmlDocPtr xml = base_xml_parse(data, len, name, 0, NULL, err);
    int rc = xml ? read_block(&r, xml) : err ? err->code : FFACE_EPARSE;
    xmlFreeDoc(xml);
    return BASE_HAND_OVER(rc, out, d, fface_bml_free);
}

BASE_DEFINE_LOAD(fface_bml_load, fface_bml_doc, fface_bml_read_memory, BASE_XML_MAX_BYTES)
