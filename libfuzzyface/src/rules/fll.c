/* FLL parser: reads the subset of fuzzylite's text format documented in rules/README.md into an
 * fface_engine. Line oriented ("key: value"), '#' starts a comment, CRLF and tabs are tolerated.
 * Every syntax error is reported as "file:line:column: expected ...", everything fuzzylite knows but
 * we do not as "file:line:column: unsupported ...", and nothing is dropped silently (fuzzylite drops
 * a rule it cannot read; we stop).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "rules/rules_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/base.h"

typedef enum { SEC_NONE, SEC_INPUT, SEC_OUTPUT, SEC_BLOCK } section;

/* A token of a value: text [s, s + n) at column col of the current line. */
typedef struct token {
    const char *s;
    size_t n;
    long col;
} token;

#define MAX_TOKENS 4096

typedef struct parser {
    const char *name;
    fface_error *err;
    fface_engine *e;
    long line;
    const char *line_start;
    section sec;
    unsigned seen;          /* keys seen in the current section (duplicate detection) */
    size_t cap_inputs, cap_outputs, cap_blocks, cap_rules, cap_terms;
    token tok[MAX_TOKENS];
    size_t ntok;
} parser;

/* An error at the current line, column col (a macro, so the compiler checks the format against its
 * arguments, none of which may be p->err's own message). */
#define perr(p, code, col, ...) fface_error_set((p)->err, (code), (p)->name, (p)->line, (col), __VA_ARGS__)

static int nomem(parser *p)
{
    return fface_error_set(p->err, FFACE_ENOMEM, p->name, p->line, 0, "out of memory");
}

static bool tok_is(const token *t, const char *word)
{
    return strlen(word) == t->n && memcmp(t->s, word, t->n) == 0;
}

static char *tok_dup(const token *t)
{
    char *s = malloc(t->n + 1);
    if (s) {
        memcpy(s, t->s, t->n);
        s[t->n] = '\0';
    }
    return s;
}

/* Split [s, end) into tokens at whitespace; with parens, '(' and ')' are tokens of their own.
 * Columns count from origin, which is at column origin_col of the line (a copy of part of the line
 * has its own origin: pointers into two buffers must never be subtracted). */
static int tokenize(parser *p, const char *s, const char *end, bool parens, const char *origin, long origin_col)
{
    p->ntok = 0;
    while (s < end) {
        if (isspace((unsigned char)*s)) {
            s++;
            continue;
        }
        if (p->ntok == MAX_TOKENS)
            return perr(p, FFACE_EUNSUPPORTED, origin_col + (long)(s - origin),
                        "unsupported: more than %d words on one line", MAX_TOKENS);
        token *t = &p->tok[p->ntok++];
        t->s = s;
        t->col = origin_col + (long)(s - origin);
        if (parens && (*s == '(' || *s == ')')) {
            t->n = 1;
            s++;
            continue;
        }
        while (s < end && !isspace((unsigned char)*s) && !(parens && (*s == '(' || *s == ')')))
            s++;
        t->n = (size_t)(s - t->s);
    }
    return FFACE_OK;
}

/* Tokens are never empty (tokenize starts one only at a non-space byte). */
static bool valid_name(const token *t)
{
    for (size_t i = 0; i < t->n; i++)
        if (!(isalnum((unsigned char)t->s[i]) || t->s[i] == '_' || t->s[i] == '.'))
            return false;
    return true;
}

static const char *const reserved[] = {"if", "then", "is", "and", "or", "with", "not", "very", "somewhat",
                                       "extremely", "seldom", "any", NULL};

static bool is_reserved(const token *t)
{
    for (const char *const *r = reserved; *r; r++)
        if (tok_is(t, *r))
            return true;
    return false;
}

static int check_name(parser *p, const token *t, const char *what)
{
    if (!valid_name(t))
        return perr(p, FFACE_EPARSE, t->col, "expected a %s name of letters, digits, '_' or '.', found '%.*s'",
                    what, (int)t->n, t->s);
    if (is_reserved(t))
        return perr(p, FFACE_EINVAL, t->col, "the %s name '%.*s' is a reserved word of rules", what, (int)t->n,
                    t->s);
    return FFACE_OK;
}

/* A number as fuzzylite reads it (nan, inf and -inf included). */
static int parse_number(parser *p, const token *t, double *v)
{
    char buf[128];
    if (t->n >= sizeof buf)
        return perr(p, FFACE_EPARSE, t->col, "expected a number, found '%.*s'", (int)t->n, t->s);
    memcpy(buf, t->s, t->n);
    buf[t->n] = '\0';
    if (strcmp(buf, "nan") == 0 || strcmp(buf, "inf") == 0 || strcmp(buf, "-inf") == 0) {
        *v = buf[0] == 'n' ? NAN : buf[0] == '-' ? -INFINITY : INFINITY;
        return FFACE_OK;
    }
    char *endp;
    errno = 0;
    double x = strtod(buf, &endp);
    /* (a finite number strtod took whole starts with a sign, a digit or '.': tokens hold no space) */
    if (*endp != '\0' || errno == ERANGE || !isfinite(x))
        return perr(p, FFACE_EPARSE, t->col, "expected a number, found '%s'", buf);
    *v = x;
    return FFACE_OK;
}

