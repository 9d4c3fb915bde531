/* Internal representation of an FLL rule engine, shared by the parser (rules_fll.c), the inference
 * (rules.c), the membership functions and norms (rules_terms.c), the defuzzifiers (rules_defuzz.c),
 * the writer (rules_write.c) and the linter (rules_lint.c). Never installed.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_RULES_INTERNAL_H
#define FFACE_RULES_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "fuzzyface/rules.h"

/* fuzzylite's tolerance for every comparison (fuzzylite::macheps()). */
#define RULES_MACHEPS 1e-6
/* fuzzylite's IntegralDefuzzifier resolution when none is given. */
#define RULES_DEFAULT_RESOLUTION 100
/* Most hedges on one proposition; more is rejected as unsupported. */
#define RULES_MAX_HEDGES 8

/* Membership function kinds (term classes of FLL). */
typedef enum {
    TERM_TRIANGLE, TERM_TRAPEZOID, TERM_RECTANGLE, TERM_RAMP, TERM_CONSTANT, TERM_LINEAR,
    TERM_GAUSSIAN, TERM_BELL, TERM_SIGMOID, TERM_DISCRETE, TERM_SSHAPE, TERM_ZSHAPE, TERM_PISHAPE,
    TERM_CONCAVE, TERM_COSINE, TERM_SPIKE, TERM_GAUSSIANPRODUCT, TERM_SIGMOIDDIFFERENCE,
    TERM_SIGMOIDPRODUCT, TERM_NKINDS
} term_kind;

/* Norms: NORM_NONE is FLL's "none". T-norms and S-norms share one enumeration. */
typedef enum {
    NORM_NONE,
    TNORM_MINIMUM, TNORM_ALGEBRAIC_PRODUCT, TNORM_BOUNDED_DIFFERENCE, TNORM_DRASTIC_PRODUCT,
    TNORM_EINSTEIN_PRODUCT, TNORM_HAMACHER_PRODUCT, TNORM_NILPOTENT_MINIMUM,
    SNORM_MAXIMUM, SNORM_ALGEBRAIC_SUM, SNORM_BOUNDED_SUM, SNORM_DRASTIC_SUM, SNORM_EINSTEIN_SUM,
    SNORM_HAMACHER_SUM, SNORM_NILPOTENT_MAXIMUM, SNORM_NORMALIZED_SUM, SNORM_UNBOUNDED_SUM,
    NORM_NKINDS
} norm_kind;

typedef enum { HEDGE_NOT, HEDGE_VERY, HEDGE_SOMEWHAT, HEDGE_EXTREMELY, HEDGE_SELDOM, HEDGE_ANY } hedge_kind;

typedef enum {
    DEFUZZ_NONE, DEFUZZ_CENTROID, DEFUZZ_CENTROID_EXACT, DEFUZZ_BISECTOR, DEFUZZ_MEAN_OF_MAXIMUM,
    DEFUZZ_SMALLEST_OF_MAXIMUM, DEFUZZ_LARGEST_OF_MAXIMUM, DEFUZZ_WEIGHTED_AVERAGE, DEFUZZ_WEIGHTED_SUM
} defuzz_kind;

/* Type of a weighted defuzzifier. Automatic behaves as Tsukamoto in fuzzylite 6.0 (its type
 * inference looks at the activated wrapper, never at the term), which gives the same result as
 * TakagiSugeno for Constant and Linear terms. */
typedef enum { WEIGHTED_AUTOMATIC, WEIGHTED_TAKAGI_SUGENO, WEIGHTED_TSUKAMOTO } weighted_type;

typedef enum { ACT_GENERAL, ACT_FIRST, ACT_LAST, ACT_HIGHEST, ACT_LOWEST, ACT_THRESHOLD } activation_kind;
typedef enum { CMP_LT, CMP_LE, CMP_EQ, CMP_NE, CMP_GE, CMP_GT } comparison_kind;

typedef struct rules_term {
    char *name;
    term_kind kind;
    double p[5];      /* parameters in FLL order (Discrete and Linear use xy) */
    size_t np;        /* number of parameters read (excluding height) */
    double height;    /* 1 unless given */
    bool has_height;
    double *xy;       /* Discrete: x0 y0 x1 y1 ...; Linear: coefficients */
    size_t nxy;       /* number of doubles in xy */
    long line, column;
} rules_term;

typedef struct rules_var {
    char *name;
    char *description;
    bool enabled;
    double min, max;
    bool has_range;
    bool lock_range;
    rules_term *terms;
    size_t nterms;
    long line, column;
    /* Output variables only. */
    norm_kind aggregation;
    defuzz_kind defuzz;
    int resolution;
    weighted_type wtype;
    double default_value;
    bool lock_previous;
    size_t max_activated; /* conclusions on this output over all rules: bound of the aggregate */
} rules_var;

