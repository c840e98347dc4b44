/* trajlab: the instructor's tools: the class list and its assignment of
 * variants, the quantities of a report, their tolerances (one rule
 * table), the checking of answers and the answer key's table. The CLI
 * (assign, key, check) and the interface's check form use this file
 * alone, so that both judge an answer the same way. */
#include <config.h>

#include "app/app-class.h"
#include "app/app-text.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/prng.h"
#include "io/atomic.h"
#include "io/csv.h"

#define N_(s) s

/* ---- the class list ---------------------------------------------------------- */

/* Length of the well-formed UTF-8 sequence at s (at most n bytes), or 0. */
static size_t utf8_seq(const unsigned char *s, size_t n)
{
    size_t len;
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    if (c >= 0xC2 && c <= 0xDF)
        len = 2;
    else if (c >= 0xE0 && c <= 0xEF)
        len = 3;
    else if (c >= 0xF0 && c <= 0xF4)
        len = 4;
    else
        return 0;
    if (n < len)
        return 0;
    for (size_t i = 1; i < len; i++)
        if ((s[i] & 0xC0) != 0x80)
            return 0;
    if ((c == 0xE0 && s[1] < 0xA0) || (c == 0xED && s[1] > 0x9F) ||
        (c == 0xF0 && s[1] < 0x90) || (c == 0xF4 && s[1] > 0x8F))
        return 0; /* overlong, surrogate, beyond U+10FFFF */
    return len;
}

static int utf8_valid(const char *s, size_t n)
{
    const unsigned char *u = (const unsigned char *)s;
    for (size_t i = 0; i < n;) {
        size_t k = utf8_seq(u + i, n - i);
        if (k == 0 || (k == 1 && u[i] < 0x20 && u[i] != '\t'))
            return 0;
        i += k;
    }
    return 1;
}

static int add_name(tl_class_list *l, const char *s, size_t n)
{
    char **grown = realloc(l->names, (l->count + 1) * sizeof *grown);
    if (!grown)
        return -1;
    l->names = grown;
    if (!(l->names[l->count] = malloc(n + 1)))
        return -1;
    memcpy(l->names[l->count], s, n);
    l->names[l->count++][n] = '\0';
    return 0;
}

tl_status tl_class_list_parse(const char *text, size_t len, const char *what,
                              tl_class_list *out, tl_error *err)
{
    out->count = 0;
    out->names = NULL;
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
        text += 3, len -= 3;
    size_t line = 0;
    for (size_t at = 0; at < len;) {
        const char *nl = memchr(text + at, '\n', len - at);
        size_t end = nl ? (size_t)(nl - text) : len, a = at, b = end;
        line++;
        while (a < b && (text[a] == ' ' || text[a] == '\t'))
            a++;
        while (b > a && (text[b - 1] == ' ' || text[b - 1] == '\t' || text[b - 1] == '\r'))
            b--;
        if (!utf8_valid(text + a, b - a)) {
            tl_class_list_free(out);
            return tl_error_set(err, TL_EINVAL,
                                "%s, line %zu: not UTF-8 text (save the class list as UTF-8)",
                                what, line);
        }
        if (b > a && add_name(out, text + a, b - a) != 0) {
            tl_class_list_free(out);
            return tl_error_set(err, TL_ENOMEM, "%s: out of memory", what);
        }
        at = end + 1;
    }
    if (out->count == 0)
        return tl_error_set(err, TL_EINVAL,
                            "%s: the class list is empty (expected one name a line)", what);
    return TL_OK;
}

tl_status tl_class_list_read(const char *path, tl_class_list *out, tl_error *err)
{
    out->count = 0;
    out->names = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return tl_error_set(err, TL_EINVAL, "--students %s: %s", path, strerror(errno));
    char *text = NULL;
    size_t len = 0, cap = 0;
    int failed = 0;
    for (;;) {
        if (len + 4096 > cap) {
            char *g = realloc(text, cap = cap ? 2 * cap : 8192);
            if (!g) {
                failed = 1;
                break;
            }
            text = g;
        }
        size_t n = fread(text + len, 1, cap - len, f);
        len += n;
        if (n == 0)
            break;
    }
    int bad = ferror(f);
    int e = errno;
    fclose(f);
    tl_status st;
    if (failed)
        st = tl_error_set(err, TL_ENOMEM, "%s: out of memory", path);
    else if (bad)
        st = tl_error_set(err, TL_EINVAL, "--students %s: %s", path, strerror(e));
    else
        st = tl_class_list_parse(text ? text : "", len, path, out, err);
    free(text);
    return st;
}

