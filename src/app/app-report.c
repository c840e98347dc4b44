/* trajlab: the lab report. The document is built once, as a list of
 * blocks (headings, paragraphs, tables, figures), from the descriptor
 * and the run; the Markdown and the PDF are two writers of that list, so
 * the two formats always say the same. The PDF is A4, laid out with
 * Pango on a cairo PDF surface: a block that does not fit goes to the
 * next page, and a long table continues there under its header. */
#include <config.h>

#include "app/app-report.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include "io/atomic.h"

#define _(s) tl_app_tr(s)
#define N_(s) s

/* ---- the lab numbers and the caption --------------------------------- */

/* The course's labs in the inventory's numbering (PART 6). */
static const char *const lab_ids[] = {"ascent", "groundtrack", "transfer", "navigation",
                                      "entry"};

int tl_app_lab_number(const tl_problem *p)
{
    if (!p->kind || strcmp(p->kind, "lab") != 0)
        return 0;
    for (size_t i = 0; i < sizeof lab_ids / sizeof lab_ids[0]; i++)
        if (strcmp(p->id, lab_ids[i]) == 0)
            return (int)i + 1;
    return 0;
}

static void add_text(char *buf, size_t len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void add_text(char *buf, size_t len, const char *fmt, ...)
{
    size_t n = strlen(buf);
    if (n + 1 >= len)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + n, len - n, fmt, ap);
    va_end(ap);
}

/* The values the origin starts from (variant, task or defaults). */
static int base_values(const tl_problem *p, const tl_app_origin *o, double *base)
{
    tl_error err;
    if (o->task)
        return tl_app_preset_values(p, o->task, base, &err) == TL_OK ? 0 : -1;
    tl_variants v;
    if (tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK)
        return -1;
    tl_status st = tl_app_values(p, &v, o->variant, base, &err);
    tl_variants_free(&v);
    return st == TL_OK ? 0 : -1;
}

void tl_app_caption(const tl_problem *p, const tl_app_origin *o, const double *shown,
                    char *buf, size_t len)
{
    buf[0] = '\0';
    if (o->task)
        add_text(buf, len, _("task %s"), o->task->id);
    else if (o->variant)
        add_text(buf, len, _("variant %zu"), o->variant);
    else
        add_text(buf, len, "%s", _("default values"));
    double base[TL_MAX_PARAMS];
    if (o->edited && base_values(p, o, base) == 0)
        for (size_t k = 0; k < p->nparams; k++) {
            const tl_param_def *d = &p->params[k];
            int end = d->kind == TL_PK_INTERVAL_END;
            /* an interval is told once, by its first entry */
            if (end || (base[k] == shown[k] &&
                        !(d->kind == TL_PK_INTERVAL && base[k + 1] != shown[k + 1])))
                continue;
            char v[128];
            const char *unit = tl_param_kind_of(d) == TL_PK_CHOICE ? "" : _(d->unit);
            add_text(buf, len, ", %s = %s%s%s",
                     d->symbol && d->symbol[0] ? tl_app_symbol(d->symbol) : d->name,
                     tl_app_value_text(p, shown, k, v, sizeof v), unit[0] ? " " : "", unit);
        }
    if (o->with_table)
        add_text(buf, len, ", %s", _("table input"));
    if (o->edited)
        add_text(buf, len, " %s", _("(edited)"));
}

/* ---- the document ------------------------------------------------------ */

typedef enum blk_kind { B_TITLE, B_HEAD, B_PARA, B_TABLE, B_FIGURE, B_BLANK } blk_kind;

typedef struct blk {
    blk_kind kind;
    char *text;    /* heading, paragraph, figure caption, table caption */
    char *path;    /* B_FIGURE: the PNG */
    size_t ncols, nrows; /* B_TABLE: a header row, then nrows */
    char **cells;  /* (nrows + 1) x ncols */
} blk;

typedef struct doc {
    blk *b;
    size_t n, cap;
    int failed;
} doc;

static char *str_printf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