static int parse_finite(parser *p, const token *t, double *v)
{
    int rc = parse_number(p, t, v);
    if (!rc && !isfinite(*v))
        return perr(p, FFACE_EINVAL, t->col, "expected a finite number, found '%.*s'", (int)t->n, t->s);
    return rc;
}

static int expect_count(parser *p, size_t want, long col, const char *what)
{
    if (p->ntok == want)
        return FFACE_OK;
    if (p->ntok < want)
        return perr(p, FFACE_EPARSE, col, "expected %s", what);
    return perr(p, FFACE_EPARSE, p->tok[want].col, "expected end of line after %s", what);
}

static int parse_bool(parser *p, long col, bool *v)
{
    int rc = expect_count(p, 1, col, "'true' or 'false'");
    if (rc)
        return rc;
    if (tok_is(&p->tok[0], "true") || tok_is(&p->tok[0], "false")) {
        *v = tok_is(&p->tok[0], "true");
        return FFACE_OK;
    }
    return perr(p, FFACE_EPARSE, p->tok[0].col, "expected 'true' or 'false', found '%.*s'", (int)p->tok[0].n,
                p->tok[0].s);
}

/* ---- norms, defuzzifiers, activation ----------------------------------------------------- */

static int parse_norm(parser *p, long col, bool tnorm, norm_kind *k)
{
    const char *what = tnorm ? "a T-norm" : "an S-norm";
    int rc = expect_count(p, 1, col, what);
    if (rc)
        return rc;
    const token *t = &p->tok[0];
    if (tok_is(t, "none")) {
        *k = NORM_NONE;
        return FFACE_OK;
    }
    int lo = tnorm ? TNORM_MINIMUM : SNORM_MAXIMUM, hi = tnorm ? TNORM_NILPOTENT_MINIMUM : SNORM_UNBOUNDED_SUM;
    for (int i = lo; i <= hi; i++)
        if (tok_is(t, rules_norm_name((norm_kind)i))) {
            *k = (norm_kind)i;
            return FFACE_OK;
        }
    for (int i = TNORM_MINIMUM; i < NORM_NKINDS; i++)
        if (tok_is(t, rules_norm_name((norm_kind)i)))
            return perr(p, FFACE_EPARSE, t->col, "expected %s, found the %s '%.*s'", what,
                        tnorm ? "S-norm" : "T-norm", (int)t->n, t->s);
    return perr(p, FFACE_EUNSUPPORTED, t->col, "unsupported %s '%.*s'", tnorm ? "T-norm" : "S-norm", (int)t->n,
                t->s);
}

static int parse_resolution(parser *p, const token *t, int *res)
{
    double v = 0;
    if (parse_number(p, t, &v) || !(v >= 1 && v <= 1e8 && v == floor(v)))
        return perr(p, FFACE_EPARSE, t->col, "expected a resolution (an integer from 1 to 100000000), found '%.*s'",
                    (int)t->n, t->s);
    *res = (int)v;
    return FFACE_OK;
}

static int parse_defuzzifier(parser *p, long col, rules_var *v)
{
    static const struct { const char *name; defuzz_kind k; } integral[] = {
        {"Centroid", DEFUZZ_CENTROID}, {"Bisector", DEFUZZ_BISECTOR}, {"MeanOfMaximum", DEFUZZ_MEAN_OF_MAXIMUM},
        {"SmallestOfMaximum", DEFUZZ_SMALLEST_OF_MAXIMUM}, {"LargestOfMaximum", DEFUZZ_LARGEST_OF_MAXIMUM}};
    if (p->ntok == 0)
        return perr(p, FFACE_EPARSE, col, "expected a defuzzifier");
    const token *t = &p->tok[0];
    v->resolution = RULES_DEFAULT_RESOLUTION;
    v->wtype = WEIGHTED_AUTOMATIC;
    if (tok_is(t, "none")) {
        v->defuzz = DEFUZZ_NONE;
        return expect_count(p, 1, col, "'none'");
    }
    for (size_t i = 0; i < sizeof integral / sizeof integral[0]; i++) {
        if (!tok_is(t, integral[i].name))
            continue;
        v->defuzz = integral[i].k;
        if (p->ntok == 1)
            return FFACE_OK;
        if (p->ntok > 2)
            return perr(p, FFACE_EPARSE, p->tok[2].col, "expected end of line after the resolution");
        if (integral[i].k == DEFUZZ_CENTROID && tok_is(&p->tok[1], "exact")) {
            v->defuzz = DEFUZZ_CENTROID_EXACT;
            return FFACE_OK;
        }
        return parse_resolution(p, &p->tok[1], &v->resolution);
    }
    if (tok_is(t, "WeightedAverage") || tok_is(t, "WeightedSum")) {
        v->defuzz = tok_is(t, "WeightedAverage") ? DEFUZZ_WEIGHTED_AVERAGE : DEFUZZ_WEIGHTED_SUM;
        if (p->ntok == 1)
            return FFACE_OK;
        if (p->ntok > 2)
            return perr(p, FFACE_EPARSE, p->tok[2].col, "expected end of line after the type");
        const token *ty = &p->tok[1];
        if (tok_is(ty, "Automatic") || tok_is(ty, "TakagiSugeno") || tok_is(ty, "Tsukamoto")) {
            v->wtype = tok_is(ty, "Automatic") ? WEIGHTED_AUTOMATIC
                       : tok_is(ty, "TakagiSugeno") ? WEIGHTED_TAKAGI_SUGENO : WEIGHTED_TSUKAMOTO;
            return FFACE_OK;
        }
        return perr(p, FFACE_EPARSE, ty->col, "expected 'Automatic', 'TakagiSugeno' or 'Tsukamoto', found '%.*s'",
                    (int)ty->n, ty->s);
    }
    return perr(p, FFACE_EUNSUPPORTED, t->col, "unsupported defuzzifier '%.*s'", (int)t->n, t->s);
}

