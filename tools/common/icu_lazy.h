/* ICU's converters for a statically linked libxml2, loaded when first used (icu_lazy.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_ICU_LAZY_H
#define FFACE_TOOLS_ICU_LAZY_H

/* 1 once a ucnv_open has loaded libicuuc, else 0 (for the tests). */
int cli_icu_loaded(void);

#endif