void tl_class_list_free(tl_class_list *l)
{
    for (size_t i = 0; i < l->count; i++)
        free(l->names[i]);
    free(l->names);
    l->names = NULL;
    l->count = 0;
}

/* ---- the assignment ------------------------------------------------------------ */

/* Uniform in 0..n-1 without the bias of a plain modulo (rejects the top
 * partial block of 2^64), so the shuffle is fair and the same everywhere. */
static uint64_t rng_below(tl_rng *r, uint64_t n)
{
    uint64_t limit = UINT64_MAX - UINT64_MAX % n, x;
    do
        x = tl_rng_next(r);
    while (x >= limit);
    return x % n;
}

tl_status tl_class_assign(size_t n, size_t nvariants, uint64_t seed, size_t *variant,
                          tl_error *err)
{
    if (nvariants == 0)
        return tl_error_set(err, TL_EINVAL, "%s", "the problem has no variants to assign");
    size_t *perm = malloc(nvariants * sizeof *perm);
    if (!perm)
        return tl_error_set(err, TL_ENOMEM, "%s", "out of memory");
    for (size_t i = 0; i < n; i++) {
        size_t k = i % nvariants;
        if (k == 0) {
            /* each round its own stream: the golden-ratio step keeps the
               rounds' seeds apart */
            tl_rng r;
            tl_rng_seed(&r, seed ^ (0x9E3779B97F4A7C15u * (uint64_t)(i / nvariants + 1)));
            for (size_t j = 0; j < nvariants; j++)
                perm[j] = j + 1;
            for (size_t j = nvariants - 1; j > 0; j--) {
                size_t m = (size_t)rng_below(&r, (uint64_t)j + 1), t = perm[j];
                perm[j] = perm[m];
                perm[m] = t;
            }
        }
        variant[i] = perm[k];
    }
    free(perm);
    return TL_OK;
}

static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

int tl_class_assign_csv(FILE *f, const tl_class_list *l, const size_t *variant)
{
    fputs("student,variant\n", f);
    for (size_t i = 0; i < l->count; i++) {
        csv_field(f, l->names[i]);
        fprintf(f, ",%zu\n", variant[i]);
    }
    return ferror(f) ? -1 : 0;
}

/* ---- the quantities ----------------------------------------------------------- */

static int checkable(const tl_output_def *d)
{
    return d->kind == TL_VAL_NUMBER || d->kind == TL_VAL_BOOL;
}

static int output_index(const tl_problem *p, const char *name)
{
    for (size_t i = 0; i < p->noutputs; i++)
        if (strcmp(p->outputs[i].name, name) == 0)
            return (int)i;
    return -1;
}

size_t tl_class_items(const tl_problem *p, size_t *idx, size_t max)
{
    size_t nr, n = 0;
    const char *const *r = tl_problem_report_items(p, &nr);
    if (r) {
        for (size_t i = 0; i < nr && n < max; i++) {
            int k = output_index(p, r[i]);
            if (k >= 0 && checkable(&p->outputs[k]))
                idx[n++] = (size_t)k;
        }
        return n;
    }
    for (size_t i = 0; i < p->noutputs && n < max; i++)
        if (checkable(&p->outputs[i]))
            idx[n++] = i;
    return n;
}

int tl_class_item_find(const tl_problem *p, const char *name)
{
    size_t idx[TL_CLASS_MAX];
    size_t n = tl_class_items(p, idx, TL_CLASS_MAX);
    for (size_t i = 0; i < n; i++)
        if (strcmp(p->outputs[idx[i]].name, name) == 0)
            return (int)idx[i];
    return -1;
}

void tl_class_item_names(const tl_problem *p, char *buf, size_t len)
{
    size_t idx[TL_CLASS_MAX], at = 0;
    size_t n = tl_class_items(p, idx, TL_CLASS_MAX);
    buf[0] = '\0';
    for (size_t i = 0; i < n && at < len; i++) {
        int w = snprintf(buf + at, len - at, "%s%s", i ? ", " : "", p->outputs[idx[i]].name);
        if (w < 0)
            break;
        at += (size_t)w;
    }
}