static int parse_count(parser *p, const token *t, int *n)
{
    double v = 0;
    if (parse_number(p, t, &v) || !(v >= 0 && v <= 1e9 && v == floor(v)))
        return perr(p, FFACE_EPARSE, t->col, "expected a number of rules, found '%.*s'", (int)t->n, t->s);
    *n = (int)v;
    return FFACE_OK;
}

static int parse_threshold_activation(parser *p, long col, rules_block *b)
{
    int rc = expect_count(p, 3, col, "a comparison and a value after 'Threshold'");
    if (rc)
        return rc;
    for (int c = CMP_LT; c <= CMP_GT; c++)
        if (tok_is(&p->tok[1], rules_comparison_name((comparison_kind)c))) {
            b->act_cmp = (comparison_kind)c;
            return parse_finite(p, &p->tok[2], &b->act_threshold);
        }
    return perr(p, FFACE_EPARSE, p->tok[1].col, "expected a comparison (<, <=, ==, !=, >=, >), found '%.*s'",
                (int)p->tok[1].n, p->tok[1].s);
}

static int parse_activation(parser *p, long col, rules_block *b)
{
    if (p->ntok == 0)
        return perr(p, FFACE_EPARSE, col, "expected an activation method");
    const token *t = &p->tok[0];
    b->act_given = true;
    b->act_count = 1;
    b->act_threshold = 0.0;
    if (tok_is(t, "General") || tok_is(t, "none")) {
        b->activation = ACT_GENERAL;
        return expect_count(p, 1, col, "an activation method");
    }
    if (tok_is(t, "First") || tok_is(t, "Last")) {
        b->activation = tok_is(t, "First") ? ACT_FIRST : ACT_LAST;
        if (p->ntok == 1)
            return FFACE_OK;
        int rc = expect_count(p, 3, col, "a number of rules and a threshold (or neither)");
        if (!rc)
            rc = parse_count(p, &p->tok[1], &b->act_count);
        return rc ? rc : parse_finite(p, &p->tok[2], &b->act_threshold);
    }
    if (tok_is(t, "Highest") || tok_is(t, "Lowest")) {
        b->activation = tok_is(t, "Highest") ? ACT_HIGHEST : ACT_LOWEST;
        int rc = expect_count(p, 2, col, "a number of rules after the activation method");
        return rc ? rc : parse_count(p, &p->tok[1], &b->act_count);
    }
    if (tok_is(t, "Threshold")) {
        b->activation = ACT_THRESHOLD;
        return parse_threshold_activation(p, col, b);
    }
    for (int i = TNORM_MINIMUM; i <= TNORM_NILPOTENT_MINIMUM; i++)
        if (tok_is(t, rules_norm_name((norm_kind)i)))
            return perr(p, FFACE_EUNSUPPORTED, t->col,
                        "unsupported: 'activation: %.*s' is fuzzylite 5 syntax; write 'implication: %.*s'",
                        (int)t->n, t->s, (int)t->n, t->s);
    return perr(p, FFACE_EUNSUPPORTED, t->col, "unsupported activation method '%.*s'", (int)t->n, t->s);
}

/* ---- terms -------------------------------------------------------------------------------- */

/* Parameters each class needs (the height may follow); -1: Discrete and Linear, read apart. */
static const int term_params[TERM_NKINDS] = {3, 4, 2, 2, 1, -1, 2, 3, 2, -1, 2, 2, 4, 2, 2, 2, 4, 4, 4};

static bool term_has_height(term_kind k)
{
    return k != TERM_CONSTANT && k != TERM_LINEAR;
}

