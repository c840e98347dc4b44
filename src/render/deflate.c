/* trajlab render: the zlib stream of a figure's PNG rows (RFC 1950/1951).
 *
 * zlib at any level spends about 3.5 ms on a 1004 x 650 figure (2 MB of
 * rows), two thirds of a figure's cost (issue 15), because it hashes every
 * byte to search its whole window. A figure needs no search: it is flat
 * colour, so nearly every byte repeats either the pixel before it
 * (distance 3) or the pixel above it (distance one row). This encoder
 * tries only those two distances, greedily, and writes one block with the
 * fixed Huffman codes of RFC 1951 3.2.6: about 1 ms for the same figure,
 * and a file about as small as zlib level 1's. The rows are unfiltered
 * (filter type 0), so the pixels are exactly the ones cairo drew.
 */
#include "render/render_impl.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define DF_MAX_LEN 258
#define DF_MAX_DIST 32768

typedef struct df_out {
    unsigned char *p;
    size_t n, cap;
    uint64_t acc; /* bits not yet written, the first in the low end */
    int nacc;
    /* the fixed codes, bit-reversed as they go out (put_code) */
    uint16_t lit[288];
    unsigned char nlit[288];
    uint16_t dist[30];
} df_out;

/* Appends the low nb bits of v (nb <= 32), first bit first. */
static void put_bits(df_out *o, uint32_t v, int nb)
{
    o->acc |= (uint64_t)v << o->nacc;
    o->nacc += nb;
    while (o->nacc >= 8) {
        o->p[o->n++] = (unsigned char)o->acc;
        o->acc >>= 8;
        o->nacc -= 8;
    }
}

/* A Huffman code goes out from its most significant bit (RFC 1951 3.1.1):
 * the nb bits of code in reverse order. */
static uint16_t reversed(uint32_t code, int nb)
{
    uint32_t r = 0;
    for (int i = 0; i < nb; i++)
        r |= ((code >> i) & 1u) << (nb - 1 - i);
    return (uint16_t)r;
}

/* The fixed literal/length and distance codes (RFC 1951 3.2.6). */
static void make_codes(df_out *o)
{
    for (int s = 0; s < 288; s++) {
        uint32_t code = s < 144 ? 0x30u + (uint32_t)s
                        : s < 256 ? 0x190u + (uint32_t)(s - 144)
                        : s < 280 ? (uint32_t)(s - 256)
                                  : 0xC0u + (uint32_t)(s - 280);
        o->nlit[s] = (unsigned char)(s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8);
        o->lit[s] = reversed(code, o->nlit[s]);
    }
    for (int d = 0; d < 30; d++)
        o->dist[d] = reversed((uint32_t)d, 5);
}

static void put_sym(df_out *o, int s)
{
    put_bits(o, o->lit[s], o->nlit[s]);
}

