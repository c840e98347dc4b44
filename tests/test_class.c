/* The instructor's tools (app/app-class.c) against independent truths:
 *   - the assignment: every block of nvariants students is a permutation
 *     of 1..nvariants (so every variant is used before any repeats and the
 *     counts differ by at most one), for many sizes and seeds; a longer
 *     list keeps the shorter one's mapping; the shuffle is fair (each
 *     variant first equally often over many seeds, a chi-square bound);
 *   - the class list: BOM, CR LF, blank lines, spaces, Cyrillic kept byte
 *     for byte; text that is not UTF-8 refused with its line;
 *   - the judgement at the edges of a stated tolerance (arithmetic on a
 *     hand-made result); every number of every problem has a tolerance;
 *   - a second method: the lab's own method (the book's RK4, Kepler's
 *     fixed point; navigation's relaxed (3.70)) gives answers that check
 *     right against the accurate reference for every variant, for the
 *     quantities PART 6 of the inventory lists. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "app/app-class.h"
#include "app/app.h"
#include "problem.h"

static int is_permutation(const size_t *v, size_t n, size_t nv)
{
    int seen[64] = {0};
    for (size_t i = 0; i < n; i++) {
        if (v[i] < 1 || v[i] > nv || seen[v[i]])
            return 0;
        seen[v[i]] = 1;
    }
    return 1;
}

START_TEST(assign_blocks_are_permutations)
{
    size_t v[200], w[200];
    tl_error err;
    for (size_t nv = 1; nv <= 30; nv++)
        for (uint64_t seed = 0; seed < 20; seed++) {
            size_t n = 3 * nv + seed % 7;
            ck_assert_int_eq(tl_class_assign(n, nv, seed, v, &err), TL_OK);
            for (size_t b = 0; b < n; b += nv)
                ck_assert_msg(is_permutation(v + b, n - b < nv ? n - b : nv, nv),
                              "nv %zu seed %llu block %zu", nv, (unsigned long long)seed, b);
            ck_assert_int_eq(tl_class_assign(n + 11, nv, seed, w, &err), TL_OK);
            ck_assert_mem_eq(v, w, n * sizeof v[0]);
        }
    ck_assert_int_eq(tl_class_assign(5, 0, 1, v, &err), TL_EINVAL);
}
END_TEST

START_TEST(assign_seeds_differ_and_are_fair)
{
    enum { NV = 5, SEEDS = 20000 };
    size_t v[NV], a[20], b[20];
    long first[NV + 1] = {0};
    tl_error err;
    for (uint64_t s = 0; s < SEEDS; s++) {
        tl_class_assign(NV, NV, s, v, &err);
        first[v[0]]++;
    }
    /* chi-square with 4 degrees of freedom: 18.5 is the 0.1 % point */
    double chi2 = 0, e = SEEDS / (double)NV;
    for (int k = 1; k <= NV; k++)
        chi2 += (first[k] - e) * (first[k] - e) / e;
    ck_assert_msg(chi2 < 18.5, "chi2 = %g", chi2);
    tl_class_assign(20, 20, 7, a, &err);
    tl_class_assign(20, 20, 8, b, &err);
    ck_assert(memcmp(a, b, sizeof a) != 0);
}
END_TEST

START_TEST(class_list_reads_names)
{
    const char text[] = "\xEF\xBB\xBF  Иванов Иван \r\n\r\n\tЁлкина Алёна\r\n   \nSmith";
    tl_class_list l;
    tl_error err;
    ck_assert_int_eq(tl_class_list_parse(text, sizeof text - 1, "c.txt", &l, &err), TL_OK);
    ck_assert_uint_eq(l.count, 3);
    ck_assert_str_eq(l.names[0], "Иванов Иван");
    ck_assert_str_eq(l.names[1], "Ёлкина Алёна");
    ck_assert_str_eq(l.names[2], "Smith");
    tl_class_list_free(&l);
    const char bad[] = "Ok\n\xC0\xAF overlong\n";
    ck_assert_int_eq(tl_class_list_parse(bad, sizeof bad - 1, "c.txt", &l, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "c.txt, line 2: not UTF-8 text (save the class list as UTF-8)");
    ck_assert_int_eq(tl_class_list_parse(" \n\n", 3, "c.txt", &l, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "c.txt: the class list is empty (expected one name a line)");
}
END_TEST

/* a result of problem p with output name set to shown (in shown units) */
static void fake(const tl_problem *p, tl_result *r, const char *name, double shown)
{
    tl_result_init(r);
    ck_assert_int_eq(tl_result_bind(r, p->outputs, p->noutputs), TL_OK);
    for (size_t i = 0; i < p->noutputs; i++)
        if (strcmp(p->outputs[i].name, name) == 0)
            tl_result_set(r, i, shown * (p->outputs[i].scale ? p->outputs[i].scale : 1.0));
}

/* Judges "NAME=VALUE" for any declared output NAME (a report item or
 * not: the descriptors' report items may name fewer). */
static int judge(const tl_problem *p, const tl_result *r, const char *answer)
{
    tl_class_answer a;
    tl_error err;
    const char *eq = strchr(answer, '=');
    size_t k = 0;
    while (k < p->noutputs && (strncmp(p->outputs[k].name, answer, (size_t)(eq - answer)) ||
                               p->outputs[k].name[eq - answer]))
        k++;
    ck_assert_msg(k < p->noutputs, "%s: no output %s", p->id, answer);
    ck_assert_msg(tl_class_parse_value(p, k, eq + 1, &a, &err) == TL_OK, "%s", err.msg);
    tl_class_judge(p, r, &a);
    return a.right;
}

START_TEST(tolerance_edges)
{
    const tl_problem *entry = tl_problem_find("entry"), *ascent = tl_problem_find("ascent");
    tl_result r;
    fake(entry, &r, "n_max", 8.0); /* 1 %: 0.08 */
    ck_assert(judge(entry, &r, "n_max=8.079"));
    ck_assert(judge(entry, &r, "n_max=7,921"));
    ck_assert(!judge(entry, &r, "n_max=8.081"));
    ck_assert(!judge(entry, &r, "t1=100")); /* not computed: a number is wrong */
    ck_assert(judge(entry, &r, "t1=-"));    /* ... and "-" right */
    tl_result_free(&r);
    fake(ascent, &r, "h_k2", 250.0); /* max(0.1 % = 0.25 km, 5 km) */
    ck_assert(judge(ascent, &r, "h_k2=254.99"));
    ck_assert(!judge(ascent, &r, "h_k2=244.99"));
    tl_result_free(&r);
    fake(ascent, &r, "theta_k2", 10.0); /* 0.1 deg */
    ck_assert(judge(ascent, &r, "theta_k2=10.099"));
    ck_assert(!judge(ascent, &r, "theta_k2=9.899"));
    tl_result_free(&r);
    tl_class_answer a;
    tl_error err;
    ck_assert_int_eq(tl_class_parse_answer(entry, "nmax=8", &a, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "known: n_max, "));
    ck_assert_int_eq(tl_class_parse_answer(entry, "n_max=8x", &a, &err), TL_EINVAL);
    ck_assert_int_eq(tl_class_parse_value(entry, 0, "да", &a, &err), TL_EINVAL); /* a number */
    ck_assert_int_eq(tl_class_parse_value(entry, 0, "8,5", &a, &err), TL_OK);
    ck_assert(a.value == 8.5);
}
END_TEST

START_TEST(every_number_has_a_tolerance)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t k = 0; k < n; k++)
        for (size_t i = 0; i < all[k]->noutputs; i++) {
            tl_tolerance t = tl_class_tolerance(all[k], i);
            if (all[k]->outputs[i].kind == TL_VAL_NUMBER)
                ck_assert_msg(t.rel > 0 || t.abs > 0, "%s %s", all[k]->id,
                              all[k]->outputs[i].name);
            ck_assert(t.rel >= 0 && t.rel <= 0.05 && t.abs >= 0);
        }
}
END_TEST

