/* libFuzzer harness of the FLD reader and writer (fface_engine_eval_fld) and of the two number
 * paths it takes: any input must evaluate or fail cleanly, with a fixed two-input engine, in the
 * exact form and with fixed decimals. Differential checks: every whitespace-separated token reads
 * through base_strtod as through strtod (the same double bit for bit, the same end, the same errno),
 * and every finite value read formats (fface_number_format, the exact form) to text that strtod
 * reads back to that value. SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzz.h"
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/number.h"
#include "fuzzyface/rules.h"
#include "base/number.h"

static const char engine_fll[] =
    "Engine: fuzz\n"
    "InputVariable: a\n  enabled: true\n  range: 0.000 1.000\n  lock-range: false\n"
    "  term: low Triangle 0.000 0.000 1.000\n  term: high Triangle 0.000 1.000 1.000\n"
    "InputVariable: b\n  enabled: true\n  range: -1.000 1.000\n  lock-range: true\n"
    "  term: neg Ramp 0.000 -1.000\n  term: pos Ramp 0.000 1.000\n"
    "OutputVariable: y\n  enabled: true\n  range: 0.000 1.000\n  lock-range: false\n"
    "  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: nan\n  lock-previous: false\n"
    "  term: low Triangle 0.000 0.000 1.000\n  term: high Triangle 0.000 1.000 1.000\n"
    "OutputVariable: z\n  enabled: true\n  range: 0.000 1.000\n  lock-range: false\n"
    "  aggregation: Maximum\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: 0.000\n"
    "  lock-previous: true\n  term: one Constant 1.000\n  term: same Linear 1.000 0.000 0.000\n"
    "RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n"
    "  implication: Minimum\n  activation: General\n"
    "  rule: if a is low and b is neg then y is high\n  rule: if a is high or b is pos then y is low\n"
    "  rule: if a is high then z is same\n  rule: if b is neg then z is one\n";

static void check_token(const char *text)
{
    char *e1, *e2;
    errno = 0;
    double a = strtod(text, &e1);
    int er1 = errno;
    errno = 0;
    double b = base_strtod(text, &e2);
    int er2 = errno;
    if (memcmp(&a, &b, sizeof a) != 0 || e1 != e2 || er1 != er2)
        abort();
    if (isfinite(a)) {
        char buf[64];
        fface_number_format(a, 0, buf, sizeof buf);
        double back = strtod(buf, NULL);
        if (memcmp(&a, &back, sizeof a) != 0 && !(a == 0 && back == 0))   /* -0 is written 0 */
            abort();
    }
}

/* Each token of data (cut at 400 characters) through both readers. */
static void check_tokens(const uint8_t *data, size_t size)
{
    char tok[401];
    size_t i = 0;
    while (i < size) {
        while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\n' || data[i] == '\r'))
            i++;
        size_t n = 0;
        while (i < size && !(data[i] == ' ' || data[i] == '\t' || data[i] == '\n' || data[i] == '\r')) {
            if (n < sizeof tok - 1)
                tok[n++] = (char)data[i];
            i++;
        }
        tok[n] = '\0';
        if (n)
            check_token(tok);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fface_engine *e;
    if (!e && fface_engine_parse(engine_fll, sizeof engine_fll - 1, "fuzz.fll", &e, NULL) != FFACE_OK)
        abort();
    check_tokens(data, size);
    if (size == 0)
        return 0;
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    if (!ws)
        abort();
    const int decimals[] = {-1, 3};
    for (size_t k = 0; k < sizeof decimals / sizeof decimals[0]; k++) {
        FILE *in = fmemopen((void *)(uintptr_t)data, size, "r");
        char *text = NULL;
        size_t len = 0;
        FILE *out = open_memstream(&text, &len);
        if (!in || !out)
            abort();
        size_t rows = 0;
        fface_error err;
        int rc = fface_engine_eval_fld(e, in, "fuzz.fld", out, decimals[k], ws, &rows, &err);
        fclose(in);
        fclose(out);
        if (rc == FFACE_OK && len == 0)
            abort();   /* a header at least */
        free(text);
    }
    fface_engine_workspace_free(ws);
    return 0;
}