static int check_order(parser *p, const rules_term *t)
{
    const double *v = t->p;
    bool ok = true;
    const char *rule = "";
    switch (t->kind) {
    case TERM_TRIANGLE: ok = v[0] <= v[1] && v[1] <= v[2]; rule = "a <= b <= c"; break;
    case TERM_TRAPEZOID: case TERM_PISHAPE:
        ok = v[0] <= v[1] && v[1] <= v[2] && v[2] <= v[3]; rule = "a <= b <= c <= d"; break;
    case TERM_RECTANGLE: ok = v[0] <= v[1]; rule = "start <= end"; break;
    case TERM_SSHAPE: case TERM_ZSHAPE: ok = v[0] < v[1]; rule = "start < end"; break;
    case TERM_GAUSSIAN: case TERM_COSINE: case TERM_SPIKE: ok = v[1] > 0; rule = "a positive width"; break;
    case TERM_BELL: ok = v[1] != 0; rule = "a non-zero width"; break;
    case TERM_GAUSSIANPRODUCT: ok = v[1] > 0 && v[3] > 0; rule = "positive widths"; break;
    case TERM_DISCRETE:
        for (size_t i = 1; i < t->nxy / 2; i++)
            ok = ok && t->xy[2 * i] > t->xy[2 * (i - 1)];
        rule = "strictly increasing x";
        break;
    default: break;
    }
    if (!ok)
        return perr(p, FFACE_EINVAL, p->tok[2].col, "parameters of %s term '%s' out of order: expected %s",
                    rules_term_class(t->kind), t->name, rule);
    return FFACE_OK;
}

static int read_param(parser *p, const token *tk, term_kind k, double *v)
{
    int rc = parse_number(p, tk, v);
    if (rc)
        return rc;
    bool inf_ok = k == TERM_TRIANGLE || k == TERM_TRAPEZOID;
    if (isnan(*v) || (!inf_ok && !isfinite(*v)))
        return perr(p, FFACE_EINVAL, tk->col, "expected a finite parameter for %s, found '%.*s'",
                    rules_term_class(k), (int)tk->n, tk->s);
    return FFACE_OK;
}

static int read_list(parser *p, rules_term *t)
{
    size_t n = p->ntok - 2;
    bool pairs = t->kind == TERM_DISCRETE;
    if (pairs && n < 2)
        return perr(p, FFACE_EPARSE, p->ntok > 2 ? p->tok[2].col : p->tok[1].col + (long)p->tok[1].n,
                    "expected pairs 'x y' for Discrete term '%s'", t->name);
    t->xy = malloc((n ? n : 1) * sizeof *t->xy);
    if (!t->xy)
        return nomem(p);
    for (size_t i = 0; i < n; i++) {
        int rc = read_param(p, &p->tok[2 + i], t->kind, &t->xy[i]);
        if (rc)
            return rc;
    }
    t->nxy = n;
    if (pairs && n % 2 == 1) {
        t->height = t->xy[--t->nxy];
        t->has_height = true;
    }
    return FFACE_OK;
}

static int read_term_params(parser *p, rules_term *t)
{
    if (term_params[t->kind] < 0)
        return read_list(p, t);
    size_t need = (size_t)term_params[t->kind], n = p->ntok - 2;
    bool h = term_has_height(t->kind);
    if (n < need || n > need + (h ? 1 : 0)) {
        long col = n > need ? p->tok[2 + need + (h ? 1 : 0)].col : p->tok[p->ntok - 1].col + (long)p->tok[p->ntok - 1].n;
        return perr(p, FFACE_EPARSE, col, "expected %zu parameters%s for %s term '%s', found %zu", need,
                    h ? " (and an optional height)" : "", rules_term_class(t->kind), t->name, n);
    }
    for (size_t i = 0; i < need; i++) {
        int rc = read_param(p, &p->tok[2 + i], t->kind, &t->p[i]);
        if (rc)
            return rc;
    }
    t->np = need;
    if (n > need) {
        int rc = parse_finite(p, &p->tok[2 + need], &t->height);
        if (rc)
            return rc;
        t->has_height = true;
    }
    return FFACE_OK;
}

static int parse_term(parser *p, long col, rules_var *v)
{
    if (p->ntok < 2)
        return perr(p, FFACE_EPARSE, p->ntok ? p->tok[0].col + (long)p->tok[0].n : col,
                    "expected 'term: NAME CLASS PARAMETERS...'");
    int rc = check_name(p, &p->tok[0], "term");
    if (rc)
        return rc;
    for (size_t i = 0; i < v->nterms; i++)
        if (tok_is(&p->tok[0], v->terms[i].name))
            return perr(p, FFACE_EDUP, p->tok[0].col, "duplicate term '%s' in variable '%s'", v->terms[i].name,
                        v->name);
    int kind = -1;
    for (int k = 0; k < TERM_NKINDS; k++)
        if (tok_is(&p->tok[1], rules_term_class((term_kind)k)))
            kind = k;
    if (kind < 0)
        return perr(p, FFACE_EUNSUPPORTED, p->tok[1].col, "unsupported term class '%.*s'", (int)p->tok[1].n,
                    p->tok[1].s);
    if (base_grow((void **)&v->terms, &p->cap_terms, v->nterms, sizeof *v->terms))
        return nomem(p);
    rules_term *t = &v->terms[v->nterms++];
    t->kind = (term_kind)kind;
    t->height = 1.0;
    t->line = p->line;
    t->column = p->tok[0].col;
    if (!(t->name = tok_dup(&p->tok[0])))
        return nomem(p);
    rc = read_term_params(p, t);
    t->ramp_dir = rules_is_eq(t->p[0], t->p[1]) ? 0 : rules_is_lt(t->p[0], t->p[1]) ? 1 : -1;
    if (rc)
        return rc;
    rules_term_prepare(t);
    return check_order(p, t);
}

