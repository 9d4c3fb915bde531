/* `fuzzyface analyze`: the writers of its results (CSV tables of frames and episodes, one JSON
 * document), see analyze_out.h.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "analyze_out.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "common/cli.h"
#include "common/number.h"
#include "fuzzyface/plot.h"
#include "fuzzyface/similarity.h"

static const char *status_name(unsigned char st)
{
    switch (st) {
    case FFACE_AU_FRAME_OK: return "ok";
    case FFACE_AU_FRAME_FAILED: return "failed";
    case FFACE_AU_FRAME_LOW_CONFIDENCE: return "low_confidence";
    case FFACE_AU_FRAME_NO_FACE: return "no_face";
    default: return "missing";
    }
}

static void put_fixed(FILE *fp, double x, int precision)
{
    char buf[64];
    if (isnan(x))
        return;
    fface_similarity_format(x, precision, buf, sizeof buf);
    fputs(buf, fp);
}

static void put_short(FILE *fp, double x)
{
    char buf[64];
    fputs(number_format(x, 0, buf, sizeof buf), fp);
}

static const char *expr_name(const an_report *r, size_t i)
{
    return r->a->lib->expr[i].name;
}

/* ---- CSV ---- */

static void frames_header(FILE *fp, const an_report *r)
{
    fputs("frame,time,status,rank,expression,similarity", fp);
    for (size_t k = 0; k < r->a->n_areas; k++) {
        fputc(',', fp);
        fface_plot_csv_field(fp, r->a->areas->area_name[k]);
    }
    fputc('\n', fp);
}

static void frame_rows(FILE *fp, const an_report *r, size_t t)
{
    const fface_analysis *a = r->a;
    if (r->s->status[t] != FFACE_AU_FRAME_OK) {
        fprintf(fp, "%ld,", r->s->frame[t]);
        put_short(fp, r->s->time[t]);
        fprintf(fp, ",%s,,,", status_name(r->s->status[t]));
        for (size_t k = 0; k < a->n_areas; k++)
            fputc(',', fp);
        fputc('\n', fp);
        return;
    }
    for (size_t i = 0; i < a->k; i++) {
        size_t e = a->nearest[t * a->k + i];
        if (e == (size_t)-1)
            break;
        fprintf(fp, "%ld,", r->s->frame[t]);
        put_short(fp, r->s->time[t]);
        fprintf(fp, ",ok,%zu,", i + 1);
        fface_plot_csv_field(fp, expr_name(r, e));
        fputc(',', fp);
        put_fixed(fp, a->sim[t * a->n_expr + e], r->precision);
        for (size_t k = 0; k < a->n_areas; k++) {
            fputc(',', fp);
            put_fixed(fp, a->nearest_areas[(t * a->k + i) * a->n_areas + k], r->precision);
        }
        fputc('\n', fp);
    }
}

int an_write_frames_csv(FILE *fp, const an_report *r)
{
    frames_header(fp, r);
    for (size_t t = 0; t < r->s->n_frames; t++)
        frame_rows(fp, r, t);
    return ferror(fp) ? FFACE_EIO : FFACE_OK;
}

static const char *basic_name(const an_report *r, const fface_episode *e)
{
    if (!r->ctx || !e->clues.valid)
        return NULL;
    return fface_complex_basic(r->ctx, e->clues.basic)->name;
}