static char *str_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return NULL;
    char *s = malloc((size_t)n + 1);
    if (!s)
        return NULL;
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return s;
}

static blk *doc_add(doc *d, blk_kind k, char *text)
{
    if (d->failed || (!text && k != B_BLANK && k != B_TABLE)) {
        free(text);
        d->failed = 1;
        return NULL;
    }
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 32;
        blk *g = realloc(d->b, cap * sizeof *g);
        if (!g) {
            free(text);
            d->failed = 1;
            return NULL;
        }
        d->b = g;
        d->cap = cap;
    }
    blk *b = &d->b[d->n++];
    memset(b, 0, sizeof *b);
    b->kind = k;
    b->text = text;
    return b;
}

/* A table of ncols columns with nrows rows under its header; the cells
 * are set with cell_set (row 0 is the header). */
static blk *doc_table(doc *d, char *caption, size_t ncols, size_t nrows)
{
    blk *b = doc_add(d, B_TABLE, caption);
    if (!b)
        return NULL;
    b->ncols = ncols;
    b->nrows = nrows;
    b->cells = calloc((nrows + 1) * ncols, sizeof *b->cells);
    if (!b->cells)
        d->failed = 1;
    return b->cells ? b : NULL;
}

static void cell_set(doc *d, blk *t, size_t row, size_t col, char *text)
{
    if (!t || !text) {
        free(text);
        d->failed = 1;
        return;
    }
    free(t->cells[row * t->ncols + col]);
    t->cells[row * t->ncols + col] = text;
}

static void doc_free(doc *d)
{
    for (size_t i = 0; i < d->n; i++) {
        blk *b = &d->b[i];
        free(b->text);
        free(b->path);
        if (b->cells)
            for (size_t k = 0; k < (b->nrows + 1) * b->ncols; k++)
                free(b->cells[k]);
        free(b->cells);
    }
    free(d->b);
}

/* ---- the report's content --------------------------------------------- */

typedef struct report_in {
    const tl_problem *p;
    const tl_result *res;
    const tl_app_origin *o;
    const double *shown;
    const tl_table *table;
    const tl_report_opts *ro;
    const char *dir, *base;
} report_in;

static void today(const tl_report_opts *ro, char *buf, size_t len)
{
    if (ro && ro->date) {
        snprintf(buf, len, "%s", ro->date);
        return;
    }
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    time_t t = sde && sde[0] ? (time_t)strtoll(sde, NULL, 10) : time(NULL);
    struct tm tm;
    if (!gmtime_r(&t, &tm) || strftime(buf, len, "%Y-%m-%d", &tm) == 0)
        snprintf(buf, len, "?");
}

static void title_block(doc *d, const report_in *in)
{
    const tl_problem *p = in->p;
    const tl_app_origin *o = in->o;
    int lab = tl_app_lab_number(p);
    if (o->task)
        doc_add(d, B_TITLE, str_printf(_("Computer task %s. %s"), o->task->id, _(o->task->title)));
    else if (lab)
        doc_add(d, B_TITLE, str_printf(_("Laboratory work %d. %s"), lab, tl_app_problem_title(p)));
    else
        doc_add(d, B_TITLE, str_printf("%s", tl_app_problem_title(p)));
    char what[256] = "";
    if (o->task)
        snprintf(what, sizeof what, _("Task %s"), o->task->id);
    else if (o->variant)
        snprintf(what, sizeof what, _("Variant %zu"), o->variant);
    else
        snprintf(what, sizeof what, "%s", _("Default values"));
    doc_add(d, B_PARA, str_printf("%s%s%s (%s, %s %s)", what, o->edited ? ", " : "",
                                  o->edited ? _("values edited") : "", p->id, _("section"),
                                  p->section));
    if (in->ro && in->ro->student && in->ro->student[0])
        doc_add(d, B_PARA, str_printf(_("Student: %s"), in->ro->student));
    char date[64];
    today(in->ro, date, sizeof date);
    doc_add(d, B_PARA, str_printf(_("Date: %s"), date));
    doc_add(d, B_PARA, str_printf(_("Made with trajlab %s"), PACKAGE_VERSION));
}

