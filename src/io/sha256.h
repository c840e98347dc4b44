/* trajlab: SHA-256 (FIPS 180-2), for the digests of the files a record
 * names: small, no library, the same bytes on every machine. */
#ifndef TL_SHA256_H
#define TL_SHA256_H

#include <stddef.h>
#include <stdint.h>

typedef struct tl_sha256 {
    uint32_t h[8];
    uint64_t bytes;      /* message length so far */
    unsigned char buf[64];
    size_t nbuf;
} tl_sha256;

void tl_sha256_init(tl_sha256 *c);
void tl_sha256_update(tl_sha256 *c, const void *data, size_t len);
/* The 32-byte digest; c must be initialised again before reuse. */
void tl_sha256_final(tl_sha256 *c, unsigned char out[32]);
/* The same as 64 lowercase hex digits and a NUL. */
void tl_sha256_final_hex(tl_sha256 *c, char hex[65]);
/* The digest of data as 64 lowercase hex digits and a NUL. */
void tl_sha256_hex(const void *data, size_t len, char hex[65]);
/* The digest of the file at path as hex; 0, or -1 with errno set. */
int tl_sha256_file(const char *path, char hex[65]);

#endif