/* ---- the tolerances: one table ---------------------------------------------------
 *
 * The first rule that matches wins: a problem's own output, then an
 * output name in any problem, then a unit, then the default. Each is
 * set wide enough for the lab's own method (the book's RK4 with a 1 s
 * step, Kepler's equation to 0.001, the relaxed iteration (3.70)) and the
 * book's rounded constants, and narrow enough that a slip in a formula
 * (a wrong sign, degrees for radians, a missed factor) is caught. */
typedef struct tol_rule {
    const char *problem; /* NULL: any */
    const char *output;  /* NULL: any */
    const char *unit;    /* NULL: any */
    tl_tolerance tol;
} tol_rule;

static const tol_rule tol_rules[] = {
    /* closed forms of the orbit: the period to 0.1 % (1 % would pass a
       wrong Earth's radius) */
    {"groundtrack", "T_s", NULL, {0.001, 0.0}},
    {"groundtrack", "T_h", NULL, {0.001, 0.0}},
    /* the navigation fix: Newton to 1e-3 km, (3.70) to about a metre; a
       hundredth of a degree is about 1 km on the ground */
    {"navigation", "lat", NULL, {0.0, 0.01}},
    {"navigation", "lon", NULL, {0.0, 0.01}},
    {"navigation", "lat_book", NULL, {0.0, 0.01}},
    {"navigation", "X", NULL, {0.0, 1.0}},
    {"navigation", "Y", NULL, {0.0, 1.0}},
    {"navigation", "Z", NULL, {0.0, 1.0}},
    {"navigation", "r", NULL, {0.0, 1.0}},
    {"navigation", "H", NULL, {0.0, 1.0}},
    {"navigation", "h_R", NULL, {0.0, 1.0}},
    {"navigation", "H_book", NULL, {0.0, 1.0}},
    /* a count: the same count (half a unit either way) */
    {NULL, "n_ablation", NULL, {0.0, 0.5}},
    /* the count of Newton's iterations depends on the stopping test */
    {NULL, "iterations", NULL, {0.0, 1.0}},
    {NULL, "iterations_book", NULL, {0.0, 1.0}},
    /* the ablated thickness is small and follows the wall temperature's
       threshold closely: 5 % */
    {NULL, "delta", NULL, {0.05, 0.0}},
    /* the examples: n_max to 1 %, an altitude to 5 km */
    {NULL, "n_max", NULL, {0.01, 0.0}},
    /* the ascent's pitch program: the targeting stops anywhere inside
       the lab's 5 km and 5 degrees */
    {"ascent", "dtheta", NULL, {0.05, 0.002}},
    {"ascent", "rate2", NULL, {0.05, 1e-5}},
    /* per unit */
    {NULL, NULL, "km", {0.001, 5.0}},
    {NULL, NULL, "m", {0.01, 1.0}},
    {NULL, NULL, "deg", {0.0, 0.1}},
    {NULL, NULL, "s", {0.005, 1.0}},
    {NULL, NULL, "min", {0.005, 0.02}},
    {NULL, NULL, "h", {0.001, 0.0}},
    {NULL, NULL, "m/s", {0.01, 1.0}},
    {NULL, NULL, "K", {0.01, 5.0}},
    {NULL, NULL, "%", {0.0, 0.5}},
    /* the default: 1 % */
    {NULL, NULL, NULL, {0.01, 0.0}},
};

tl_tolerance tl_class_tolerance(const tl_problem *p, size_t out)
{
    const tl_output_def *d = &p->outputs[out];
    if (d->kind != TL_VAL_NUMBER)
        return (tl_tolerance){0.0, 0.0};
    for (size_t i = 0; i < sizeof tol_rules / sizeof tol_rules[0]; i++) {
        const tol_rule *r = &tol_rules[i];
        if ((!r->problem || strcmp(r->problem, p->id) == 0) &&
            (!r->output || strcmp(r->output, d->name) == 0) &&
            (!r->unit || strcmp(r->unit, d->unit ? d->unit : "") == 0))
            return r->tol;
    }
    return (tl_tolerance){0.01, 0.0};
}

const char *tl_class_tolerance_text(const tl_tolerance *t, const char *unit, char *buf,
                                    size_t len)
{
    const char *u = unit && unit[0] ? tl_app_tr(unit) : "";
    const char *sp = u[0] ? " " : "";
    if (t->rel > 0 && t->abs > 0)
        snprintf(buf, len, "±max(%g %%, %g%s%s)", t->rel * 100, t->abs, sp, u);
    else if (t->rel > 0)
        snprintf(buf, len, "±%g %%", t->rel * 100);
    else if (t->abs > 0)
        snprintf(buf, len, "±%g%s%s", t->abs, sp, u);
    else
        snprintf(buf, len, "%s", tl_app_tr(N_("exact match")));
    return buf;
}