/* Runs variant v of p with method m. */
static void run_variant(const tl_problem *p, size_t v, tl_method m, tl_result *r)
{
    tl_variants vt;
    tl_error err;
    double shown[TL_MAX_PARAMS];
    ck_assert_int_eq(tl_variants_load(tl_datadir(), p, &vt, &err), TL_OK);
    ck_assert_int_eq(tl_app_values(p, &vt, v, shown, &err), TL_OK);
    tl_variants_free(&vt);
    tl_run_opts o = {.method = m};
    tl_result_init(r);
    ck_assert_int_eq(tl_problem_run(p, shown, &o, r), TL_OK);
}

/* Every variant's answers from the book's method (or from the output
 * named in `from`) check right against the accurate run. */
static void second_method(const char *id, const char *const *names, const char *const *from)
{
    const tl_problem *p = tl_problem_find(id);
    tl_variants vt;
    tl_error err;
    ck_assert_int_eq(tl_variants_load(tl_datadir(), p, &vt, &err), TL_OK);
    size_t nv = vt.count;
    tl_variants_free(&vt);
    for (size_t v = 1; v <= nv; v++) {
        tl_result acc, book;
        run_variant(p, v, 0, &acc);
        run_variant(p, v, from ? 0 : TL_METHOD_BOOK, &book);
        for (size_t i = 0; names[i]; i++) {
            const tl_summary_item *b = tl_result_find(&book, from ? from[i] : names[i]);
            char ans[128];
            if (b->set)
                snprintf(ans, sizeof ans, "%s=%.10g", names[i], b->value / b->scale);
            else
                snprintf(ans, sizeof ans, "%s=-", names[i]);
            ck_assert_msg(judge(p, &acc, ans), "%s variant %zu: %s against %.10g", id, v, ans,
                          tl_result_find(&acc, names[i])->value /
                              tl_result_find(&acc, names[i])->scale);
        }
        tl_result_free(&acc);
        tl_result_free(&book);
    }
}

START_TEST(the_labs_own_methods_check_right)
{
    static const char *const entry[] = {"n_max", "Q", "delta", "t_f", "V_f", "L", "Lc",
                                        "fk_max", "t1", "t2", "q_max", NULL};
    static const char *const ascent[] = {"t_k1", "V_k1", "h_k1", "L_k1", "theta_m_k1",
                                         "t_k2", "V_k2", "h_k2", "L_k2", "m_k2",
                                         "dtheta", "rate2", NULL};
    static const char *const gt[] = {"rp", "ra", "a", "T_s", "T_h", "lat_min", "lat_max",
                                     "shift", NULL};
    static const char *const nav[] = {"lat", "H", NULL};
    static const char *const nav_book[] = {"lat_book", "H_book", NULL};
    second_method("entry", entry, NULL);
    second_method("ascent", ascent, NULL);
    second_method("groundtrack", gt, NULL);
    second_method("navigation", nav, nav_book);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("class");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, assign_blocks_are_permutations);
    tcase_add_test(tc, assign_seeds_differ_and_are_fair);
    tcase_add_test(tc, class_list_reads_names);
    tcase_add_test(tc, tolerance_edges);
    tcase_add_test(tc, every_number_has_a_tolerance);
    tcase_add_test(tc, the_labs_own_methods_check_right);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
