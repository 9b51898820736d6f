/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: parser error messages in the form file:line:col: field: message. */
#ifndef CSUB_IO_DIAG_H
#define CSUB_IO_DIAG_H
#include <stddef.h>

#include "corosub/model.h"

/* Record "file:line:col: field: message" as CSUB_EINPUT; returns CSUB_EINPUT. */
int io_fail(csub_context *ctx, const csub_model_location *loc, const char *field, const char *fmt,
            ...) __attribute__((format(printf, 4, 5)));

/* Levenshtein distance between a and b (bytes; capped at 64 characters). */
int io_edit_distance(const char *a, const char *b);

/*
 * Closest of the n candidates to `word` if it is close enough to be a likely
 * typo (distance <= max(2, strlen/3)), else NULL.
 */
const char *io_did_you_mean(const char *word, const char *const *candidates, int n);

/* Writes " (did you mean 'x'?)" or "" into buf. */
void io_suggestion(char *buf, size_t size, const char *word, const char *const *cand, int n);
#endif