int an_write_episodes_csv(FILE *fp, const an_report *r)
{
    fputs("episode,expression,onset_frame,onset,apex_frame,apex,offset_frame,offset,peak,mean,basic,"
          "basic_similarity,reliable_min,description\n", fp);
    const fface_au_series *s = r->s;
    for (size_t i = 0; i < r->a->n_episodes; i++) {
        const fface_episode *e = &r->a->episode[i];
        fprintf(fp, "%zu,", i + 1);
        fface_plot_csv_field(fp, expr_name(r, e->expr));
        size_t at[3] = {e->onset, e->apex, e->offset};
        for (int k = 0; k < 3; k++) {
            fprintf(fp, ",%ld,", s->frame[at[k]]);
            put_short(fp, s->time[at[k]]);
        }
        fputc(',', fp);
        put_fixed(fp, e->peak, r->precision);
        fputc(',', fp);
        put_fixed(fp, e->mean, r->precision);
        fputc(',', fp);
        fface_plot_csv_field(fp, basic_name(r, e));
        fputc(',', fp);
        if (e->clues.valid)
            put_fixed(fp, e->clues.basic_similarity, r->precision);
        fputc(',', fp);
        if (e->clues.valid)
            put_fixed(fp, e->clues.reliable_min, r->precision);
        fputc(',', fp);
        char line[1024];
        fface_plot_csv_field(fp, fface_analysis_describe(r->a, s, r->ctx, e, line, sizeof line));
        fputc('\n', fp);
    }
    return ferror(fp) ? FFACE_EIO : FFACE_OK;
}

/* ---- JSON: the framing written here, every value serialised by jansson ---- */

typedef struct jw {
    FILE *fp;
    int precision;
    int failed;
} jw;

static void jput(jw *w, json_t *j)
{
    /* 15 significant digits print the times of trackers (milliseconds) and the degrees rounded to
     * P <= 14 decimals as written; P + 1 digits beyond that. */
    int digits = w->precision + 1 > 15 ? w->precision + 1 : 15;
    char *text = j ? json_dumps(j, JSON_ENCODE_ANY | JSON_COMPACT | JSON_REAL_PRECISION(digits)) : NULL;
    if (!text)
        w->failed = 1;
    else
        fputs(text, w->fp);
    free(text);
    json_decref(j);
}

/* A degree rounded to the report's decimals (null for NaN): P + 1 significant digits print it. */
static json_t *jnum(const jw *w, double x)
{
    if (!isfinite(x))
        return json_null();
    double scale = pow(10.0, w->precision);
    return json_real(round(x * scale) / scale);
}

static json_t *names_json(const char *const *names, size_t n)
{
    json_t *a = json_array();
    for (size_t i = 0; a && i < n; i++)
        json_array_append_new(a, json_string(names[i] ? names[i] : ""));
    return a;
}

static json_t *at_json(const an_report *r, size_t t)
{
    return json_pack("{s:I, s:f}", "frame", (json_int_t)r->s->frame[t], "time", r->s->time[t]);
}

static json_t *areas_json(const jw *w, const fface_areamap *m, const double *v)
{
    json_t *o = json_object();
    for (int k = 0; o && k < m->n_areas; k++)
        json_object_set_new(o, m->area_name[k], jnum(w, v[k]));
    return o;
}

static json_t *clues_json(const jw *w, const an_report *r, const fface_clues *c)
{
    if (!r->ctx || !c->valid)
        return json_null();
    const fface_areamap *m = fface_complex_areamap(r->ctx);
    json_t *rel = json_object();
    for (int k = 0; rel && k < m->n_areas; k++)
        if (c->reliable[k])
            json_object_set_new(rel, m->area_name[k], jnum(w, c->presence[k]));
    return json_pack("{s:s, s:o, s:o, s:o, s:o, s:o}", "basic", fface_complex_basic(r->ctx, c->basic)->name,
                     "basic_similarity", jnum(w, c->basic_similarity), "felt", areas_json(w, m, c->felt), "fake",
                     areas_json(w, m, c->fake), "reliable", rel, "reliable_min", jnum(w, c->reliable_min));
}

static json_t *episode_json(const jw *w, const an_report *r, size_t i)
{
    const fface_episode *e = &r->a->episode[i];
    char line[1024];
    return json_pack("{s:s, s:o, s:o, s:o, s:o, s:o, s:o, s:s}", "expression", expr_name(r, e->expr), "onset",
                     at_json(r, e->onset), "apex", at_json(r, e->apex), "offset", at_json(r, e->offset), "peak",
                     jnum(w, e->peak), "mean", jnum(w, e->mean), "clues", clues_json(w, r, &r->a->episode[i].clues),
                     "description", fface_analysis_describe(r->a, r->s, r->ctx, e, line, sizeof line));
}

