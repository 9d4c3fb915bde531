/* Umbrella header: everything libfuzzyface offers.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_FUZZYFACE_H
#define FFACE_FUZZYFACE_H
#include "fuzzyface/version.h"
#include "fuzzyface/error.h"
#include "fuzzyface/data.h"
#endif
