/*
 * sha256.h -- SHA-256 of a buffer, as lowercase hex (sha256sum's form).
 */

#ifndef STEERLAB_SHA256_H
#define STEERLAB_SHA256_H

#include <stddef.h>

#define SHA256_HEX	64	/* hex digits of a digest */

void sha256_hex(const void *data, size_t len, char hex[SHA256_HEX + 1]);

#endif /* STEERLAB_SHA256_H */