static json_t *settings_json(const an_report *r)
{
    json_t *base = json_null();
    if (r->baseline) {
        base = json_object();
        for (size_t j = 0; base && j < r->s->n_aus; j++) {
            char name[16];
            snprintf(name, sizeof name, "AU%02d", r->s->au[j]);
            json_object_set_new(base, name, json_real(r->baseline_value[j]));
        }
    }
    const char *smooth = fface_smooth_kind_name(r->smooth->kind);
    return json_pack("{s:s, s:s, s:f, s:I, s:I, s:s, s:s, s:s, s:s, s:s, s:{s:s, s:f, s:f}, s:o, s:f, s:f, s:I}",
                     "input", r->input, "input_format", fface_aucsv_format_name(r->s->format), "fps", r->s->fps,
                     "frames_total", (json_int_t)r->s->n_frames, "frames_missing", (json_int_t)r->s->n_missing,
                     "library", r->library, "au_library", r->aulib, "profile", r->profile, "measure", r->measure,
                     "owa", r->owa, "smooth", "kind", smooth ? smooth : "none", "window", r->smooth->window,
                     "alpha", r->smooth->alpha, "baseline", base, "threshold", r->opts->threshold, "min_duration",
                     r->opts->min_duration, "nearest", (json_int_t)r->a->k);
}

static json_t *frame_json(const jw *w, const an_report *r, size_t t)
{
    const fface_analysis *a = r->a;
    json_t *f = json_pack("{s:I, s:f, s:s}", "frame", (json_int_t)r->s->frame[t], "time", r->s->time[t], "status",
                          status_name(r->s->status[t]));
    if (!f || r->s->status[t] != FFACE_AU_FRAME_OK)
        return f;
    json_t *sim = json_array(), *near = json_array();
    for (size_t j = 0; sim && j < a->n_expr; j++)
        json_array_append_new(sim, jnum(w, a->sim[t * a->n_expr + j]));
    for (size_t i = 0; near && i < a->k && a->nearest[t * a->k + i] != (size_t)-1; i++) {
        size_t e = a->nearest[t * a->k + i];
        json_t *n = json_pack("{s:s, s:o}", "expression", expr_name(r, e), "similarity", jnum(w, a->sim[t * a->n_expr + e]));
        if (n && a->nearest_areas)
            json_object_set_new(n, "areas", areas_json(w, a->areas, a->nearest_areas + (t * a->k + i) * a->n_areas));
        json_array_append_new(near, n);
    }
    json_object_set_new(f, "similarity", sim);
    json_object_set_new(f, "nearest", near);
    return f;
}

int an_write_json(FILE *fp, const an_report *r)
{
    jw w = {fp, r->precision, 0};
    const fface_analysis *a = r->a;
    const char **names = malloc((a->n_expr ? a->n_expr : 1) * sizeof *names);
    if (!names)
        return FFACE_ENOMEM;
    for (size_t i = 0; i < a->n_expr; i++)
        names[i] = expr_name(r, i);
    fputs("{\"fuzzyface\":\"analysis\",\"settings\":", fp);
    jput(&w, settings_json(r));
    fputs(",\n\"expressions\":", fp);
    jput(&w, names_json(names, a->n_expr));
    free(names);
    fputs(",\n\"areas\":", fp);
    json_t *areas = json_array();
    for (size_t k = 0; areas && k < a->n_areas; k++)
        json_array_append_new(areas, json_string(a->areas->area_name[k]));
    jput(&w, areas);
    fputs(",\n\"episodes\":[", fp);
    for (size_t i = 0; i < a->n_episodes; i++) {
        fputs(i ? ",\n" : "\n", fp);
        jput(&w, episode_json(&w, r, i));
    }
    fputs("],\n\"frames\":[", fp);
    for (size_t t = 0; t < r->s->n_frames; t++) {
        fputs(t ? ",\n" : "\n", fp);
        jput(&w, frame_json(&w, r, t));
    }
    fputs("]}\n", fp);
    if (w.failed)
        return FFACE_ENOMEM;
    return ferror(fp) ? FFACE_EIO : FFACE_OK;
}
