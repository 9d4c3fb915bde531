/* Declarations shared by the files of the face module (expr, areas, ranges, library, greta); never
 * installed. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_FACE_INTERNAL_H
#define FFACE_FACE_INTERNAL_H

#include <stddef.h>
#include <libxml/tree.h>
#include "fuzzyface/face.h"

/* Append a warning (w may be NULL: then nothing is kept). FFACE_ENOMEM when the list cannot grow. */
int fface_warnings_add(fface_warnings *w, int code, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* ---- XML reading shared by the library, area and Greta readers (library.c) ---- */

/* Largest XML file read (bytes): far beyond any real library, small enough to bound memory. */
#define FFACE_XML_MAX_BYTES (64u << 20)

/* Read a whole file into a NUL-terminated buffer (caller frees). FFACE_EIO, FFACE_ERANGE (too big),
 * FFACE_ENOMEM. */
int fface_xml_slurp(const char *path, char **data, size_t *len, fface_error *err);

/* Parse a document from memory, safely: no network, no DTD loading, no entity substitution, and any
 * document declaring entities (or, unless allow_doctype, holding a DOCTYPE at all) is refused. When
 * schema_relative is not NULL the document is validated against that RelaxNG schema of the data
 * directory. Errors carry file (name) and line. Returns the document (caller xmlFreeDoc) or NULL. */
xmlDocPtr fface_xml_parse(const char *data, size_t len, const char *name, int allow_doctype,
                          const char *schema_relative, fface_error *err);

/* The value of attribute attr of node (caller xmlFree), NULL when absent. */
char *fface_xml_attr(xmlNodePtr node, const char *attr);
/* Parse a finite decimal number (leading/trailing blanks allowed); 0 on success. */
int fface_xml_number(const char *text, double *value);
/* Line of a node (0 when unknown). */
long fface_xml_line(xmlNodePtr node);
/* The next element sibling from node on (node included), or NULL. */
xmlNodePtr fface_xml_element(xmlNodePtr node);
/* 1 when node is an element named name. */
int fface_xml_is(xmlNodePtr node, const char *name);

#endif
