/* The text and file helpers of issue 14. tl_utf8_next against the C
 * library's own UTF-8 decoder (mbrtowc under C.UTF-8) over every one-,
 * two- and three-byte sequence and every four-byte lead with a spread of
 * continuations, and against RFC 3629's table of ill-formed sequences
 * (overlong forms, surrogates, beyond U+10FFFF); tl_safe_text's escapes;
 * the temporary names; and the signal registry in a child that SIGTERM
 * ends: its registered files are gone and it died by SIGTERM. */
#include "check_tap.h"

#include <fcntl.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <wchar.h>

#include "io/atomic.h"
#include "io/cleanup.h"
#include "io/safetext.h"

/* The C library's answer: the length of the sequence at s (n bytes and a
 * NUL), 0 when ill-formed; a surrogate code point and one beyond U+10FFFF
 * count as ill-formed (RFC 3629 section 3), whatever the library (glibc
 * decodes up to 0x7FFFFFFF) says of them. */
static size_t libc_len(const char *s, size_t n, uint32_t *cp)
{
    mbstate_t st;
    memset(&st, 0, sizeof st);
    wchar_t w;
    size_t r = mbrtowc(&w, s, n, &st);
    if (r == (size_t)-1 || r == (size_t)-2 || r == 0)
        return 0;
    if ((w >= 0xD800 && w <= 0xDFFF) || (uint32_t)w > 0x10FFFF)
        return 0;
    *cp = (uint32_t)w;
    return r;
}

static void agree(const unsigned char *b, size_t n)
{
    char s[8] = {0};
    memcpy(s, b, n);
    uint32_t a = 0, c = 0;
    size_t got = tl_utf8_next(s, &a), want = libc_len(s, n, &c);
    /* the library may read a well-formed prefix: compare only full reads */
    if (want && want < n)
        return;
    ck_assert_msg(got == want, "%02x %02x %02x %02x (%zu bytes): got %zu, libc %zu", b[0],
                  n > 1 ? b[1] : 0, n > 2 ? b[2] : 0, n > 3 ? b[3] : 0, n, got, want);
    if (got)
        ck_assert_msg(a == c, "code point %x, libc %x", a, c);
}

START_TEST(utf8_against_libc)
{
    ck_assert_ptr_nonnull(setlocale(LC_CTYPE, "C.UTF-8"));
    unsigned char b[4];
    for (unsigned x = 1; x < 256; x++) {
        b[0] = (unsigned char)x;
        agree(b, 1);
        for (unsigned y = 1; y < 256; y++) {
            b[1] = (unsigned char)y;
            agree(b, 2);
            if (x < 0xE0 || x > 0xEF)
                continue;
            for (unsigned z = 1; z < 256; z++) {
                b[2] = (unsigned char)z;
                agree(b, 3);
            }
        }
    }
    static const unsigned char cont[] = {0x7F, 0x80, 0x8F, 0x90, 0x9F, 0xA0, 0xBF, 0xC0};
    for (unsigned x = 0xF0; x < 0x100; x++)
        for (size_t i = 0; i < sizeof cont; i++)
            for (size_t j = 0; j < sizeof cont; j++)
                for (size_t k = 0; k < sizeof cont; k++) {
                    b[0] = (unsigned char)x, b[1] = cont[i], b[2] = cont[j], b[3] = cont[k];
                    agree(b, 4);
                }
}
END_TEST