/* ---- sections ----------------------------------------------------------------------------- */

static rules_var *current_var(parser *p)
{
    return p->sec == SEC_INPUT ? &p->e->inputs[p->e->ninputs - 1] : &p->e->outputs[p->e->noutputs - 1];
}

static long find_var(const fface_engine *e, const char *s, size_t n, bool *output)
{
    for (size_t i = 0; i < e->ninputs; i++)
        if (strlen(e->inputs[i].name) == n && memcmp(e->inputs[i].name, s, n) == 0) {
            *output = false;
            return (long)i;
        }
    for (size_t i = 0; i < e->noutputs; i++)
        if (strlen(e->outputs[i].name) == n && memcmp(e->outputs[i].name, s, n) == 0) {
            *output = true;
            return (long)i;
        }
    return -1;
}

static int begin_variable(parser *p, bool output, long col)
{
    fface_engine *e = p->e;
    int rc = expect_count(p, 1, col, "a variable name");
    if (!rc)
        rc = check_name(p, &p->tok[0], "variable");
    if (rc)
        return rc;
    bool is_out;
    if (find_var(e, p->tok[0].s, p->tok[0].n, &is_out) >= 0)
        return perr(p, FFACE_EDUP, p->tok[0].col, "duplicate variable '%.*s'", (int)p->tok[0].n, p->tok[0].s);
    rules_var **arr = output ? &e->outputs : &e->inputs;
    size_t *n = output ? &e->noutputs : &e->ninputs;
    if (base_grow((void **)arr, output ? &p->cap_outputs : &p->cap_inputs, *n, sizeof **arr))
        return nomem(p);
    rules_var *v = &(*arr)[(*n)++];
    v->enabled = true;
    v->min = -INFINITY;
    v->max = INFINITY;
    v->default_value = NAN;
    v->resolution = RULES_DEFAULT_RESOLUTION;
    v->line = p->line;
    v->column = p->tok[0].col;
    p->sec = output ? SEC_OUTPUT : SEC_INPUT;
    p->cap_terms = 0;
    return (v->name = tok_dup(&p->tok[0])) ? FFACE_OK : nomem(p);
}

static int begin_block(parser *p, const char *value, long col)
{
    fface_engine *e = p->e;
    if (base_grow((void **)&e->blocks, &p->cap_blocks, e->nblocks, sizeof *e->blocks))
        return nomem(p);
    rules_block *b = &e->blocks[e->nblocks++];
    b->enabled = true;
    b->activation = ACT_GENERAL;
    b->act_count = 1;
    b->first_rule = e->nrules;
    b->line = p->line;
    b->column = col;
    p->sec = SEC_BLOCK;
    return (b->name = base_strdup(value)) ? FFACE_OK : nomem(p);
}

static int parse_range(parser *p, long col, rules_var *v)
{
    int rc = expect_count(p, 2, col, "'range: MIN MAX'");
    if (!rc)
        rc = parse_finite(p, &p->tok[0], &v->min);
    if (!rc)
        rc = parse_finite(p, &p->tok[1], &v->max);
    if (!rc && v->min > v->max)
        rc = perr(p, FFACE_EINVAL, p->tok[0].col, "range of '%s': minimum %g is greater than maximum %g", v->name,
                  v->min, v->max);
    v->has_range = true;
    return rc;
}

/* Keys of a section, each allowed once (term and rule excepted). */
static const char *const var_keys[] = {"description", "enabled", "range", "lock-range", "aggregation",
                                       "defuzzifier", "default", "lock-previous", NULL};
static const char *const block_keys[] = {"description", "enabled", "conjunction", "disjunction", "implication",
                                         "activation", NULL};

static int key_once(parser *p, const char *key, long col, const char *const *keys)
{
    for (unsigned i = 0; keys[i]; i++)
        if (strcmp(keys[i], key) == 0) {
            if (p->seen & (1u << i))
                return perr(p, FFACE_EDUP, col, "duplicate key '%s'", key);
            p->seen |= 1u << i;
            return FFACE_OK;
        }
    return FFACE_OK;
}

