/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: SHA-256 (FIPS 180-4), streaming, for the model hash. */
#ifndef CSUB_IO_SHA256_H
#define CSUB_IO_SHA256_H
#include <stddef.h>
#include <stdint.h>

typedef struct sha256_ctx {
  uint32_t h[8];
  uint64_t bytes;
  unsigned char buf[64];
  size_t fill;
} sha256_ctx;

void sha256_init(sha256_ctx *c);
void sha256_update(sha256_ctx *c, const void *data, size_t len);
/* Finish and write 64 lower-case hex digits plus NUL. */
void sha256_hex(sha256_ctx *c, char out[65]);
#endif