static void assignment(doc *d, const report_in *in)
{
    doc_add(d, B_HEAD, str_printf("%s", _("Assignment")));
    const tl_preset *t = in->o->task;
    doc_add(d, B_PARA, str_printf("%s", t && t->statement ? _(t->statement) : _(in->p->about)));
}

static void inputs(doc *d, const report_in *in)
{
    const tl_problem *p = in->p;
    size_t n = 0;
    for (size_t k = 0; k < p->nparams; k++)
        n += p->params[k].kind != TL_PK_INTERVAL_END;
    doc_add(d, B_HEAD, str_printf("%s", _("Input data")));
    blk *t = doc_table(d, NULL, 4, n);
    if (!t)
        return;
    cell_set(d, t, 0, 0, str_printf("%s", _("Parameter")));
    cell_set(d, t, 0, 1, str_printf("%s", _("Symbol")));
    cell_set(d, t, 0, 2, str_printf("%s", _("Value")));
    cell_set(d, t, 0, 3, str_printf("%s", _("Unit")));
    size_t r = 1;
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *def = &p->params[k];
        if (def->kind == TL_PK_INTERVAL_END)
            continue;
        char v[128];
        cell_set(d, t, r, 0, str_printf("%s", _(def->label)));
        cell_set(d, t, r, 1, str_printf("%s", def->symbol ? tl_app_symbol(def->symbol) : def->name));
        cell_set(d, t, r, 2, str_printf("%s", tl_app_value_text(p, in->shown, k, v, sizeof v)));
        cell_set(d, t, r, 3, str_printf("%s", def->unit[0] ? _(def->unit) : "—"));
        r++;
    }
    if (in->table && p->table_cols)
        doc_add(d, B_PARA, str_printf(_("Table input: %zu rows (%s)."), in->table->nrows,
                                      p->table_about ? _(p->table_about) : ""));
}

static void method(doc *d, const report_in *in)
{
    size_t nm;
    const tl_method_def *m = tl_problem_methods(in->p, &nm);
    const char *how = in->res->method ? _(in->res->method) : _(m[in->o->method].label);
    doc_add(d, B_HEAD, str_printf("%s", _("Method")));
    doc_add(d, B_PARA, str_printf("%s (%s)", how, m[in->o->method].id));
}

static char *item_value(const tl_summary_item *it)
{
    if (!it->set)
        return str_printf("%s", _("not computed"));
    if (it->kind == TL_VAL_BOOL)
        return str_printf("%s", it->value != 0.0 ? _("yes") : _("no"));
    if (it->kind == TL_VAL_TEXT)
        return str_printf("%s", it->text ? _(it->text) : "");
    return str_printf("%.6g", it->value / (it->scale != 0.0 ? it->scale : 1.0));
}

static void results(doc *d, const report_in *in)
{
    size_t n;
    const char *const *names = tl_problem_report_items(in->p, &n);
    const tl_result *res = in->res;
    const tl_summary_item *items[TL_MAX_PARAMS * 4];
    size_t k = 0, cap = sizeof items / sizeof items[0];
    if (names)
        for (size_t i = 0; i < n && k < cap; i++) {
            const tl_summary_item *it = tl_result_find(res, names[i]);
            if (it)
                items[k++] = it;
        }
    else
        for (size_t i = 0; i < res->nsummary && k < cap; i++)
            if (res->summary[i].set)
                items[k++] = &res->summary[i];
    doc_add(d, B_HEAD, str_printf("%s", _("Results")));
    blk *t = doc_table(d, NULL, 4, k);
    if (!t)
        return;
    cell_set(d, t, 0, 0, str_printf("%s", _("Quantity")));
    cell_set(d, t, 0, 1, str_printf("%s", _("Name")));
    cell_set(d, t, 0, 2, str_printf("%s", _("Value")));
    cell_set(d, t, 0, 3, str_printf("%s", _("Unit")));
    for (size_t i = 0; i < k; i++) {
        const tl_summary_item *it = items[i];
        int unit = it->kind == TL_VAL_NUMBER && it->unit && it->unit[0];
        cell_set(d, t, i + 1, 0, str_printf("%s", _(it->label)));
        cell_set(d, t, i + 1, 1, str_printf("%s", it->name));
        cell_set(d, t, i + 1, 2, item_value(it));
        cell_set(d, t, i + 1, 3, str_printf("%s", unit ? _(it->unit) : "—"));
    }
}