/* A proposition "var is hedges term" of a rule. */
typedef struct rules_prop {
    size_t var;                  /* index among the inputs, or among the outputs when output */
    bool output;
    long term;                   /* -1 for "any" */
    hedge_kind hedges[RULES_MAX_HEDGES];
    size_t nhedges;
} rules_prop;

/* Antecedent program in postfix order. */
typedef enum { NODE_PROP, NODE_AND, NODE_OR } node_kind;
typedef struct rules_node {
    node_kind kind;
    rules_prop prop;
} rules_node;

typedef struct rules_rule {
    char *text;          /* as written after "rule:", trimmed, comment removed */
    long line, column;
    size_t block;
    double weight;
    rules_node *nodes;
    size_t nnodes;
    size_t depth;        /* stack depth the antecedent needs */
    rules_prop *concl;   /* conclusions (always on outputs) */
    size_t nconcl;
    bool uses_and, uses_or;
} rules_rule;

typedef struct rules_block {
    char *name;
    char *description;
    bool enabled;
    norm_kind conjunction, disjunction, implication;
    activation_kind activation;
    int act_count;           /* First/Last/Highest/Lowest: number of rules */
    double act_threshold;    /* First/Last: threshold; Threshold: value */
    comparison_kind act_cmp; /* Threshold */
    bool act_given;          /* activation written in the file */
    size_t first_rule, nrules;
    long line, column;
} rules_block;

struct fface_engine {
    char *name;
    char *description;
    char *file;              /* name used in messages */
    rules_var *inputs, *outputs;
    size_t ninputs, noutputs;
    rules_block *blocks;
    size_t nblocks;
    rules_rule *rules;
    size_t nrules;
    size_t max_depth;        /* deepest antecedent */
    size_t max_block_rules;  /* most rules in one block */
};

/* One activated term of an output's aggregate. */
typedef struct rules_activated {
    size_t term;
    double degree;
    norm_kind implication;
} rules_activated;

struct fface_engine_workspace {
    const fface_engine *engine;
    double *in;              /* input values after lock-range */
    double *value;           /* output values */
    double *previous;        /* last finite output values (lock-previous) */
    rules_activated **act;   /* per output: activated terms */
    size_t *nact;
    double *rule_degree;     /* activation degree of each rule in the last evaluation */
    bool *rule_fired;        /* whether it fired (contributed to the outputs) */
    double *stack;           /* antecedent evaluation */
    size_t *heap;            /* Highest / Lowest activation */
    double *scratch;         /* exact centroid breakpoints */
    size_t nscratch;
};

/* rules_terms.c */
double rules_term_membership(const rules_term *t, double x, const double *inputs, size_t ninputs);
double rules_term_tsukamoto(const rules_term *t, double w, double min, double max, const double *inputs,
                            size_t ninputs);
double rules_norm(norm_kind k, double a, double b);
double rules_hedge(hedge_kind h, double x);
bool rules_is_eq(double a, double b);
bool rules_is_lt(double a, double b);
bool rules_is_le(double a, double b);
bool rules_is_gt(double a, double b);
bool rules_is_ge(double a, double b);
double rules_op_min(double a, double b);
double rules_op_max(double a, double b);
/* Whether the term is piecewise linear (the exact centroid handles it), and its breakpoints. */
bool rules_term_piecewise_linear(const rules_term *t);
size_t rules_term_vertex_count(const rules_term *t);
size_t rules_term_vertices(const rules_term *t, double *out);

/* rules_defuzz.c */
double rules_aggregate_membership(const rules_var *out, const rules_activated *act, size_t nact, double x,
                                  const double *inputs, size_t ninputs);
double rules_defuzzify(const rules_var *out, const rules_activated *act, size_t nact, const double *inputs,
                       size_t ninputs, double *scratch, size_t nscratch);
size_t rules_exact_scratch_size(const rules_var *out);

/* rules_names.c-like tables (rules_terms.c) */
const char *rules_term_class(term_kind k);
const char *rules_norm_name(norm_kind k);
const char *rules_hedge_name(hedge_kind h);
const char *rules_defuzz_name(defuzz_kind k);
const char *rules_activation_name(activation_kind k);
const char *rules_comparison_name(comparison_kind k);

/* rules_write.c: numbers as text, exactly (shortest round trip) or as fuzzylite's fixed decimals. */
void rules_format_exact(double x, char *buf, size_t n);
void rules_format_fixed(double x, int decimals, char *buf, size_t n);

/* rules_fll.c */
void rules_engine_destroy(fface_engine *e);

#endif
