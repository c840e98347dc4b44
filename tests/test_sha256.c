/* SHA-256 against the test vectors of FIPS 180-2 (appendix B: "abc", the
 * 448-bit two-block message, a million 'a') and the digest of the empty
 * message; the same digests fed in pieces and from a file. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "io/sha256.h"

static const char *const B1 = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
static const char *const B2 = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";
static const char *const B3 = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
static const char *const MSG2 = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";

START_TEST(fips_180_2_vectors)
{
    char hex[65];
    tl_sha256_hex("abc", 3, hex);
    ck_assert_str_eq(hex, B1);
    tl_sha256_hex(MSG2, strlen(MSG2), hex);
    ck_assert_str_eq(hex, B2);
    tl_sha256_hex("", 0, hex);
    ck_assert_str_eq(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}
END_TEST

/* a million 'a' in uneven pieces: the buffering across block boundaries */
START_TEST(million_a_in_pieces)
{
    static char a[1000];
    memset(a, 'a', sizeof a);
    tl_sha256 c;
    char hex[65];
    tl_sha256_init(&c);
    size_t left = 1000000, piece = 1;
    while (left) {
        size_t n = piece < left ? piece : left;
        n = n < sizeof a ? n : sizeof a;
        tl_sha256_update(&c, a, n);
        left -= n;
        piece = piece % 997 + 63;
    }
    tl_sha256_final_hex(&c, hex);
    ck_assert_str_eq(hex, B3);
}
END_TEST

/* 55, 56 and 64 bytes: the padding fits, just does not fit, a whole block */
START_TEST(padding_edges_agree_in_pieces)
{
    static const size_t lens[] = {55, 56, 63, 64, 65, 119, 120};
    char msg[128];
    for (size_t i = 0; i < sizeof msg; i++)
        msg[i] = (char)('A' + i % 26);
    for (size_t k = 0; k < sizeof lens / sizeof lens[0]; k++) {
        char whole[65], parts[65];
        tl_sha256_hex(msg, lens[k], whole);
        tl_sha256 c;
        tl_sha256_init(&c);
        for (size_t i = 0; i < lens[k]; i++)
            tl_sha256_update(&c, msg + i, 1);
        tl_sha256_final_hex(&c, parts);
        ck_assert_str_eq(whole, parts);
    }
}
END_TEST

START_TEST(file_digest)
{
    char path[] = "/tmp/trajlab-sha256-XXXXXX", hex[65];
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, MSG2, strlen(MSG2)), (int)strlen(MSG2));
    close(fd);
    ck_assert_int_eq(tl_sha256_file(path, hex), 0);
    ck_assert_str_eq(hex, B2);
    unlink(path);
    ck_assert_int_eq(tl_sha256_file(path, hex), -1);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("sha256");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, fips_180_2_vectors);
    tcase_add_test(tc, million_a_in_pieces);
    tcase_add_test(tc, padding_edges_agree_in_pieces);
    tcase_add_test(tc, file_digest);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