#define MAX_TABLE_ROWS 400
#define TABLE_COLS 8 /* columns of one part of the time-history table */

/* The rows of the time-history table: with a print interval dt and a
 * first column in seconds, the first row at or past each multiple of dt
 * from the start, and the last row (the end state); else every row. A
 * longer table is thinned to MAX_TABLE_ROWS evenly, keeping the last. */
static size_t pick_rows(const tl_series *s, double dt, size_t *rows)
{
    size_t n = 0;
    int timed = dt > 0 && s->ncols > 0 && strcmp(s->cols[0].unit, "s") == 0;
    double t0 = s->nrows ? tl_series_get(s, 0, 0) : 0, next = t0;
    for (size_t r = 0; r < s->nrows; r++) {
        double t = tl_series_get(s, r, 0);
        if (!timed || t >= next - 1e-9 * fabs(dt) || r + 1 == s->nrows) {
            if (n < s->nrows)
                rows[n++] = r;
            if (timed)
                while (next <= t + 1e-9 * fabs(dt))
                    next += dt;
        }
    }
    if (n > MAX_TABLE_ROWS) {
        size_t m = MAX_TABLE_ROWS;
        for (size_t i = 0; i < m; i++)
            rows[i] = rows[i * (n - 1) / (m - 1)];
        n = m;
    }
    return n;
}

static const char *series_label(const tl_problem *p, const tl_series *s)
{
    for (size_t k = 0; k < p->nseries; k++)
        if (strcmp(p->series[k].name, s->name) == 0)
            return p->series[k].label;
    return s->name;
}

static void history(doc *d, const report_in *in)
{
    const tl_series *s = in->res->nseries ? in->res->series[0] : NULL;
    if (!s || s->nrows == 0 || s->ncols == 0)
        return;
    size_t *rows = malloc(s->nrows * sizeof *rows);
    if (!rows) {
        d->failed = 1;
        return;
    }
    double dt = in->p->report_print;
    size_t n = pick_rows(s, dt, rows);
    doc_add(d, B_HEAD, str_printf("%s", _("Table of results")));
    /* an A4 page holds about eight columns: a wider table goes in parts,
       each with the first (time) column */
    size_t per = TABLE_COLS - 1, nparts = s->ncols > 1 ? (s->ncols - 2) / per + 1 : 1;
    for (size_t part = 0; part < nparts; part++) {
        size_t c0 = 1 + part * per, c1 = c0 + per < s->ncols ? c0 + per : s->ncols;
        const char *what = _(series_label(in->p, s));
        char *cap = dt > 0 ? str_printf(_("Table 1. %s, every %g s"), what, dt)
                           : str_printf(_("Table 1. %s"), what);
        if (cap && nparts > 1) {
            char *c2 = str_printf(_("%s (part %zu of %zu)"), cap, part + 1, nparts);
            free(cap);
            cap = c2;
        }
        blk *t = doc_table(d, cap, s->ncols > 1 ? 1 + c1 - c0 : 1, n);
        for (size_t k = 0; t && k < t->ncols; k++) {
            size_t c = k == 0 ? 0 : c0 + k - 1;
            const tl_column *col = &s->cols[c];
            cell_set(d, t, 0, k, col->unit[0] ? str_printf("%s, %s", _(col->label), _(col->unit))
                                              : str_printf("%s", _(col->label)));
            for (size_t i = 0; i < n; i++)
                cell_set(d, t, i + 1, k, str_printf("%.6g", tl_series_shown(s, rows[i], c)));
        }
    }
    free(rows);
}

