/* The 68 MPEG-4 facial animation parameters (FAPs), FAPU, FAP frames and .fap files.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_FAP_H
#define FFACE_FAP_H

#include <stddef.h>
#include "fuzzyface/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FFACE_NFAPS 68      /* FAP numbers run 1..FFACE_NFAPS; arrays indexed by FAP number have
                               FFACE_NFAPS + 1 slots, slot 0 unused */

/* Units of FAP values (ISO/IEC 14496-2 FAPU). */
typedef enum {
    FFACE_FAPU_NONE,   /* FAP 1 (viseme) and 2 (expression): no unit */
    FFACE_FAPU_ES,     /* eye separation / 1024 */
    FFACE_FAPU_IRISD,  /* iris diameter / 1024 */
    FFACE_FAPU_ENS,    /* eye-nose separation / 1024 */
    FFACE_FAPU_MNS,    /* mouth-nose separation / 1024 */
    FFACE_FAPU_MW,     /* mouth width / 1024 */
    FFACE_FAPU_AU      /* angle unit, 1e-5 rad */
} fface_fapu_unit;

typedef struct fface_fap_info {
    int number;               /* 1..68 */
    const char *name;         /* standard name, e.g. "open_jaw" */
    int group;                /* standard group 1..10 */
    fface_fapu_unit unit;
    int bidirectional;        /* 1 = bidirectional, 0 = unidirectional */
    const char *positive;     /* direction of positive motion: "down", "up", "left", ... */
    const char *description;
} fface_fap_info;

/* Lookups in the FAP table; NULL when unknown. Names compare case-insensitively. */
const fface_fap_info *fface_fap_by_number(int number);
const fface_fap_info *fface_fap_by_name(const char *name);

#ifdef __cplusplus
}
#endif
#endif