static int variable_key(parser *p, const char *key, long kcol, const char *value, long vcol)
{
    rules_var *v = current_var(p);
    bool out = p->sec == SEC_OUTPUT;
    int rc = key_once(p, key, kcol, var_keys);
    if (rc)
        return rc;
    if (strcmp(key, "description") == 0)
        return (v->description = base_strdup(value)) ? FFACE_OK : nomem(p);
    if (strcmp(key, "enabled") == 0)
        return parse_bool(p, vcol, &v->enabled);
    if (strcmp(key, "range") == 0)
        return parse_range(p, vcol, v);
    if (strcmp(key, "lock-range") == 0)
        return parse_bool(p, vcol, &v->lock_range);
    if (strcmp(key, "term") == 0)
        return parse_term(p, vcol, v);
    if (out && strcmp(key, "aggregation") == 0)
        return parse_norm(p, vcol, false, &v->aggregation);
    if (out && strcmp(key, "defuzzifier") == 0)
        return parse_defuzzifier(p, vcol, v);
    if (out && strcmp(key, "lock-previous") == 0)
        return parse_bool(p, vcol, &v->lock_previous);
    if (out && strcmp(key, "default") == 0) {
        rc = expect_count(p, 1, vcol, "a default value");
        return rc ? rc : parse_number(p, &p->tok[0], &v->default_value);
    }
    return perr(p, FFACE_EUNSUPPORTED, kcol, "unsupported key '%s' in %s '%s'", key,
                out ? "OutputVariable" : "InputVariable", v->name);
}

static int parse_rule(parser *p, const char *value, long vcol);

static int block_key(parser *p, const char *key, long kcol, const char *value, long vcol)
{
    rules_block *b = &p->e->blocks[p->e->nblocks - 1];
    int rc = key_once(p, key, kcol, block_keys);
    if (rc)
        return rc;
    if (strcmp(key, "description") == 0)
        return (b->description = base_strdup(value)) ? FFACE_OK : nomem(p);
    if (strcmp(key, "enabled") == 0)
        return parse_bool(p, vcol, &b->enabled);
    if (strcmp(key, "conjunction") == 0)
        return parse_norm(p, vcol, true, &b->conjunction);
    if (strcmp(key, "disjunction") == 0)
        return parse_norm(p, vcol, false, &b->disjunction);
    if (strcmp(key, "implication") == 0)
        return parse_norm(p, vcol, true, &b->implication);
    if (strcmp(key, "activation") == 0)
        return parse_activation(p, vcol, b);
    if (strcmp(key, "rule") == 0)
        return parse_rule(p, value, vcol);
    return perr(p, FFACE_EUNSUPPORTED, kcol, "unsupported key '%s' in RuleBlock", key);
}

static int top_key(parser *p, const char *key, long kcol, const char *value)
{
    fface_engine *e = p->e;
    if (strcmp(key, "Engine") == 0) {
        if (e->name)
            return perr(p, FFACE_EDUP, kcol, "duplicate key 'Engine'");
        return (e->name = base_strdup(value)) ? FFACE_OK : nomem(p);
    }
    if (strcmp(key, "description") == 0 && p->sec == SEC_NONE) {
        if (e->description)
            return perr(p, FFACE_EDUP, kcol, "duplicate engine description");
        return (e->description = base_strdup(value)) ? FFACE_OK : nomem(p);
    }
    return perr(p, FFACE_EPARSE, kcol, "expected 'Engine', 'InputVariable', 'OutputVariable' or 'RuleBlock', found '%s'",
                key);
}

/* One non-empty line: "key: value". */
static int parse_line(parser *p, const char *s, const char *end)
{
    const char *colon = memchr(s, ':', (size_t)(end - s));
    long kcol = (long)(s - p->line_start) + 1;
    if (!colon)
        return perr(p, FFACE_EPARSE, kcol, "expected 'key: value'");
    const char *kend = colon;
    while (kend > s && isspace((unsigned char)kend[-1]))
        kend--;
    char key[64];
    if ((size_t)(kend - s) >= sizeof key || kend == s)
        return perr(p, FFACE_EPARSE, kcol, "expected a key (at most 63 characters) before ':'");
    memcpy(key, s, (size_t)(kend - s));
    key[kend - s] = '\0';
    const char *v = colon + 1;
    while (v < end && isspace((unsigned char)*v))
        v++;
    long vcol = (long)(v - p->line_start) + 1;
    char *value = malloc((size_t)(end - v) + 1);
    if (!value)
        return nomem(p);
    memcpy(value, v, (size_t)(end - v));
    value[end - v] = '\0';
    int rc = tokenize(p, v, end, false, p->line_start, 1);
    if (rc) {
        free(value);
        return rc;
    }
    if (strcmp(key, "InputVariable") == 0 || strcmp(key, "OutputVariable") == 0) {
        p->seen = 0;
        rc = begin_variable(p, key[0] == 'O', vcol);
    } else if (strcmp(key, "RuleBlock") == 0) {
        p->seen = 0;
        rc = begin_block(p, value, vcol);
    } else if (strcmp(key, "Engine") == 0 || p->sec == SEC_NONE) {
        rc = top_key(p, key, kcol, value);
    } else if (p->sec == SEC_BLOCK) {
        rc = block_key(p, key, kcol, value, vcol);
    } else {
        rc = variable_key(p, key, kcol, value, vcol);
    }
    free(value);
    return rc;
}