/* ---- checking ---------------------------------------------------------------- */

static int word_is(const char *s, const char *const *words)
{
    for (; *words; words++)
        if (strcmp(s, *words) == 0)
            return 1;
    return 0;
}

tl_status tl_class_parse_value(const tl_problem *p, size_t out, const char *text,
                               tl_class_answer *a, tl_error *err)
{
    static const char *const yes[] = {"yes", "y", "1", "true", "да", "Да", "ДА", NULL};
    static const char *const no[] = {"no", "n", "0", "false", "нет", "Нет", "НЕТ", NULL};
    static const char *const none[] = {"-", "—", "none", NULL};
    const tl_output_def *d = &p->outputs[out];
    char v[128];
    while (*text == ' ')
        text++;
    snprintf(v, sizeof v, "%s", text);
    for (size_t n = strlen(v); n > 0 && v[n - 1] == ' ';)
        v[--n] = '\0';
    memset(a, 0, sizeof *a);
    a->out = out;
    if (word_is(v, none)) {
        a->none = 1;
        return TL_OK;
    }
    if (d->kind == TL_VAL_BOOL) {
        if (word_is(v, yes) || word_is(v, no)) {
            a->value = word_is(v, yes);
            return TL_OK;
        }
        return tl_error_set(err, TL_EINVAL, "%s = \"%s\": expected yes or no", d->name, v);
    }
    /* a decimal comma, as a Russian spreadsheet writes it */
    char *c = strchr(v, ',');
    if (c && !strchr(v, '.') && !strchr(c + 1, ','))
        *c = '.';
    char *end = NULL;
    errno = 0;
    double x = strtod(v, &end);
    if (!v[0] || end == v || *end || errno == ERANGE || !isfinite(x))
        return tl_error_set(err, TL_EINVAL, "%s = \"%s\": expected a number in %s", d->name, v,
                            d->unit && d->unit[0] ? d->unit : "the quantity's units (none)");
    a->value = x;
    return TL_OK;
}

tl_status tl_class_parse_answer(const tl_problem *p, const char *assignment,
                                tl_class_answer *a, tl_error *err)
{
    const char *eq = strchr(assignment, '=');
    char name[64], known[2048];
    if (!eq || eq == assignment)
        return tl_error_set(err, TL_EINVAL, "--answer \"%s\": expected NAME=VALUE", assignment);
    snprintf(name, sizeof name, "%.*s", (int)(eq - assignment), assignment);
    int k = tl_class_item_find(p, name);
    if (k < 0) {
        tl_class_item_names(p, known, sizeof known);
        return tl_error_set(err, TL_EINVAL, "--answer %s: %s has no such quantity; known: %s",
                            name, p->id, known);
    }
    return tl_class_parse_value(p, (size_t)k, eq + 1, a, err);
}

void tl_class_judge(const tl_problem *p, const tl_result *res, tl_class_answer *a)
{
    const tl_summary_item *it = a->out < res->nsummary ? &res->summary[a->out] : NULL;
    a->tol = tl_class_tolerance(p, a->out);
    a->judged = 1;
    /* a value set to NaN (transfer's A2 when the orbits do not cross) is
       not computed, as run --json says (null) */
    a->ref_set = it && it->set && (it->kind != TL_VAL_NUMBER || isfinite(it->value));
    a->ref = a->ref_set ? it->value / (it->scale != 0.0 ? it->scale : 1.0) : NAN;
    if (!a->ref_set || a->none) {
        a->right = !a->ref_set && a->none;
        return;
    }
    if (it->kind == TL_VAL_BOOL) {
        a->right = (a->value != 0) == (it->value != 0);
        return;
    }
    double allowed = fmax(a->tol.rel * fabs(a->ref), a->tol.abs);
    a->right = fabs(a->value - a->ref) <= allowed * (1 + 1e-12);
}

const char *tl_class_value_text(const tl_result *res, size_t out, char *buf, size_t len)
{
    const tl_summary_item *it = out < res->nsummary ? &res->summary[out] : NULL;
    if (!it || !it->set || (it->kind == TL_VAL_NUMBER && !isfinite(it->value)))
        snprintf(buf, len, "-");
    else if (it->kind == TL_VAL_NUMBER)
        snprintf(buf, len, "%.6g", it->value / (it->scale != 0.0 ? it->scale : 1.0));
    else if (it->kind == TL_VAL_BOOL)
        snprintf(buf, len, "%s", tl_app_tr(it->value != 0 ? N_("yes") : N_("no")));
    else
        snprintf(buf, len, "%s", it->text ? tl_app_tr(it->text) : "");
    return buf;
}

