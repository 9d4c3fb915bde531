/* Fuzzy rule engines read from FLL (fuzzylite's text format) and their inference.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_RULES_H
#define FFACE_RULES_H

#include <stddef.h>
#include <stdio.h>
#include "fuzzyface/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fface_engine fface_engine;               /* immutable after loading */
typedef struct fface_engine_workspace fface_engine_workspace;

/* Parse an FLL file / buffer. name is used in error messages ("file:line:column: ..."). */
int fface_engine_load(const char *path, fface_engine **engine, fface_error *err);
int fface_engine_parse(const char *text, size_t len, const char *name, fface_engine **engine,
                       fface_error *err);
void fface_engine_free(fface_engine *engine);

const char *fface_engine_name(const fface_engine *e);
size_t fface_engine_input_count(const fface_engine *e);
size_t fface_engine_output_count(const fface_engine *e);
const char *fface_engine_input_name(const fface_engine *e, size_t i);
const char *fface_engine_output_name(const fface_engine *e, size_t i);
/* Index of a variable by name, or -1. */
long fface_engine_input_index(const fface_engine *e, const char *name);
long fface_engine_output_index(const fface_engine *e, const char *name);

/* Scratch space for one evaluation at a time: allocate once, reuse; never shared between threads. */
fface_engine_workspace *fface_engine_workspace_alloc(const fface_engine *e);
void fface_engine_workspace_free(fface_engine_workspace *ws);

/* Evaluate: inputs[i] for input i (NaN is an error), outputs[j] for output j (NaN when no rule
 * fired and the output has no default, as fuzzylite). No allocation. */
int fface_engine_eval(const fface_engine *e, const double *inputs, double *outputs,
                      fface_engine_workspace *ws, fface_error *err);

/* After fface_engine_eval: the rules (over all rule blocks, in file order), their text and the
 * activation degree each reached in the last evaluation. */
size_t fface_engine_rule_count(const fface_engine *e);
const char *fface_engine_rule_text(const fface_engine *e, size_t r);
double fface_engine_rule_activation(const fface_engine_workspace *ws, size_t r);

/* Write the engine as normalised FLL. */
int fface_engine_write_fll(const fface_engine *e, FILE *fp);

#ifdef __cplusplus
}
#endif
#endif