static int parse_text(parser *p, const char *text, size_t len)
{
    const char *s = text, *end = text + len;
    if (memchr(text, '\0', len))
        return fface_error_set(p->err, FFACE_EPARSE, p->name, 0, 0, "expected text, found a NUL byte");
    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        const char *le = nl ? nl : end;
        p->line++;
        p->line_start = s;
        const char *hash = memchr(s, '#', (size_t)(le - s));
        const char *ce = hash ? hash : le;
        while (ce > s && isspace((unsigned char)ce[-1]))
            ce--;
        const char *b = s;
        while (b < ce && isspace((unsigned char)*b))
            b++;
        if (b < ce) {
            int rc = parse_line(p, b, ce);
            if (rc)
                return rc;
        }
        s = nl ? nl + 1 : end;
    }
    p->line = 0;
    return rules_compile(p->e, p->err);
}

int fface_engine_parse(const char *text, size_t len, const char *name, fface_engine **engine, fface_error *err)
{
    fface_error_clear(err);
    if (!engine || (!text && len))
        return fface_error_set(err, FFACE_EINVAL, name, 0, 0, "no text or no engine to fill");
    *engine = NULL;
    if (len > FFACE_FLL_MAX_BYTES)
        return fface_error_set(err, FFACE_ERANGE, name, 0, 0, "rule base of %zu bytes: at most %zu are accepted",
                               len, FFACE_FLL_MAX_BYTES);
    parser *p = calloc(1, sizeof *p);
    fface_engine *e = calloc(1, sizeof *e);
    if (!p || !e || !(e->file = base_strdup(name ? name : "<fll>"))) {
        free(p);
        rules_engine_destroy(e);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    p->name = e->file;
    p->err = err;
    p->e = e;
    int rc = parse_text(p, text ? text : "", len);
    free(p);
    return BASE_HAND_OVER(rc, engine, e, rules_engine_destroy);
}

/* ---- rules -------------------------------------------------------------------------------- */

typedef struct rule_parser {
    parser *p;
    rules_rule *r;
    size_t pos, cap_nodes, cap_concl, depth;
} rule_parser;

static const token *peek(rule_parser *rp)
{
    return rp->pos < rp->p->ntok ? &rp->p->tok[rp->pos] : NULL;
}

static long end_col(rule_parser *rp)
{
    const parser *p = rp->p;
    if (p->ntok == 0)
        return 1;
    const token *last = &p->tok[p->ntok - 1];
    return last->col + (long)last->n;
}

static int emit(rule_parser *rp, const rules_node *n)
{
    if (base_grow((void **)&rp->r->nodes, &rp->cap_nodes, rp->r->nnodes, sizeof *rp->r->nodes))
        return nomem(rp->p);
    rp->r->nodes[rp->r->nnodes++] = *n;
    if (n->kind == NODE_PROP) {
        if (++rp->depth > rp->r->depth)
            rp->r->depth = rp->depth;
    } else {
        rp->depth--;
    }
    return FFACE_OK;
}

static int hedge_of(const token *t)
{
    for (int h = HEDGE_NOT; h <= HEDGE_ANY; h++)
        if (tok_is(t, rules_hedge_name((hedge_kind)h)))
            return h;
    return -1;
}

/* "VAR is hedge* TERM" (or "... any" in an antecedent). */
static int parse_prop(rule_parser *rp, rules_prop *pr, bool conclusion)
{
    parser *p = rp->p;
    const token *t = peek(rp);
    const char *where = conclusion ? "an output variable" : "a variable";
    if (!t || is_reserved(t) || tok_is(t, "(") || tok_is(t, ")"))
        return perr(p, FFACE_EPARSE, t ? t->col : end_col(rp), "expected %s%s%.*s%s", where,
                    t ? ", found '" : "", t ? (int)t->n : 0, t ? t->s : "", t ? "'" : "");
    long idx = find_var(p->e, t->s, t->n, &pr->output);
    if (idx < 0)
        return perr(p, FFACE_ENOTFOUND, t->col, "unknown variable '%.*s'", (int)t->n, t->s);
    if (conclusion && !pr->output)
        return perr(p, FFACE_EINVAL, t->col, "'%.*s' is an input variable: a conclusion needs an output variable",
                    (int)t->n, t->s);
    pr->var = (size_t)idx;
    const rules_var *v = pr->output ? &p->e->outputs[idx] : &p->e->inputs[idx];
    rp->pos++;
    t = peek(rp);
    if (!t || !tok_is(t, "is"))
        return perr(p, FFACE_EPARSE, t ? t->col : end_col(rp), "expected 'is' after '%s'", v->name);
    rp->pos++;
    for (t = peek(rp); t && hedge_of(t) >= 0; t = peek(rp)) {
        int h = hedge_of(t);
        if (conclusion && h == HEDGE_ANY)
            return perr(p, FFACE_EUNSUPPORTED, t->col, "unsupported: 'any' in a conclusion");
        if (pr->nhedges == RULES_MAX_HEDGES)
            return perr(p, FFACE_EUNSUPPORTED, t->col, "unsupported: more than %d hedges", RULES_MAX_HEDGES);
        pr->hedges[pr->nhedges++] = (hedge_kind)h;
        rp->pos++;
        if (h == HEDGE_ANY) {
            pr->term = -1;
            return FFACE_OK;
        }
    }
    if (!t || is_reserved(t) || tok_is(t, "(") || tok_is(t, ")"))
        return perr(p, FFACE_EPARSE, t ? t->col : end_col(rp), "expected a term of '%s'", v->name);
    for (size_t k = 0; k < v->nterms; k++)
        if (tok_is(t, v->terms[k].name)) {
            pr->term = (long)k;
            rp->pos++;
            return FFACE_OK;
        }
    return perr(p, FFACE_ENOTFOUND, t->col, "unknown term '%.*s' of variable '%s'", (int)t->n, t->s, v->name);
}

static int parse_or(rule_parser *rp);

static int parse_primary(rule_parser *rp)
{
    const token *t = peek(rp);
    if (t && tok_is(t, "(")) {
        rp->pos++;
        int rc = parse_or(rp);
        if (rc)
            return rc;
        t = peek(rp);
        if (!t || !tok_is(t, ")"))
            return perr(rp->p, FFACE_EPARSE, t ? t->col : end_col(rp), "expected ')'");
        rp->pos++;
        return FFACE_OK;
    }
    rules_node n;
    memset(&n, 0, sizeof n);
    n.kind = NODE_PROP;
    int rc = parse_prop(rp, &n.prop, false);
    return rc ? rc : emit(rp, &n);
}

/* One left-associative level of the antecedent grammar: operand (op operand)*, in postfix. "or"
 * binds looser than "and", whose operands are the primaries. */
static int parse_level(rule_parser *rp, bool is_or)
{
    const char *op = is_or ? "or" : "and";
    int rc = is_or ? parse_level(rp, false) : parse_primary(rp);
    while (!rc && peek(rp) && tok_is(peek(rp), op)) {
        rp->pos++;
        if (is_or)
            rp->r->uses_or = true;
        else
            rp->r->uses_and = true;
        rc = is_or ? parse_level(rp, false) : parse_primary(rp);
        if (!rc)
            rc = emit(rp, &(rules_node){.kind = is_or ? NODE_OR : NODE_AND});
    }
    return rc;
}

static int parse_or(rule_parser *rp)
{
    return parse_level(rp, true);
}

static int parse_conclusions(rule_parser *rp)
{
    parser *p = rp->p;
    for (;;) {
        if (base_grow((void **)&rp->r->concl, &rp->cap_concl, rp->r->nconcl, sizeof *rp->r->concl))
            return nomem(p);
        rules_prop *pr = &rp->r->concl[rp->r->nconcl];
        memset(pr, 0, sizeof *pr);
        int rc = parse_prop(rp, pr, true);
        if (rc)
            return rc;
        rp->r->nconcl++;
        const token *t = peek(rp);
        if (!t)
            return FFACE_OK;
        if (tok_is(t, "with")) {
            rp->pos++;
            if (!(t = peek(rp)))
                return perr(p, FFACE_EPARSE, end_col(rp), "expected a weight after 'with'");
            rc = parse_finite(p, t, &rp->r->weight);
            if (rc)
                return rc;
            rp->pos++;
            if ((t = peek(rp)))
                return perr(p, FFACE_EPARSE, t->col, "expected end of rule after the weight");
            return FFACE_OK;
        }
        if (!tok_is(t, "and"))
            return perr(p, FFACE_EPARSE, t->col, "expected 'and', 'with' or end of rule, found '%.*s'", (int)t->n,
                        t->s);
        rp->pos++;
    }
}

static int parse_rule(parser *p, const char *value, long vcol)
{
    fface_engine *e = p->e;
    int rc = tokenize(p, value, value + strlen(value), true, value, vcol);
    if (rc)
        return rc;
    if (base_grow((void **)&e->rules, &p->cap_rules, e->nrules, sizeof *e->rules))
        return nomem(p);
    rules_rule *r = &e->rules[e->nrules++];
    memset(r, 0, sizeof *r);
    r->line = p->line;
    r->column = vcol;
    r->block = e->nblocks - 1;
    r->weight = 1.0;
    e->blocks[r->block].nrules++;
    if (!(r->text = base_strdup(value)))
        return nomem(p);
    rule_parser rp = {p, r, 0, 0, 0, 0};
    const token *t = peek(&rp);
    if (!t || !tok_is(t, "if"))
        return perr(p, FFACE_EPARSE, t ? t->col : vcol, "expected 'if'");
    rp.pos++;
    rc = parse_or(&rp);
    if (rc)
        return rc;
    t = peek(&rp);
    if (!t || !tok_is(t, "then"))
        return perr(p, FFACE_EPARSE, t ? t->col : end_col(&rp), "expected 'and', 'or' or 'then'%s%.*s%s",
                    t ? ", found '" : "", t ? (int)t->n : 0, t ? t->s : "", t ? "'" : "");
    rp.pos++;
    if (r->depth > e->max_depth)
        e->max_depth = r->depth;
    return parse_conclusions(&rp);
}