static void figures(doc *d, const report_in *in, const tl_export_list *files)
{
    char caption[1024];
    tl_app_caption(in->p, in->o, in->shown, caption, sizeof caption);
    int num = 0;
    for (size_t f = 0; f < in->p->nfigures; f++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s-%s.png", in->dir, in->base, in->p->figures[f].id);
        int written = 0;
        for (size_t i = 0; i < files->count && !written; i++)
            written = strcmp(files->paths[i], path) == 0;
        if (!written)
            continue;
        if (num == 0)
            doc_add(d, B_HEAD, str_printf("%s", _("Figures")));
        blk *b = doc_add(d, B_FIGURE,
                         str_printf(_("Fig. %d. %s, %s"), ++num, _(in->p->figures[f].title),
                                    caption));
        if (b && !(b->path = str_printf("%s", path)))
            d->failed = 1;
    }
}

static void build_doc(doc *d, const report_in *in, const tl_export_list *files)
{
    title_block(d, in);
    assignment(d, in);
    inputs(d, in);
    method(d, in);
    results(d, in);
    history(d, in);
    figures(d, in, files);
    doc_add(d, B_HEAD, str_printf("%s", _("Conclusions")));
    doc_add(d, B_BLANK, NULL);
}

/* ---- Markdown ------------------------------------------------------------ */

/* A table cell: '|' escaped, line breaks as spaces. */
static void md_cell(FILE *f, const char *s)
{
    fputc(' ', f);
    for (; s && *s; s++)
        *s == '|' ? fputs("\\|", f) : fputc(*s == '\n' ? ' ' : *s, f);
    fputs(" |", f);
}

static void md_table(FILE *f, const blk *b)
{
    if (b->text)
        fprintf(f, "*%s*\n\n", b->text);
    for (size_t r = 0; r <= b->nrows; r++) {
        fputc('|', f);
        for (size_t c = 0; c < b->ncols; c++)
            md_cell(f, b->cells[r * b->ncols + c]);
        fputc('\n', f);
        if (r == 0) {
            fputc('|', f);
            for (size_t c = 0; c < b->ncols; c++)
                fputs(" --- |", f);
            fputc('\n', f);
        }
    }
    fputc('\n', f);
}

static void md_write(FILE *f, const doc *d)
{
    for (size_t i = 0; i < d->n; i++) {
        const blk *b = &d->b[i];
        switch (b->kind) {
        case B_TITLE: fprintf(f, "# %s\n\n", b->text); break;
        case B_HEAD: fprintf(f, "## %s\n\n", b->text); break;
        case B_PARA: fprintf(f, "%s\n\n", b->text); break;
        case B_TABLE: md_table(f, b); break;
        case B_FIGURE: {
            const char *name = strrchr(b->path, '/');
            name = name ? name + 1 : b->path;
            fprintf(f, "![%s](%s)\n\n*%s*\n\n", b->text, name, b->text);
            break;
        }
        case B_BLANK: fputs("\n\n\n", f); break;
        }
    }
}

/* ---- PDF ----------------------------------------------------------------- */

/* A4 in points, 20 mm margins. */
#define PAGE_W 595.276
#define PAGE_H 841.890
#define MARGIN 56.693
#define TEXT_W (PAGE_W - 2 * MARGIN)
#define BOTTOM (PAGE_H - MARGIN)

typedef struct pdf_ctx {
    cairo_t *cr;
    PangoContext *pc;
    double y;
    int page;
} pdf_ctx;