START_TEST(utf8_rfc3629_table)
{
    uint32_t cp;
    static const char *const bad[] = {"\xC0\xAF", "\xE0\x80\xAF", "\xF0\x80\x80\xAF",
                                      "\xED\xA0\x80", "\xED\xBF\xBF", "\xF4\x90\x80\x80",
                                      "\xF8\x88\x80\x80\x80", "\x80", "\xBF", "\xE2\x82",
                                      "\xFE", "\xFF"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_msg(tl_utf8_next(bad[i], &cp) == 0, "bad[%zu] accepted", i);
    ck_assert_uint_eq(tl_utf8_next("\xE2\x82\xAC", &cp), 3); /* the euro sign */
    ck_assert_uint_eq(cp, 0x20AC);
    ck_assert_uint_eq(tl_utf8_next("\xF4\x8F\xBF\xBF", &cp), 4);
    ck_assert_uint_eq(cp, 0x10FFFF);
    ck_assert_uint_eq(tl_utf8_next("\xED\x9F\xBF", &cp), 3);
    ck_assert_uint_eq(cp, 0xD7FF);
}
END_TEST

START_TEST(safe_text_escapes)
{
    char buf[128];
    ck_assert_str_eq(tl_safe_text("a\033[31mb", buf, sizeof buf, 0), "a\\x1b[31mb");
    ck_assert_str_eq(tl_safe_text("t\x7f\a\r", buf, sizeof buf, 0), "t\\x7f\\x07\\x0d");
    /* U+009B is CSI to a UTF-8 terminal; a lone 0x9B is CSI to a Latin one */
    ck_assert_str_eq(tl_safe_text("\xC2\x9B" "2J \x9B", buf, sizeof buf, 0),
                     "\\u009b2J \\x9b");
    ck_assert_str_eq(tl_safe_text("a\nb", buf, sizeof buf, 0), "a\\x0ab");
    ck_assert_str_eq(tl_safe_text("a\nb", buf, sizeof buf, TL_SAFE_KEEP_NEWLINE), "a\nb");
    ck_assert_str_eq(tl_safe_text("высота h, ϑ̇2", buf, sizeof buf, 0), "высота h, ϑ̇2");
    /* cut at a character: 4 bytes hold "ab" and its end, no half of "ы" */
    ck_assert_str_eq(tl_safe_text("abы", buf, 4, 0), "ab");
    ck_assert_str_eq(tl_safe_text("ab\033", buf, 6, 0), "ab");
}
END_TEST

START_TEST(temporary_names)
{
    char a[4096], b[4096];
    ck_assert_int_eq(tl_tmp_name("out/dir/entry-v1.csv", a, sizeof a), 0);
    ck_assert_int_eq(tl_tmp_name("out/dir/entry-v1.csv", b, sizeof b), 0);
    ck_assert_int_eq(strncmp(a, "out/dir/.entry-v1.csv.trajlab-", 30), 0);
    ck_assert_str_eq(a + strlen(a) - 4, ".tmp");
    ck_assert_uint_eq(strlen(a), strlen("out/dir/.entry-v1.csv.trajlab-XXXXXX.tmp"));
    ck_assert_str_ne(a, b);
    /* a name of 255 bytes: the temporary one stays within 255 too, cut
     * between characters */
    char longname[300];
    strcpy(longname, "d/");
    for (int i = 0; i < 127; i++)
        strcat(longname, "ы");
    strcat(longname, "x");
    ck_assert_int_eq(tl_tmp_name(longname, a, sizeof a), 0);
    const char *last = strrchr(a, '/') + 1;
    ck_assert_uint_le(strlen(last), 255);
    uint32_t cp;
    for (const char *p = last; *p;) {
        size_t n = tl_utf8_next(p, &cp);
        ck_assert_uint_gt(n, 0);
        p += n;
    }
    ck_assert_int_eq(tl_tmp_name("", a, sizeof a), -1);
}
END_TEST

/* A child registers two files and a directory, then gets SIGTERM: they
 * are removed and the child ends by SIGTERM (not exit 0 or 1). */
START_TEST(signal_removes_registered)
{
    char dir[] = "/tmp/trajlab-cleanup-XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(dir));
    char sub[256], f1[256], f2[256], keep[256];
    snprintf(sub, sizeof sub, "%s/stage", dir);
    snprintf(f1, sizeof f1, "%s/stage/a.png", dir);
    snprintf(f2, sizeof f2, "%s/b.csv", dir);
    snprintf(keep, sizeof keep, "%s/keep.csv", dir);
    int ready[2];
    ck_assert_int_eq(pipe(ready), 0);
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        tl_cleanup_catch_signals();
        mkdir(sub, 0700);
        tl_cleanup_add(sub, TL_CLEANUP_DIR);
        close(open(f1, O_WRONLY | O_CREAT, 0600));
        tl_cleanup_add(f1, TL_CLEANUP_FILE);
        tl_atomic a;
        if (tl_atomic_open(&a, keep) != 0)
            _exit(3);
        fputs("half", a.fp);
        close(open(f2, O_WRONLY | O_CREAT, 0600));
        int k = tl_cleanup_add(f2, TL_CLEANUP_FILE);
        tl_cleanup_drop(k); /* dropped: it stays */
        if (write(ready[1], "x", 1) != 1)
            _exit(4);
        for (;;)
            pause();
    }
    char c;
    ck_assert_int_eq(read(ready[0], &c, 1), 1);
    kill(pid, SIGTERM);
    int status = 0;
    ck_assert_int_eq(waitpid(pid, &status, 0), pid);
    ck_assert_msg(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM, "status %#x", status);
    struct stat st;
    ck_assert_int_ne(stat(f1, &st), 0);
    ck_assert_int_ne(stat(sub, &st), 0);
    ck_assert_int_ne(stat(keep, &st), 0); /* never committed */
    ck_assert_int_eq(stat(f2, &st), 0);
    unlink(f2);
    ck_assert_int_eq(rmdir(dir), 0); /* nothing else is left: no temporary file */
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("safetext");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, utf8_against_libc);
    tcase_add_test(tc, utf8_rfc3629_table);
    tcase_add_test(tc, safe_text_escapes);
    tcase_add_test(tc, temporary_names);
    tcase_add_test(tc, signal_removes_registered);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
