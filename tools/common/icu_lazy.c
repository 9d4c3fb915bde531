/* ICU's converters for a statically linked libxml2, loaded when first used. Debian's libxml2 calls
 * seven ICU functions, for an encoding that neither libxml2 itself nor iconv knows; linking ICU
 * loads libicuuc, libicudata, libstdc++ and libgcc_s at every start of the command (about 2 ms of
 * CPU, half of `fuzzyface --version`) for a converter that is almost never opened. These
 * definitions take the place of ICU's (the headers give them ICU's versioned names, ucnv_open_72...)
 * and forward to libicuuc, opened by the first ucnv_open: the same conversions, ICU loaded only when
 * a document needs it; without libicuuc, no converter opens (libxml2 then reports the encoding as
 * unsupported, as for a name ICU does not know). The two callbacks libxml2 passes by address are
 * replaced by ICU's own when set. Linked into `fuzzyface` only (FFACE_TOOL_STATIC_DEPS).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <dlfcn.h>
#include <pthread.h>
#include <stddef.h>
#include <unicode/ucnv.h>
#include <unicode/ucnv_err.h>
#include <unicode/uvernum.h>

#include "common/icu_lazy.h"

#define ICU_STR2(x) #x
#define ICU_STR(x) ICU_STR2(x)   /* ucnv_open is a macro: this gives its versioned name */
#define FFACE_ICU_LIBRARY "libicuuc.so." ICU_STR(U_ICU_VERSION_MAJOR_NUM)

typedef UConverter *open_fn(const char *, UErrorCode *);
typedef void close_fn(UConverter *);
typedef void convert_fn(UConverter *, UConverter *, char **, const char *, const char **, const char *, UChar *,
                        UChar **, UChar **, const UChar *, UBool, UBool, UErrorCode *);
typedef void set_to_fn(UConverter *, UConverterToUCallback, const void *, UConverterToUCallback *, const void **,
                       UErrorCode *);
typedef void set_from_fn(UConverter *, UConverterFromUCallback, const void *, UConverterFromUCallback *,
                         const void **, UErrorCode *);

static struct {
    open_fn *open;
    close_fn *close;
    convert_fn *convert;
    set_to_fn *set_to;
    set_from_fn *set_from;
    UConverterToUCallback to_stop;
    UConverterFromUCallback from_stop;
} icu;
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* The address of a function found by dlsym (POSIX: a void * that converts to a function pointer). */
#define ICU_SYM(lib, name, type) ((type)(size_t)dlsym(lib, name))

static void load(void)
{
    void *lib = dlopen(FFACE_ICU_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        return;
    open_fn *o = ICU_SYM(lib, ICU_STR(ucnv_open), open_fn *);
    icu.close = ICU_SYM(lib, ICU_STR(ucnv_close), close_fn *);
    icu.convert = ICU_SYM(lib, ICU_STR(ucnv_convertEx), convert_fn *);
    icu.set_to = ICU_SYM(lib, ICU_STR(ucnv_setToUCallBack), set_to_fn *);
    icu.set_from = ICU_SYM(lib, ICU_STR(ucnv_setFromUCallBack), set_from_fn *);
    icu.to_stop = ICU_SYM(lib, ICU_STR(UCNV_TO_U_CALLBACK_STOP), UConverterToUCallback);
    icu.from_stop = ICU_SYM(lib, ICU_STR(UCNV_FROM_U_CALLBACK_STOP), UConverterFromUCallback);
    if (icu.close && icu.convert && icu.set_to && icu.set_from && icu.to_stop && icu.from_stop)
        icu.open = o;   /* all or nothing: no converter opens without the rest */
}

int cli_icu_loaded(void)
{
    return icu.open != NULL;
}

U_CAPI UConverter *U_EXPORT2 ucnv_open(const char *converterName, UErrorCode *err)
{
    if (U_FAILURE(*err))
        return NULL;
    pthread_once(&once, load);
    if (!icu.open) {
        *err = U_FILE_ACCESS_ERROR;   /* what ICU says when its data cannot be opened */
        return NULL;
    }
    return icu.open(converterName, err);
}

/* A converter exists only when ucnv_open succeeded, i.e. ICU is loaded. */
U_CAPI void U_EXPORT2 ucnv_close(UConverter *converter)
{
    if (converter)
        icu.close(converter);
}

U_CAPI void U_EXPORT2 ucnv_convertEx(UConverter *targetCnv, UConverter *sourceCnv, char **target,
                                     const char *targetLimit, const char **source, const char *sourceLimit,
                                     UChar *pivotStart, UChar **pivotSource, UChar **pivotTarget,
                                     const UChar *pivotLimit, UBool reset, UBool flush, UErrorCode *pErrorCode)
{
    icu.convert(targetCnv, sourceCnv, target, targetLimit, source, sourceLimit, pivotStart, pivotSource, pivotTarget,
                pivotLimit, reset, flush, pErrorCode);
}

U_CAPI void U_EXPORT2 ucnv_setToUCallBack(UConverter *converter, UConverterToUCallback newAction,
                                          const void *newContext, UConverterToUCallback *oldAction,
                                          const void **oldContext, UErrorCode *err)
{
    icu.set_to(converter, newAction == UCNV_TO_U_CALLBACK_STOP ? icu.to_stop : newAction, newContext, oldAction,
               oldContext, err);
}

U_CAPI void U_EXPORT2 ucnv_setFromUCallBack(UConverter *converter, UConverterFromUCallback newAction,
                                            const void *newContext, UConverterFromUCallback *oldAction,
                                            const void **oldContext, UErrorCode *err)
{
    icu.set_from(converter, newAction == UCNV_FROM_U_CALLBACK_STOP ? icu.from_stop : newAction, newContext,
                 oldAction, oldContext, err);
}

/* Set by address only (replaced above); called, they do what ICU's do. */
U_CAPI void U_EXPORT2 UCNV_TO_U_CALLBACK_STOP(const void *context, UConverterToUnicodeArgs *toUArgs,
                                              const char *codeUnits, int32_t length,
                                              UConverterCallbackReason reason, UErrorCode *err)
{
    icu.to_stop(context, toUArgs, codeUnits, length, reason, err);
}

U_CAPI void U_EXPORT2 UCNV_FROM_U_CALLBACK_STOP(const void *context, UConverterFromUnicodeArgs *fromUArgs,
                                                const UChar *codeUnits, int32_t length, UChar32 codePoint,
                                                UConverterCallbackReason reason, UErrorCode *err)
{
    icu.from_stop(context, fromUArgs, codeUnits, length, codePoint, reason, err);
}