/* ---- the answer key ------------------------------------------------------------ */

size_t tl_class_key_items(const tl_problem *p, const tl_result *const *res, size_t nrows,
                          size_t *idx, size_t max)
{
    size_t nr, n = 0;
    const char *const *r = tl_problem_report_items(p, &nr);
    if (r) {
        for (size_t i = 0; i < nr && n < max; i++) {
            int k = output_index(p, r[i]);
            if (k >= 0)
                idx[n++] = (size_t)k;
        }
        return n;
    }
    for (size_t i = 0; i < p->noutputs && n < max; i++)
        for (size_t j = 0; j < nrows; j++)
            if (res[j] && res[j]->status == TL_OK && i < res[j]->nsummary &&
                res[j]->summary[i].set &&
                (res[j]->summary[i].kind != TL_VAL_NUMBER || isfinite(res[j]->summary[i].value))) {
                idx[n++] = i;
                break;
            }
    return n;
}

static void tb_csv(tl_text *b, const char *s, int ru)
{
    if (!tl_csv_needs_quotes(s, ru)) {
        tl_text_add(b, s);
        return;
    }
    tl_text_add(b, "\"");
    for (; *s; s++) {
        char c[3] = {*s, *s == '"' ? '"' : '\0', '\0'};
        tl_text_add(b, c);
    }
    tl_text_add(b, "\"");
}

/* A cell of the key: "%.10g" (the digits of run --json), 1/0 or yes/no,
 * a text, "" when not computed. */
static void key_cell(const tl_result *res, size_t out, int md, int ru, char *buf, size_t len)
{
    const tl_summary_item *it = res && res->status == TL_OK && out < res->nsummary
                                    ? &res->summary[out]
                                    : NULL;
    if (!it || !it->set || (it->kind == TL_VAL_NUMBER && !isfinite(it->value)))
        snprintf(buf, len, "%s", md ? "—" : ""); /* as run --json: null */
    else if (it->kind == TL_VAL_NUMBER && !md)
        tl_csv_number(it->value / (it->scale != 0.0 ? it->scale : 1.0), ru, buf, len);
    else if (it->kind == TL_VAL_NUMBER)
        snprintf(buf, len, "%.6g", it->value / (it->scale != 0.0 ? it->scale : 1.0));
    else if (it->kind == TL_VAL_BOOL)
        snprintf(buf, len, "%s",
                 md ? tl_app_tr(it->value != 0 ? N_("yes") : N_("no")) : it->value != 0 ? "1" : "0");
    else
        snprintf(buf, len, "%s", it->text ? (md ? tl_app_tr(it->text) : it->text) : "");
}

/* The key's CSV in the style ru (--csv ru: ';' and decimal commas). */
static void key_csv(const tl_problem *p, const char *row_head, const char *const *labels,
                    const tl_result *const *res, size_t nrows, const size_t *idx, size_t n,
                    int ru, tl_text *b)
{
    char cell[256];
    const char sep[2] = {tl_csv_sep(ru), '\0'};
    tl_text_add(b, row_head);
    for (size_t i = 0; i < n; i++) {
        const tl_output_def *d = &p->outputs[idx[i]];
        tl_text_add(b, sep);
        if (d->kind == TL_VAL_NUMBER && d->unit && d->unit[0])
            snprintf(cell, sizeof cell, "%s [%s]", d->name, d->unit);
        else
            snprintf(cell, sizeof cell, "%s", d->name);
        tb_csv(b, cell, ru);
    }
    tl_text_add(b, "\n");
    for (size_t r = 0; r < nrows; r++) {
        tb_csv(b, labels[r], ru);
        for (size_t i = 0; i < n; i++) {
            key_cell(res[r], idx[i], 0, ru, cell, sizeof cell);
            tl_text_add(b, sep);
            tb_csv(b, cell, ru);
        }
        tl_text_add(b, "\n");
    }
}

/* A Markdown cell: a "|" would end it. */
static void tb_md(tl_text *b, const char *s)
{
    for (; *s; s++) {
        char c[3] = {*s, '\0', '\0'};
        if (*s == '|')
            c[0] = '\\', c[1] = '|';
        tl_text_add(b, c);
    }
}

