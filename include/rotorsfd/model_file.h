/* rotorsfd — model files: a rotor model as JSON (format in docs/model-file.md).
 *
 * The file lists the model-wide parameters, stations, springs, unbalances,
 * constant forces and force elements with their parameters, by name. Every
 * parameter has a default (the force models' own defaults), so a file holds
 * only what differs. Parsing is done by jansson; a syntax error is reported
 * with its line and column, a semantic one with the JSON path of the bad
 * value (e.g. "elements[2].clearance"). */
#ifndef ROTORSFD_MODEL_FILE_H
#define ROTORSFD_MODEL_FILE_H

#include <stddef.h>

#include "rotorsfd/export.h"
#include "rotorsfd/model.h"

RSFD_EXTERN_C_BEGIN

/* Longest message the model-file calls write, including the terminating 0. */
#define RSFD_MODEL_FILE_MSG_MAX 512

/* Read a model from the JSON file at path. On success *out is a new model;
 * on failure *out is NULL, the status is RSFD_EFILE (unreadable or invalid
 * file), RSFD_EINVAL (NULL argument) or RSFD_ENOMEM, and msg (may be NULL;
 * RSFD_MODEL_FILE_MSG_MAX bytes) holds a message naming the file and the
 * line or JSON path at fault. */
RSFD_API int rsfd_model_load_json(rsfd_model **out, const char *path, char *msg);
/* The same from a string holding the JSON text (len bytes). */
RSFD_API int rsfd_model_load_json_string(rsfd_model **out, const char *text, size_t len,
                                         char *msg);
/* Write m as a model file (every parameter; the static solution is not
 * stored). A model with user force elements cannot be written: RSFD_EINVAL
 * and nothing is written. RSFD_EFILE if the file cannot be written. */
RSFD_API int rsfd_model_save_json(const rsfd_model *m, const char *path);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_MODEL_FILE_H */