static PangoLayout *pdf_layout(pdf_ctx *x, const char *text, const char *font, double width,
                               PangoAlignment align)
{
    PangoLayout *l = pango_layout_new(x->pc);
    PangoFontDescription *fd = pango_font_description_from_string(font);
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
    if (width > 0)
        pango_layout_set_width(l, (int)(width * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_alignment(l, align);
    pango_layout_set_text(l, text ? text : "", -1);
    return l;
}

static double layout_h(PangoLayout *l)
{
    int w, h;
    pango_layout_get_size(l, &w, &h);
    return (double)h / PANGO_SCALE;
}

static double layout_w(PangoLayout *l)
{
    int w, h;
    pango_layout_get_size(l, &w, &h);
    return (double)w / PANGO_SCALE;
}

static void pdf_draw(pdf_ctx *x, PangoLayout *l, double px, double py)
{
    cairo_move_to(x->cr, px, py);
    pango_cairo_update_layout(x->cr, l);
    pango_cairo_show_layout(x->cr, l);
}

/* The page number at the foot, then a new page. */
static void pdf_page_end(pdf_ctx *x)
{
    char num[16];
    snprintf(num, sizeof num, "%d", x->page);
    PangoLayout *l = pdf_layout(x, num, "DejaVu Sans 8", TEXT_W, PANGO_ALIGN_CENTER);
    pdf_draw(x, l, MARGIN, BOTTOM + 14);
    g_object_unref(l);
    cairo_show_page(x->cr);
}

static void pdf_need(pdf_ctx *x, double h)
{
    if (x->y + h <= BOTTOM || x->y <= MARGIN + 1e-6)
        return;
    pdf_page_end(x);
    x->page++;
    x->y = MARGIN;
}

static void pdf_text(pdf_ctx *x, const char *text, const char *font, double before,
                     double after, double keep)
{
    PangoLayout *l = pdf_layout(x, text, font, TEXT_W, PANGO_ALIGN_LEFT);
    double h = layout_h(l);
    if (x->y > MARGIN)
        x->y += before;
    pdf_need(x, h + keep);
    pdf_draw(x, l, MARGIN, x->y);
    x->y += h + after;
    g_object_unref(l);
}

#define CELL_PAD 3.0

/* Column widths: each column's widest data cell; the room left goes to
 * the headers that want more (they wrap in what they get). Columns that
 * want more than the page has share it by their wants. */
static void table_widths(pdf_ctx *x, const blk *b, const char *font, double *w)
{
    double sum = 0, want[64], more = 0;
    for (size_t c = 0; c < b->ncols; c++) {
        w[c] = 0;
        for (size_t r = 1; r <= b->nrows; r++) {
            PangoLayout *l = pdf_layout(x, b->cells[r * b->ncols + c], font, -1,
                                        PANGO_ALIGN_LEFT);
            w[c] = fmax(w[c], layout_w(l));
            g_object_unref(l);
        }
        PangoLayout *l = pdf_layout(x, b->cells[c], font, -1, PANGO_ALIGN_LEFT);
        w[c] = fmax(w[c] + 1.0, 24.0) + 2 * CELL_PAD; /* 1 pt: no wrap by rounding */
        want[c] = fmax(0.0, layout_w(l) + 2 * CELL_PAD - w[c]);
        g_object_unref(l);
        sum += w[c];
        more += want[c];
    }
    if (sum > TEXT_W) {
        /* the narrow columns keep their width; the wide ones share the
           rest equally (and wrap) */
        int fixed[64] = {0};
        double avail = TEXT_W;
        size_t left = b->ncols;
        for (int changed = 1; changed && left > 0;) {
            changed = 0;
            for (size_t c = 0; c < b->ncols; c++)
                if (!fixed[c] && w[c] <= avail / (double)left) {
                    fixed[c] = changed = 1;
                    avail -= w[c];
                    left--;
                }
        }
        for (size_t c = 0; c < b->ncols; c++)
            if (!fixed[c])
                w[c] = avail / (double)left;
        return;
    }
    double k = more > TEXT_W - sum ? (TEXT_W - sum) / more : 1.0;
    for (size_t c = 0; c < b->ncols; c++)
        w[c] += k * want[c];
}

/* One row; the header row on a grey ground. Returns its height. */
static double table_row(pdf_ctx *x, const blk *b, size_t r, const double *w, const char *font,
                        int draw)
{
    double h = 0, px = MARGIN;
    PangoLayout *ls[64];
    size_t nc = b->ncols < 64 ? b->ncols : 64;
    for (size_t c = 0; c < nc; c++) {
        ls[c] = pdf_layout(x, b->cells[r * b->ncols + c], font, w[c] - 2 * CELL_PAD,
                           PANGO_ALIGN_LEFT);
        h = fmax(h, layout_h(ls[c]));
    }
    h += 2 * CELL_PAD;
    if (draw) {
        cairo_t *cr = x->cr;
        cairo_save(cr);
        double tw = 0;
        for (size_t c = 0; c < nc; c++)
            tw += w[c];
        if (r == 0) {
            cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
            cairo_rectangle(cr, MARGIN, x->y, tw, h);
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
        cairo_set_line_width(cr, 0.4);
        cairo_rectangle(cr, MARGIN, x->y, tw, h);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (size_t c = 0; c < nc; c++) {
            pdf_draw(x, ls[c], px + CELL_PAD, x->y + CELL_PAD);
            px += w[c];
        }
        cairo_restore(cr);
    }
    for (size_t c = 0; c < nc; c++)
        g_object_unref(ls[c]);
    return h;
}

static void pdf_table(pdf_ctx *x, const blk *b)
{
    const char *font = b->ncols > TABLE_COLS ? "DejaVu Sans 6.5" : "DejaVu Sans 8";
    double w[64];
    if (b->ncols == 0 || b->ncols > 64)
        return;
    table_widths(x, b, font, w);
    double hh = table_row(x, b, 0, w, font, 0);
    double r1 = b->nrows ? table_row(x, b, 1, w, font, 0) : 0;
    if (b->text)
        pdf_text(x, b->text, "DejaVu Sans Italic 9", 6, 3, hh + r1);
    else
        pdf_need(x, hh + r1);
    table_row(x, b, 0, w, font, 1);
    x->y += hh;
    for (size_t r = 1; r <= b->nrows; r++) {
        double h = table_row(x, b, r, w, font, 0);
        if (x->y + h > BOTTOM) { /* the table goes on under its header */
            pdf_page_end(x);
            x->page++;
            x->y = MARGIN;
            table_row(x, b, 0, w, font, 1);
            x->y += hh;
        }
        table_row(x, b, r, w, font, 1);
        x->y += h;
    }
    x->y += 8;
}

static tl_status pdf_figure(pdf_ctx *x, const blk *b, tl_error *err)
{
    cairo_surface_t *img = cairo_image_surface_create_from_png(b->path);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return tl_error_set(err, TL_EINFEASIBLE, "%s: cannot read the figure", b->path);
    }
    double iw = cairo_image_surface_get_width(img), ih = cairo_image_surface_get_height(img);
    double s = TEXT_W / iw;
    if (ih * s > 0.6 * (BOTTOM - MARGIN))
        s = 0.6 * (BOTTOM - MARGIN) / ih;
    PangoLayout *l = pdf_layout(x, b->text, "DejaVu Sans 9", TEXT_W, PANGO_ALIGN_CENTER);
    double ch = layout_h(l);
    x->y += 6;
    pdf_need(x, ih * s + 4 + ch);
    cairo_save(x->cr);
    cairo_translate(x->cr, MARGIN + (TEXT_W - iw * s) / 2, x->y);
    cairo_scale(x->cr, s, s);
    cairo_set_source_surface(x->cr, img, 0, 0);
    cairo_paint(x->cr);
    cairo_restore(x->cr);
    cairo_surface_destroy(img);
    x->y += ih * s + 4;
    pdf_draw(x, l, MARGIN, x->y);
    x->y += ch + 8;
    g_object_unref(l);
    return TL_OK;
}

/* Ruled lines for the student's conclusions, to the end of the page. */
static void pdf_lines(pdf_ctx *x)
{
    cairo_save(x->cr);
    cairo_set_source_rgb(x->cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(x->cr, 0.4);
    for (int i = 0; i < 8 && x->y + 22 <= BOTTOM; i++) {
        x->y += 22;
        cairo_move_to(x->cr, MARGIN, x->y);
        cairo_line_to(x->cr, MARGIN + TEXT_W, x->y);
    }
    cairo_stroke(x->cr);
    cairo_restore(x->cr);
}

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS
                                                : CAIRO_STATUS_WRITE_ERROR;
}

static tl_status pdf_blocks(pdf_ctx *x, const doc *d, tl_error *err)
{
    for (size_t i = 0; i < d->n; i++) {
        const blk *b = &d->b[i];
        switch (b->kind) {
        case B_TITLE: pdf_text(x, b->text, "DejaVu Sans Bold 15", 0, 8, 0); break;
        case B_HEAD: pdf_text(x, b->text, "DejaVu Sans Bold 12", 10, 5, 40); break;
        case B_PARA: pdf_text(x, b->text, "DejaVu Sans 10", 0, 4, 0); break;
        case B_TABLE: pdf_table(x, b); break;
        case B_FIGURE:
            if (pdf_figure(x, b, err) != TL_OK)
                return TL_EINFEASIBLE;
            break;
        case B_BLANK: pdf_lines(x); break;
        }
    }
    return TL_OK;
}

static tl_status pdf_write(FILE *f, const doc *d, const char *title, tl_error *err)
{
    cairo_surface_t *s = cairo_pdf_surface_create_for_stream(write_stream, f, PAGE_W, PAGE_H);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, title);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, PACKAGE_STRING);
    cairo_t *cr = cairo_create(s);
    PangoFontMap *fm = pango_cairo_font_map_new();
    PangoContext *pc = pango_font_map_create_context(fm);
    pango_cairo_update_context(cr, pc);
    pdf_ctx x = {cr, pc, MARGIN, 1};
    tl_status st = pdf_blocks(&x, d, err);
    if (st == TL_OK)
        pdf_page_end(&x);
    g_object_unref(pc);
    g_object_unref(fm);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (st == TL_OK && cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
        st = tl_error_set(err, TL_EINFEASIBLE, "PDF: %s",
                          cairo_status_to_string(cairo_surface_status(s)));
    cairo_surface_destroy(s);
    return st;
}

/* ---- the report files ---------------------------------------------------- */

static tl_status write_file(const char *path, const doc *d, int pdf, tl_error *err)
{
    tl_atomic a;
    if (tl_atomic_open(&a, path) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    tl_status st = TL_OK;
    if (pdf)
        st = pdf_write(a.fp, d, d->n ? d->b[0].text : "", err);
    else
        md_write(a.fp, d);
    if (st != TL_OK) {
        tl_atomic_abort(&a);
        return st;
    }
    if (tl_atomic_commit(&a) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    return TL_OK;
}

tl_status tl_app_report(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const tl_report_opts *ro,
                        const char *dir, tl_export_list *out, tl_error *err)
{
    tl_export_opts eo = {.caption = 1, .csv_ru = ro && ro->csv_ru};
    tl_status st = tl_app_export_with(p, res, o, shown, table, dir, "png", &eo, out, err);
    if (st != TL_OK)
        return st;
    char base[128];
    tl_app_basename(p, o, base, sizeof base);
    report_in in = {p, res, o, shown, table, ro, dir, base};
    doc d = {0};
    build_doc(&d, &in, out);
    if (d.failed) {
        doc_free(&d);
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", p->id);
    }
    static const char *const exts[] = {"md", "pdf"};
    for (int k = 0; k < 2 && st == TL_OK; k++) {
        if (out->count == TL_EXPORT_MAX) {
            st = tl_error_set(err, TL_EINFEASIBLE, "%s: more files than an export holds", p->id);
            break;
        }
        char *path = out->paths[out->count];
        snprintf(path, sizeof out->paths[0], "%s/%s-report.%s", dir, base, exts[k]);
        if ((st = write_file(path, &d, k == 1, err)) == TL_OK)
            out->count++;
    }
    doc_free(&d);
    return st;
}