static void key_md(const tl_problem *p, const char *row_head, const char *const *labels,
                   const tl_result *const *res, size_t nrows, const size_t *idx, size_t n,
                   const char *title, tl_text *b)
{
    char cell[512], tol[96];
    tl_text_add(b, "# ");
    tb_md(b, title);
    tl_text_add(b, "\n\n| ");
    tb_md(b, tl_app_tr(row_head));
    for (size_t i = 0; i < n; i++) {
        const tl_output_def *d = &p->outputs[idx[i]];
        tl_text_add(b, " | ");
        tb_md(b, d->name);
        if (d->kind == TL_VAL_NUMBER && d->unit && d->unit[0]) {
            tl_text_add(b, ", ");
            tb_md(b, tl_app_tr(d->unit));
        }
    }
    tl_text_add(b, " |\n|---");
    for (size_t i = 0; i < n; i++)
        tl_text_add(b, "|---:");
    tl_text_add(b, "|\n");
    for (size_t r = 0; r < nrows; r++) {
        tl_text_add(b, "| ");
        tb_md(b, labels[r]);
        for (size_t i = 0; i < n; i++) {
            key_cell(res[r], idx[i], 1, 0, cell, sizeof cell);
            tl_text_add(b, " | ");
            tb_md(b, cell);
        }
        tl_text_add(b, " |\n");
    }
    tl_text_add(b, "\n");
    for (size_t r = 0; r < nrows; r++)
        if (res[r] && res[r]->status != TL_OK) {
            char said[TL_MSG_MAX];
            snprintf(cell, sizeof cell, tl_app_tr(N_("%s %s: not computed: ")),
                     tl_app_tr(row_head), labels[r]);
            tb_md(b, cell);
            tb_md(b, tl_app_say_result(res[r], said, sizeof said));
            tl_text_add(b, "\n\n");
        }
    for (size_t i = 0; i < n; i++) {
        const tl_output_def *d = &p->outputs[idx[i]];
        tl_tolerance t = tl_class_tolerance(p, idx[i]);
        tl_text_add(b, "- ");
        tb_md(b, d->name);
        tl_text_add(b, ": ");
        tb_md(b, tl_app_tr(d->label));
        if (d->kind == TL_VAL_BOOL) {
            tb_md(b, tl_app_tr(N_(" (checked: yes or no)")));
        } else if (checkable(d)) {
            tl_class_tolerance_text(&t, d->unit, tol, sizeof tol);
            snprintf(cell, sizeof cell, tl_app_tr(N_(" (checked to %s)")), tol);
            tb_md(b, cell);
        }
        tl_text_add(b, "\n");
    }
}

tl_status tl_class_key_write(const tl_problem *p, const char *row_head,
                             const char *const *row_labels, const tl_result *const *res,
                             size_t nrows, const char *title, const char *dir,
                             const char *base, tl_export_list *out, tl_error *err)
{
    return tl_class_key_write_as(p, row_head, row_labels, res, nrows, title, dir, base, 0, out,
                                 err);
}

tl_status tl_class_key_write_as(const tl_problem *p, const char *row_head,
                                const char *const *row_labels, const tl_result *const *res,
                                size_t nrows, const char *title, const char *dir,
                                const char *base, int csv_ru, tl_export_list *out,
                                tl_error *err)
{
    size_t idx[TL_CLASS_MAX];
    size_t n = tl_class_key_items(p, res, nrows, idx, TL_CLASS_MAX);
    char csv_name[256], md_name[256];
    tl_text csv = {0}, md = {0};
    key_csv(p, row_head, row_labels, res, nrows, idx, n, csv_ru, &csv);
    key_md(p, row_head, row_labels, res, nrows, idx, n, title, &md);
    snprintf(csv_name, sizeof csv_name, "%s.csv", base);
    snprintf(md_name, sizeof md_name, "%s.md", base);
    /* the two files of the key: both or neither */
    const char *names[2] = {csv_name, md_name};
    const char *texts[2] = {csv.failed ? NULL : csv.s ? csv.s : "",
                            md.failed ? NULL : md.s ? md.s : ""};
    size_t lens[2] = {csv.len, md.len};
    tl_status st = tl_app_write_set(dir, base, 2, names, texts, lens, out, err);
    free(csv.s);
    free(md.s);
    return st;
}