/* Length 3..258 and distance 1..32768 (RFC 1951 3.2.5). */
static void put_match(df_out *o, int len, int dist)
{
    static const short lbase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,
                                    15, 17, 19, 23, 27, 31, 35, 43, 51,  59,
                                    67, 83, 99, 115, 131, 163, 195, 227, 258};
    static const unsigned char lext[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    static const unsigned short dbase[30] = {
        1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
        193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
    int l = 28;
    while (lbase[l] > len)
        l--;
    put_sym(o, 257 + l);
    if (lext[l])
        put_bits(o, (uint32_t)(len - lbase[l]), lext[l]);
    int d = 29;
    while (dbase[d] > dist)
        d--;
    put_bits(o, o->dist[d], 5);
    int dext = d < 4 ? 0 : d / 2 - 1;
    if (dext)
        put_bits(o, (uint32_t)(dist - dbase[d]), dext);
}

/* The Adler-32 check of RFC 1950 8.2 over n more bytes. Over a block of
 * 32 bytes b_i, s1 grows by the sum of b_i and s2 by 32 s1 + the sum of
 * (32 - i) b_i: the same sums as byte by byte, without the chain of
 * dependent adds (a third of the encoder's time). 5552 bytes is the most
 * that can be summed before the 32-bit sums must be reduced (zlib's NMAX). */
static uint32_t adler(uint32_t a, const unsigned char *p, size_t n)
{
    uint32_t s1 = a & 0xffffu, s2 = a >> 16;
    while (n > 0) {
        size_t k = n < 5552 ? n : 5552;
        n -= k;
        for (; k >= 32; k -= 32, p += 32) {
            uint32_t sum = 0, wsum = 0;
            for (int i = 0; i < 32; i++) {
                sum += p[i];
                wsum += (uint32_t)(32 - i) * p[i];
            }
            s2 += 32 * s1 + wsum;
            s1 += sum;
        }
        for (; k > 0; k--) {
            s1 += *p++;
            s2 += s1;
        }
        s1 %= 65521u;
        s2 %= 65521u;
    }
    return s2 << 16 | s1;
}

/* How many bytes from a and b agree, at most max (8 at a time). */
static int agree(const unsigned char *a, const unsigned char *b, int max)
{
    int k = 0;
    while (k + 8 <= max) {
        uint64_t x, y;
        memcpy(&x, a + k, 8);
        memcpy(&y, b + k, 8);
        if (x != y) {
            while (a[k] == b[k])
                k++;
            return k;
        }
        k += 8;
    }
    while (k < max && a[k] == b[k])
        k++;
    return k;
}

/* One row (its filter byte and its bytes, len in all) after prev (the row
 * before, or NULL): the greedy longer of the two matches, else a literal. */
static void put_row(df_out *o, const unsigned char *row, const unsigned char *prev, int len)
{
    int j = 0;
    while (j < len) {
        int max = len - j < DF_MAX_LEN ? len - j : DF_MAX_LEN;
        int up = prev ? agree(row + j, prev + j, max) : 0;
        int left = j >= 4 ? agree(row + j, row + j - 3, max) : 0;
        if (up >= 3 && up >= left) {
            put_match(o, up, len);
            j += up;
        } else if (left >= 3) {
            put_match(o, left, 3);
            j += left;
        } else {
            put_sym(o, row[j++]);
        }
    }
}

int rd_png_deflate(const unsigned char *pix, int stride, int w, int h, unsigned char **out,
                   size_t *nout)
{
    int len = 3 * w + 1;
    size_t raw = (size_t)len * (size_t)h;
    df_out o = {.p = NULL};
    make_codes(&o);
    /* a literal costs at most 9 bits; the header, the end and the check 8 bytes */
    o.cap = raw / 8 * 9 + 64;
    unsigned char *rows = malloc(2 * (size_t)len);
    o.p = malloc(o.cap);
    if (!rows || !o.p) {
        free(rows);
        free(o.p);
        return -1;
    }
    o.p[o.n++] = 0x78; /* deflate, 32 KiB window */
    o.p[o.n++] = 0x01; /* no dictionary, (0x7801 % 31 == 0) */
    put_bits(&o, 1, 1); /* the last block */
    put_bits(&o, 1, 2); /* fixed codes */
    uint32_t ad = 1;
    unsigned char *cur = rows, *prev = rows + len;
    int up_ok = len <= DF_MAX_DIST;
    for (int y = 0; y < h; y++) {
        const uint32_t *src = (const uint32_t *)(const void *)(pix + (size_t)y * (size_t)stride);
        cur[0] = 0; /* filter type None */
        for (int x = 0; x < w; x++) {
            uint32_t p = src[x];
            cur[1 + 3 * x] = (unsigned char)(p >> 16);
            cur[2 + 3 * x] = (unsigned char)(p >> 8);
            cur[3 + 3 * x] = (unsigned char)p;
        }
        put_row(&o, cur, y > 0 && up_ok ? prev : NULL, len);
        ad = adler(ad, cur, (size_t)len);
        unsigned char *t = prev;
        prev = cur;
        cur = t;
    }
    put_sym(&o, 256);
    if (o.nacc > 0)
        put_bits(&o, 0, 8 - o.nacc);
    for (int s = 24; s >= 0; s -= 8)
        o.p[o.n++] = (unsigned char)(ad >> s);
    free(rows);
    *out = o.p;
    *nout = o.n;
    return 0;
}
