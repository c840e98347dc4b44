/* trajlab render: a figure def applied to a result -> data in shown units.
 *
 * All validation of a figure request happens here, before any file is
 * opened: unknown series, columns and summary values, empty series and
 * curves without a finite point are TL_EINVAL with a message naming them.
 */
#include "render/render_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RD_PI 3.14159265358979323846
#define RD_CONIC_N 721

void tl_render_color(int i, double rgb[3])
{
    /* distinct, print-safe colours (no greys: those are grid and text) */
    static const unsigned char pal[RD_NPAL][3] = {
        {31, 119, 180}, {214, 39, 40},  {44, 160, 44},
        {255, 127, 14}, {148, 103, 189}, {140, 86, 75},
        {227, 119, 194}, {23, 190, 207}, {188, 189, 34},
    };
    if (i >= 0 && i < RD_NPAL) {
        for (int j = 0; j < 3; j++)
            rgb[j] = pal[i][j] / 255.0;
        return;
    }
    /* beyond the palette (15 revolutions of a ground track): hues a golden
     * angle apart never repeat, and three value/saturation levels keep
     * neighbours apart (no two of the first 15 colours are closer than 55
     * of 255 in RGB) */
    static const double sv[3][2] = {{0.85, 0.55}, {0.65, 0.80}, {0.90, 0.40}};
    unsigned j = i < 0 ? 0u - (unsigned)i : (unsigned)(i - RD_NPAL);
    double h = fmod(j * 137.508 + 15.0, 360.0) / 60.0, s = sv[j % 3][0], v = sv[j % 3][1];
    int sector = (int)floor(h);
    double fr = h - sector, p = v * (1 - s), q = v * (1 - s * fr), t = v * (1 - s * (1 - fr));
    double c[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    for (int k = 0; k < 3; k++)
        rgb[k] = c[sector % 6][k];
}

void rd_fig_free(rd_fig *f)
{
    for (size_t i = 0; i < f->ncurves; i++) {
        free(f->c[i].x);
        free(f->c[i].y);
        free(f->c[i].z);
        free(f->c[i].color);
    }
    f->ncurves = 0;
}

/* After a truncating snprintf: drop a UTF-8 character cut in half, so
 * that cairo gets valid UTF-8 (it refuses anything else). */
static void utf8_trim(char *s)
{
    size_t n = strlen(s), i = n;
    while (i > 0 && ((unsigned char)s[i - 1] & 0xC0) == 0x80)
        i--;
    if (i == 0)
        return;
    unsigned char lead = (unsigned char)s[i - 1];
    size_t want = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    if (n - (i - 1) < want)
        s[i - 1] = '\0';
}

/* A word from the figure def or the result, through the translate hook. */
static const char *tr(const rd_fig *f, const char *s)
{
    if (!s || !s[0] || !f->translate)
        return s;
    const char *t = f->translate(s);
    return t ? t : s;
}

/* A legend or mark text of the figure def, in its own message context
 * (TL_LEGEND_CONTEXT, figure.h): untranslated, it stays as written. */
static const char *tr_legend(const rd_fig *f, const char *s)
{
    char key[RD_TEXT + sizeof TL_LEGEND_CONTEXT + 1];
    if (!s || !s[0] || !f->translate)
        return s;
    int n = snprintf(key, sizeof key, "%s\004%s", TL_LEGEND_CONTEXT, s);
    if (n < 0 || (size_t)n >= sizeof key)
        return s;
    const char *t = f->translate(key);
    return t && t != key && strcmp(t, key) != 0 ? t : s;
}

static void copy_text(char *dst, const char *src)
{
    snprintf(dst, RD_TEXT, "%s", src ? src : "");
    utf8_trim(dst);
}

static void with_unit(char *dst, const char *label, const char *unit)
{
    if (!label)
        label = "";
    if (unit && unit[0] && label[0])
        snprintf(dst, RD_TEXT, "%s, %s", label, unit);
    else
        snprintf(dst, RD_TEXT, "%s", label);
    utf8_trim(dst);
}

static int is_map(const rd_fig *f)
{
    return f->kind == TL_FIG_MAP;
}

/* A value for display: shown units, or degrees in [-180, 180) on maps. */
static double map_lon(double deg)
{
    if (deg >= -180.0 && deg < 180.0)
        return deg;
    double w = fmod(deg + 180.0, 360.0);
    if (w < 0)
        w += 360.0;
    return w - 180.0;
}

/* The declared number output called name, set by the run or not (a mark
 * of an output the run did not compute is simply not drawn). */
static const tl_summary_item *find_number(const tl_result *res,
                                          const char *name, const char *what,
                                          tl_error *err)
{
    const tl_summary_item *it = tl_result_find(res, name);
    if (!it)
        tl_error_set(err, TL_EINVAL,
                     "figure: %s names the summary value '%s', which the "
                     "result does not have", what, name);
    else if (it->kind != TL_VAL_NUMBER)
        tl_error_set(err, TL_EINVAL,
                     "figure: %s names the summary value '%s', which is not "
                     "a number", what, name);
    else
        return it;
    return NULL;
}

/* A number output that the figure cannot do without (a conic, the
 * threshold, the body disc): a run that did not compute it says so. */
static const tl_summary_item *need_summary(const tl_result *res,
                                           const char *name, const char *what,
                                           tl_error *err)
{
    const tl_summary_item *it = find_number(res, name, what, err);
    if (it && !it->set) {
        tl_error_set(err, TL_EINVAL,
                     "figure: %s needs the summary value '%s', which this run "
                     "did not compute", what, name);
        return NULL;
    }
    return it;
}

/* The SI scale and unit of lengths for conics, marks and the body disc:
 * the first series curve's x column, else the first conic's p. */
typedef struct rd_units {
    double xs, ys, y2s;
    const char *xunit, *yunit, *y2unit;
    const char *xlab, *ylab, *y2lab;
    double cs;         /* the first conic's p: scale and unit */
    const char *cunit;
} rd_units;

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The grid spacing: the smallest positive difference of the values. */
static double cell_size(const double *v, size_t n)
{
    double *s = malloc(n * sizeof *s);
    if (!s)
        return 0.0;
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i]))
            s[m++] = v[i];
    qsort(s, m, sizeof *s, cmp_dbl);
    double best = INFINITY;
    for (size_t i = 1; i < m; i++) {
        double d = s[i] - s[i - 1];
        if (d > 1e-12 * (fabs(s[i]) + 1.0) && d < best)
            best = d;
    }
    free(s);
    return isfinite(best) ? best : 1.0;
}

/* Many groups (15 revolutions of a ground track) would fill a quarter of
 * the figure with legend rows: more than RD_LEG_GROUPS become one entry,
 * "revolution 1-15", whose sample shows the run of their colours. */
static void compact_groups(rd_fig *f, const rd_curve *c, const tl_series *s, size_t cg,
                           size_t leg0)
{
    double first = NAN, last = NAN, prev = NAN;
    int ng = 0;
    for (size_t r = 0; r < c->n; r++) {
        double g = tl_series_shown(s, r, cg);
        if (r == 0 || !(g == prev || (isnan(g) && isnan(prev)))) {
            if (ng++ == 0)
                first = g;
            last = g;
        }
        prev = g;
    }
    if (ng <= RD_LEG_GROUPS || leg0 >= RD_MAX_LEG)
        return;
    rd_legend_entry *e = &f->leg[leg0];
    snprintf(e->text, RD_TEXT, "%s %g\xe2\x80\x93%g",
             tr(f, s->cols[cg].label ? s->cols[cg].label : s->cols[cg].name), first, last);
    utf8_trim(e->text);
    e->color = c->base_color;
    e->ncolors = ng;
    e->style = TL_CURVE_LINE;
    f->nleg = leg0 + 1;
}

/* Curve k of the def, from res, into c (f->c[k], or an overlay's copy). */
static tl_status series_curve(rd_fig *f, size_t k, rd_curve *c, const tl_result *res,
                              rd_units *un, tl_error *err)
{
    const tl_fig_curve *d = &f->def->curves[k];
    if (!d->series || !d->x || !d->y)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': curve %zu names no series, x or y "
                            "column (nor a conic)",
                            f->def->id ? f->def->id : "", k + 1);
    const tl_series *s = tl_result_series(res, d->series);
    if (!s)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': the result has no series '%s'",
                            f->def->id ? f->def->id : "", d->series);
    int cx = tl_series_col(s, d->x), cy = tl_series_col(s, d->y);
    int cz = d->z ? tl_series_col(s, d->z) : -1;
    const char *bad = cx < 0 ? d->x : cy < 0 ? d->y : (d->z && cz < 0) ? d->z : NULL;
    if (bad)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': series '%s' has no column '%s'",
                            f->def->id ? f->def->id : "", d->series, bad);
    int cg = -1;
    /* with an overlay a colour names a run, not a group */
    if (f->def->group_by && !d->z && !f->has_overlay) {
        cg = tl_series_col(s, f->def->group_by);
        if (cg < 0)
            return tl_error_set(err, TL_EINVAL,
                                "figure '%s': series '%s' has no column '%s' "
                                "to group by",
                                f->def->id ? f->def->id : "", d->series,
                                f->def->group_by);
    }
    if (s->nrows == 0)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': series '%s' is empty (no rows)",
                            f->def->id ? f->def->id : "", d->series);
    size_t n = s->nrows;
    c->n = n;
    c->x = malloc(n * sizeof *c->x);
    c->y = malloc(n * sizeof *c->y);
    if (d->z)
        c->z = malloc(n * sizeof *c->z);
    if (cg >= 0)
        c->color = malloc(n * sizeof *c->color);
    if (!c->x || !c->y || (d->z && !c->z) || (cg >= 0 && !c->color))
        return tl_error_set(err, TL_ENOMEM, "figure: out of memory");
    size_t finite = 0;
    for (size_t r = 0; r < n; r++) {
        double x, y;
        if (is_map(f)) {
            x = tl_series_get(s, r, (size_t)cx) * (180.0 / RD_PI);
            y = tl_series_get(s, r, (size_t)cy) * (180.0 / RD_PI);
            x = isfinite(x) ? map_lon(x) : x;
        } else {
            x = tl_series_shown(s, r, (size_t)cx);
            y = tl_series_shown(s, r, (size_t)cy);
        }
        c->x[r] = x;
        c->y[r] = y;
        int ok = isfinite(x) && isfinite(y);
        if (c->z) {
            c->z[r] = tl_series_shown(s, r, (size_t)cz);
            ok = ok && isfinite(c->z[r]);
        }
        finite += ok;
    }
    if (finite == 0)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': curve %zu (series '%s', %s against "
                            "%s) has no finite points (all NaN)",
                            f->def->id ? f->def->id : "", k + 1, d->series,
                            d->y, d->x);
    if (c->z) {
        c->heat = 1;
        c->cell_w = cell_size(c->x, n);
        c->cell_h = cell_size(c->y, n);
        if (!f->has_heat) {
            with_unit(f->zlabel, tr(f, s->cols[cz].label),
                      tr(f, s->cols[cz].unit));
            f->has_heat = 1;
        }
    }
    /* groups: a new colour at every change of the group column */
    size_t leg0 = f->nleg;
    c->leg = cg >= 0 && leg0 < RD_MAX_LEG ? (int)leg0 : -1;
    if (cg >= 0) {
        double prev = NAN;
        int gi = c->base_color - 1;
        for (size_t r = 0; r < n; r++) {
            double g = tl_series_shown(s, r, (size_t)cg);
            if (r == 0 || !(g == prev || (isnan(g) && isnan(prev)))) {
                gi++;
                if (f->nleg < RD_MAX_LEG) {
                    rd_legend_entry *e = &f->leg[f->nleg++];
                    snprintf(e->text, RD_TEXT, "%s %g",
                             tr(f, s->cols[cg].label ? s->cols[cg].label
                                                     : s->cols[cg].name),
                             g);
                    utf8_trim(e->text);
                    e->color = gi;
                    e->style = TL_CURVE_LINE;
                }
            }
            prev = g;
            c->color[r] = gi;
        }
        compact_groups(f, c, s, (size_t)cg, leg0);
    }
    if (!un->xunit) {
        un->xs = s->cols[cx].scale != 0 ? s->cols[cx].scale : 1.0;
        un->xunit = s->cols[cx].unit;
        un->xlab = s->cols[cx].label;
    }
    if (c->right && !un->y2unit) {
        un->y2s = s->cols[cy].scale != 0 ? s->cols[cy].scale : 1.0;
        un->y2unit = s->cols[cy].unit;
        un->y2lab = s->cols[cy].label;
    } else if (!c->right && !un->yunit) {
        un->ys = s->cols[cy].scale != 0 ? s->cols[cy].scale : 1.0;
        un->yunit = s->cols[cy].unit;
        un->ylab = s->cols[cy].label;
    }
    if (!c->heat && cg < 0 && f->nleg < RD_MAX_LEG) {
        c->leg = (int)f->nleg;
        rd_legend_entry *e = &f->leg[f->nleg++];
        copy_text(e->text, d->label ? tr_legend(f, d->label) : tr(f, s->cols[cy].label));
        e->color = c->base_color;
        e->style = c->style;
    }
    return TL_OK;
}

static tl_status conic_curve(rd_fig *f, size_t k, rd_curve *c, const tl_result *res,
                             rd_units *un, tl_error *err)
{
    const tl_fig_curve *d = &f->def->curves[k];
    char what[64];
    snprintf(what, sizeof what, "conic %zu", k + 1);
    const tl_summary_item *ip = need_summary(res, d->conic_p, what, err);
    if (!ip)
        return err ? err->code : TL_EINVAL;
    const tl_summary_item *ie = d->conic_e ? need_summary(res, d->conic_e, what, err) : NULL;
    if (!ie)
        return d->conic_e ? (err ? err->code : TL_EINVAL)
                          : tl_error_set(err, TL_EINVAL,
                                         "figure: %s has no eccentricity "
                                         "(conic_e)", what);
    double p = ip->value, e = ie->value, w = 0.0;
    if (d->conic_omega) {
        const tl_summary_item *iw = need_summary(res, d->conic_omega, what, err);
        if (!iw)
            return err ? err->code : TL_EINVAL;
        w = iw->value;
    }
    if (!(p > 0) || !isfinite(p) || !(e >= 0) || !isfinite(e) || !isfinite(w))
        return tl_error_set(err, TL_EINVAL,
                            "figure: %s has p = %g m, e = %g, omega = %g rad; "
                            "needs p > 0, e >= 0, all finite", what, p, e, w);
    double nu0, nu1;
    if (d->conic_nu_from || d->conic_nu_to) {
        if (!d->conic_nu_from || !d->conic_nu_to)
            return tl_error_set(err, TL_EINVAL,
                                "figure: %s needs both conic_nu_from and "
                                "conic_nu_to for an arc", what);
        const tl_summary_item *a = need_summary(res, d->conic_nu_from, what, err);
        const tl_summary_item *b = a ? need_summary(res, d->conic_nu_to, what, err) : NULL;
        if (!b)
            return err ? err->code : TL_EINVAL;
        nu0 = a->value;
        nu1 = b->value;
        if (!isfinite(nu0) || !isfinite(nu1))
            return tl_error_set(err, TL_EINVAL,
                                "figure: %s has a non-finite arc", what);
        if (nu1 < nu0)
            nu1 += 2 * RD_PI * ceil((nu0 - nu1) / (2 * RD_PI));
    } else if (e < 1.0) {
        nu0 = 0.0;
        nu1 = 2 * RD_PI;
    } else {
        /* open conic: the part with r <= 5 p */
        nu1 = acos(-0.8 / e);
        nu0 = -nu1;
    }
    if (!un->cunit) {
        un->cs = ip->scale != 0 ? ip->scale : 1.0;
        un->cunit = ip->unit ? ip->unit : "";
    }
    c->conic = 1;
    c->n = RD_CONIC_N;
    c->x = malloc(c->n * sizeof *c->x);
    c->y = malloc(c->n * sizeof *c->y);
    if (!c->x || !c->y)
        return tl_error_set(err, TL_ENOMEM, "figure: out of memory");
    for (size_t i = 0; i < c->n; i++) {
        double nu = nu0 + (nu1 - nu0) * (double)i / (double)(c->n - 1);
        double den = 1.0 + e * cos(nu);
        double r = den > 1e-9 ? p / den : NAN;
        c->x[i] = r * cos(w + nu);
        c->y[i] = r * sin(w + nu);
    }
    if (f->nleg < RD_MAX_LEG) {
        c->leg = (int)f->nleg;
        rd_legend_entry *le = &f->leg[f->nleg++];
        if (d->label)
            copy_text(le->text, tr_legend(f, d->label));
        else
            snprintf(le->text, RD_TEXT, "%s %zu", f->ru ? "орбита" : "orbit", k + 1);
        le->color = c->base_color;
        le->style = c->style;
    }
    return TL_OK;
}

/* Conic lengths are SI until the units are known: scale them here. */
static void scale_conics(rd_fig *f, const rd_units *un)
{
    for (size_t k = 0; k < f->ncurves; k++) {
        rd_curve *c = &f->c[k];
        if (!c->conic)
            continue;
        for (size_t i = 0; i < c->n; i++) {
            c->x[i] /= un->xs;
            c->y[i] /= un->ys;
        }
    }
}

static void grow(double *lo, double *hi, double v)
{
    if (!isfinite(v))
        return;
    if (v < *lo)
        *lo = v;
    if (v > *hi)
        *hi = v;
}

static int whole(double v)
{
    return !isfinite(v) || (fabs(v) < 1e15 && v == floor(v));
}

static void data_ranges(rd_fig *f)
{
    f->y_int = f->y2_int = 1;
    f->xmin = f->ymin = f->y2min = f->zmin = INFINITY;
    f->xmax = f->ymax = f->y2max = f->zmax = -INFINITY;
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        for (size_t i = 0; i < c->n; i++) {
            if (!isfinite(c->x[i]) || !isfinite(c->y[i]))
                continue;
            if (c->heat) {
                if (!isfinite(c->z[i]))
                    continue;
                grow(&f->zmin, &f->zmax, c->z[i]);
                grow(&f->xmin, &f->xmax, c->x[i] - c->cell_w / 2);
                grow(&f->xmin, &f->xmax, c->x[i] + c->cell_w / 2);
                grow(&f->ymin, &f->ymax, c->y[i] - c->cell_h / 2);
                grow(&f->ymin, &f->ymax, c->y[i] + c->cell_h / 2);
                continue;
            }
            grow(&f->xmin, &f->xmax, c->x[i]);
            if (c->right) {
                grow(&f->y2min, &f->y2max, c->y[i]);
                f->y2_int &= whole(c->y[i]);
            } else {
                grow(&f->ymin, &f->ymax, c->y[i]);
                f->y_int &= whole(c->y[i]);
            }
        }
    }
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        if (m->kind == RD_MARK_VLINE) {
            grow(&f->xmin, &f->xmax, m->x);
        } else if (m->kind == RD_MARK_POINT || m->kind == RD_MARK_ARROW) {
            grow(&f->xmin, &f->xmax, m->x);
            grow(&f->ymin, &f->ymax, m->y);
            if (m->kind == RD_MARK_ARROW) {
                grow(&f->xmin, &f->xmax, m->x2);
                grow(&f->ymin, &f->ymax, m->y2);
            }
        }
    }
    if (f->has_thr) {
        grow(&f->ymin, &f->ymax, f->thr);
        f->y_int &= whole(f->thr);
    }
    for (size_t i = 0; i < f->nmarks; i++)
        if (f->m[i].kind != RD_MARK_VLINE)
            f->y_int &= whole(f->m[i].y) && whole(f->m[i].y2);
    if (f->has_body || f->has_heat)
        f->y_int = 0;
    if (f->has_body) {
        grow(&f->xmin, &f->xmax, -f->body_r);
        grow(&f->xmin, &f->xmax, f->body_r);
        grow(&f->ymin, &f->ymax, -f->body_r);
        grow(&f->ymin, &f->ymax, f->body_r);
    }
    if (f->has_heat && f->zmin >= 0 && f->zmax <= 1) {
        f->zmin = 0;
        f->zmax = 1;
    }
    if (is_map(f)) {
        f->xmin = -180;
        f->xmax = 180;
        f->ymin = -90;
        f->ymax = 90;
    }
    /* bars: every category's group, and bars stand on y = 0 */
    if (f->kind == TL_FIG_BARS && f->kmin <= f->kmax && isfinite(f->ymin)) {
        f->xmin = f->kmin - 0.5;
        f->xmax = f->kmax + 0.5;
        f->ymin = fmin(f->ymin, 0.0);
        f->ymax = fmax(f->ymax, 0.0);
    }
}

/* A start mark at row r of c; (x2, y2) is a later point, so that the
 * label can be put beside the curve's way, not on it. */
static void start_mark(rd_mark *m, const rd_curve *c, size_t r)
{
    m->kind = RD_MARK_START;
    m->x = m->x2 = c->x[r];
    m->y = m->y2 = c->y[r];
    m->right = c->right;
    m->color = c->color ? c->color[r] : c->base_color;
    for (size_t k = r + 1; k < c->n && k <= r + 5; k++)
        if (isfinite(c->x[k]) && isfinite(c->y[k])) {
            m->x2 = c->x[k];
            m->y2 = c->y[k];
        }
}

/* Whether the y, x2 and y2 outputs a mark names were all computed. */
static int mark_outputs_set(const tl_result *res, const tl_fig_mark *dm)
{
    const char *names[3] = {dm->y, dm->x2, dm->y2};
    for (size_t i = 0; i < 3; i++) {
        const tl_summary_item *it = names[i] ? tl_result_find(res, names[i]) : NULL;
        if (it && !it->set)
            return 0;
    }
    return 1;
}

static tl_status resolve_marks(rd_fig *f, const tl_result *res,
                               const rd_units *un, tl_error *err)
{
    const tl_figure_def *d = f->def;
    int have_start = 0;
    size_t nm = d->nmarks < TL_FIG_MAX_MARKS ? d->nmarks : TL_FIG_MAX_MARKS;
    for (size_t i = 0; i < nm; i++) {
        const tl_fig_mark *dm = &d->marks[i];
        rd_mark *m = &f->m[f->nmarks];
        memset(m, 0, sizeof *m);
        m->color = -1;
        char what[32];
        snprintf(what, sizeof what, "mark %zu", i + 1);
        if (!dm->summary) {
            if (dm->curve >= f->ncurves || f->c[dm->curve].heat)
                return tl_error_set(err, TL_EINVAL,
                                    "figure: %s is the start of curve %zu, "
                                    "which the figure does not have",
                                    what, dm->curve + 1);
            const rd_curve *c = &f->c[dm->curve];
            size_t r = 0;
            while (r < c->n && !(isfinite(c->x[r]) && isfinite(c->y[r])))
                r++;
            start_mark(m, c, r);
            copy_text(m->label, dm->label ? tr_legend(f, dm->label) : f->ru ? "старт" : "start");
            have_start = 1;
            f->nmarks++;
            continue;
        }
        const tl_summary_item *ix = find_number(res, dm->summary, what, err);
        if (!ix)
            return err ? err->code : TL_EINVAL;
        double sx = is_map(f) ? 180.0 / RD_PI : 1.0 / un->xs;
        double sy = is_map(f) ? 180.0 / RD_PI : 1.0 / un->ys;
        m->x = ix->value * sx;
        copy_text(m->label, dm->label ? tr_legend(f, dm->label) : tr(f, ix->label));
        if (!dm->y) {
            m->kind = RD_MARK_VLINE;
        } else {
            const tl_summary_item *iy = find_number(res, dm->y, what, err);
            if (!iy)
                return err ? err->code : TL_EINVAL;
            m->y = iy->value * sy;
            m->kind = RD_MARK_POINT;
            if (dm->x2 || dm->y2) {
                const tl_summary_item *a = dm->x2 ? find_number(res, dm->x2, what, err) : NULL;
                const tl_summary_item *b = a && dm->y2 ? find_number(res, dm->y2, what, err) : NULL;
                if (!a || !b)
                    return (dm->x2 && dm->y2) ? (err ? err->code : TL_EINVAL)
                                              : tl_error_set(err, TL_EINVAL,
                                                             "figure: %s needs both x2 and y2 for an arrow",
                                                             what);
                m->x2 = a->value * sx;
                m->y2 = b->value * sy;
                m->kind = RD_MARK_ARROW;
            }
        }
        /* an event that did not happen (NaN), or an output this run did
         * not compute, is not drawn */
        int computed = ix->set && (!dm->y || mark_outputs_set(res, dm));
        if (computed && isfinite(m->x) && (m->kind == RD_MARK_VLINE || isfinite(m->y)) &&
            (m->kind != RD_MARK_ARROW || (isfinite(m->x2) && isfinite(m->y2))))
            f->nmarks++;
    }
    /* maps always mark where the track starts (an overlay's track too);
     * phase planes every start */
    int have_ov_start = 0;
    for (size_t k = 0; k < f->ncurves && f->nmarks < RD_MAX_MARKS; k++) {
        const rd_curve *c = &f->c[k];
        if (c->heat || c->style == TL_CURVE_DASHED)
            continue;
        int *had = c->overlay ? &have_ov_start : &have_start;
        if (!((is_map(f) && !*had) || f->kind == TL_FIG_PHASE))
            continue;
        if (c->overlay)
            have_ov_start = 1;
        size_t r = 0;
        while (r < c->n && !(isfinite(c->x[r]) && isfinite(c->y[r])))
            r++;
        rd_mark *m = &f->m[f->nmarks++];
        memset(m, 0, sizeof *m);
        start_mark(m, c, r);
        if (is_map(f))
            copy_text(m->label, f->ru ? "старт" : "start");
        have_start = 1;
    }
    return TL_OK;
}

static tl_status resolve_extras(rd_fig *f, const tl_result *res,
                                const rd_units *un, tl_error *err)
{
    const tl_figure_def *d = f->def;
    if (d->threshold) {
        const tl_summary_item *it = need_summary(res, d->threshold, "the threshold", err);
        if (!it)
            return err ? err->code : TL_EINVAL;
        if (!isfinite(it->value))
            return tl_error_set(err, TL_EINVAL,
                                "figure: the threshold '%s' is not finite",
                                d->threshold);
        f->has_thr = 1;
        f->thr = it->value / un->ys;
        double sc = it->scale != 0 ? it->scale : 1.0;
        if (it->unit && it->unit[0])
            snprintf(f->thr_label, RD_TEXT, "%s = %g %s",
                     tr(f, it->label ? it->label : it->name), it->value / sc,
                     tr(f, it->unit));
        else
            snprintf(f->thr_label, RD_TEXT, "%s = %g",
                     tr(f, it->label ? it->label : it->name), it->value / sc);
        utf8_trim(f->thr_label);
    }
    if (d->body_radius) {
        const tl_summary_item *it = need_summary(res, d->body_radius, "the body radius", err);
        if (!it)
            return err ? err->code : TL_EINVAL;
        if (!(it->value > 0) || !isfinite(it->value))
            return tl_error_set(err, TL_EINVAL,
                                "figure: the body radius '%s' = %g m; needs > 0",
                                d->body_radius, it->value);
        f->has_body = 1;
        f->body_r = it->value / un->xs;
        copy_text(f->body_label, tr(f, d->body_label));
    }
    return TL_OK;
}

/* The x label a run chose (xlabel_output), or NULL when it set none. */
static const char *run_xlabel(const tl_figure_def *d, const tl_result *res)
{
    const tl_summary_item *it = d->xlabel_output ? tl_result_find(res, d->xlabel_output) : NULL;
    return it && it->set && it->kind == TL_VAL_TEXT && it->text && it->text[0] ? it->text
                                                                                : NULL;
}

static void axis_labels(rd_fig *f, const rd_units *un, const tl_result *res)
{
    const tl_figure_def *d = f->def;
    const char *xl = run_xlabel(d, res);
    with_unit(f->xlabel, tr(f, xl ? xl : d->xlabel ? d->xlabel : un->xlab),
              tr(f, un->xunit));
    with_unit(f->ylabel, tr(f, d->ylabel ? d->ylabel : un->ylab),
              tr(f, un->yunit));
    if (f->has_right)
        with_unit(f->y2label, tr(f, d->y2label ? d->y2label : un->y2lab),
                  tr(f, un->y2unit));
    if (is_map(f) && !d->xlabel && !un->xlab)
        copy_text(f->xlabel, f->ru ? "долгота, град" : "longitude, deg");
    copy_text(f->title, tr(f, d->title));
}

/* The caption says what the figure shows ("variant 7, e = 0.3"): it
 * follows the title, or is the title when the figure has none. */
static void add_caption(rd_fig *f, const tl_render_opts *o)
{
    if (!o || !o->caption || !o->caption[0])
        return;
    size_t n = strlen(f->title);
    snprintf(f->title + n, sizeof f->title - n, "%s%s", n ? ", " : "", o->caption);
    n = strlen(f->title);
    while (n > 0 && ((unsigned char)f->title[n - 1] & 0xC0) == 0x80)
        n--; /* a cut character is dropped whole */
    if (n > 0 && (unsigned char)f->title[n - 1] >= 0xC0) {
        unsigned char lead = (unsigned char)f->title[n - 1];
        size_t want = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
        if (strlen(f->title) - (n - 1) < want)
            f->title[n - 1] = '\0';
    }
}

/* ---- bar charts ------------------------------------------------------- */

/* What a bar chart does not draw is refused, not ignored. */
static tl_status bars_check_def(const tl_figure_def *d, tl_error *err)
{
    const char *id = d->id ? d->id : "", *what = NULL;
    for (size_t k = 0; k < d->ncurves; k++) {
        const tl_fig_curve *c = &d->curves[k];
        what = c->conic_p ? "a conic" : c->z ? "a heat map (z)" : c->right_axis ? "a right axis"
               : c->style != TL_CURVE_AUTO ? "a line style" : NULL;
        if (what)
            return tl_error_set(err, TL_EINVAL,
                                "figure '%s' (kind bars): curve %zu asks for %s; a bar "
                                "chart draws one bar per category and curve, nothing else",
                                id, k + 1, what);
    }
    what = d->group_by ? "group_by" : d->nmarks ? "marks" : d->threshold ? "threshold"
           : d->body_radius ? "body disc (body_radius)" : NULL;
    if (what)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s' (kind bars): a bar chart takes no %s", id, what);
    return TL_OK;
}

/* Categories are whole numbers 1 .. RD_MAX_CATS, at most one row each per
 * curve; rows without a category (NaN) are no bar. */
static tl_status bars_categories(rd_fig *f, tl_error *err)
{
    const tl_figure_def *d = f->def;
    const char *id = d->id ? d->id : "";
    f->kmin = RD_MAX_CATS + 1;
    f->kmax = 0;
    for (size_t c = 0; c < f->ncurves; c++) {
        rd_curve *cv = &f->c[c];
        size_t row_of[RD_MAX_CATS + 1] = {0}; /* row + 1 of category k */
        for (size_t r = 0; r < cv->n; r++) {
            double x = cv->x[r];
            if (isnan(x))
                continue;
            if (!(fabs(x - round(x)) <= 1e-9 && x >= 1 && x <= RD_MAX_CATS))
                return tl_error_set(err, TL_EINVAL,
                                    "figure '%s' (kind bars): row %zu of series '%s' has "
                                    "%g in the category column '%s'; categories are whole "
                                    "numbers 1 to %d",
                                    id, r + 1, d->curves[c].series, x, d->curves[c].x,
                                    RD_MAX_CATS);
            int k = (int)lround(x);
            if (row_of[k])
                return tl_error_set(err, TL_EINVAL,
                                    "figure '%s' (kind bars): curve %zu (series '%s') has "
                                    "rows %zu and %zu for category %d; one bar each",
                                    id, c + 1, d->curves[c].series, row_of[k], r + 1, k);
            row_of[k] = r + 1;
            cv->x[r] = k;
            f->kmin = k < f->kmin ? k : f->kmin;
            f->kmax = k > f->kmax ? k : f->kmax;
        }
    }
    for (int k = 1; k <= RD_MAX_CATS; k++) {
        const char *name = k <= TL_FIG_MAX_CATEGORIES ? d->categories[k - 1] : NULL;
        if (name)
            copy_text(f->cat[k - 1], tr(f, name));
        else
            snprintf(f->cat[k - 1], RD_TEXT, "%d", k);
    }
    return TL_OK;
}

static tl_status resolve_curves(rd_fig *f, const tl_result *res, rd_units *un,
                                tl_error *err)
{
    const tl_figure_def *d = f->def;
    int color = 0;
    for (size_t k = 0; k < d->ncurves; k++) {
        const tl_fig_curve *dc = &d->curves[k];
        int conic = dc->conic_p != NULL;
        rd_curve *c = &f->c[k];
        c->def = dc;
        c->right = dc->right_axis != 0 && !dc->z;
        f->has_right |= c->right;
        c->style = dc->style;
        if (c->style == TL_CURVE_AUTO)
            c->style = d->kind == TL_FIG_STEP ? TL_CURVE_STEP : TL_CURVE_LINE;
        c->base_color = color;
        c->leg = -1;
        f->ncurves = k + 1;
        tl_status st = conic ? conic_curve(f, k, c, res, un, err)
                             : series_curve(f, k, c, res, un, err);
        if (st != TL_OK)
            return st;
        if (c->color) {
            int maxc = color;
            for (size_t i = 0; i < c->n; i++)
                maxc = c->color[i] > maxc ? c->color[i] : maxc;
            color = maxc + 1;
        } else if (!c->heat && c->style != TL_CURVE_DASHED) {
            color++;
        }
    }
    if (!un->xunit && un->cunit) {
        un->xs = un->ys = un->cs;
        un->xunit = un->yunit = un->cunit;
    }
    if (!un->xunit) {
        un->xs = un->ys = 1.0;
        un->xunit = un->yunit = "";
    }
    if (!un->yunit) {
        un->ys = un->xs;
        un->yunit = "";
    }
    scale_conics(f, un);
    return TL_OK;
}

/* ---- an overlay run ----------------------------------------------------- */

/* The first colour that no curve of res took. */
static int next_color(const rd_fig *f)
{
    int next = 0;
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        if (c->color) {
            for (size_t i = 0; i < c->n; i++)
                next = c->color[i] + 1 > next ? c->color[i] + 1 : next;
        } else if (!c->heat && c->style != TL_CURVE_DASHED) {
            next = c->base_color + 1 > next ? c->base_color + 1 : next;
        }
    }
    return next;
}

/* The overlay's copy of every curve of the def, on the same axes and in
 * the same units, in colours of its own and dashed, so that a curve that
 * lies on the other still shows both. Heat maps and black guides (dashed
 * curves) are the figure's own: drawn once. */
static tl_status resolve_overlay(rd_fig *f, const tl_result *ov, rd_units *un,
                                 tl_error *err)
{
    const tl_figure_def *d = f->def;
    int color = next_color(f);
    for (size_t k = 0; k < d->ncurves && f->ncurves < RD_MAX_CURVES; k++) {
        const tl_fig_curve *dc = &d->curves[k];
        const rd_curve *own = &f->c[k];
        if (own->heat || own->style == TL_CURVE_DASHED)
            continue;
        rd_curve *c = &f->c[f->ncurves];
        c->def = dc;
        c->right = own->right;
        c->style = own->style;
        c->base_color = color++;
        c->overlay = 1;
        f->ncurves++;
        tl_status st = dc->conic_p ? conic_curve(f, k, c, ov, un, err)
                                   : series_curve(f, k, c, ov, un, err);
        if (st != TL_OK)
            return st;
        for (size_t i = 0; c->conic && i < c->n; i++) {
            c->x[i] /= un->xs; /* as scale_conics did the figure's own */
            c->y[i] /= un->ys;
        }
    }
    return TL_OK;
}

/* Legend entries name their run: the run's label alone when the figure
 * has one curve, else "curve (run)". Entries from n0 on are the overlay's. */
static void overlay_legend(rd_fig *f, size_t n0, const tl_render_opts *o)
{
    const char *lab[2] = {o->label && o->label[0] ? o->label : f->ru ? "основной" : "this run",
                          o->overlay_label && o->overlay_label[0] ? o->overlay_label
                          : f->ru ? "наложенный" : "overlay"};
    size_t nover = f->nleg - n0;
    for (size_t i = 0; i < f->nleg; i++) {
        rd_legend_entry *e = &f->leg[i];
        int ov = i >= n0;
        char t[RD_TEXT];
        if ((ov ? nover : n0) <= 1 || !e->text[0])
            snprintf(t, sizeof t, "%s", lab[ov]);
        else
            snprintf(t, sizeof t, "%s (%s)", e->text, lab[ov]);
        copy_text(e->text, t);
        e->overlay = ov;
    }
}

tl_status rd_resolve(const tl_figure_def *def, const tl_result *res,
                     const tl_render_opts *o, rd_fig *f, tl_error *err)
{
    memset(f, 0, sizeof *f);
    if (!def || !res)
        return tl_error_set(err, TL_EINVAL, "figure: no figure or no result");
    f->def = def;
    f->kind = def->kind;
    f->ru = o && o->lang && strncmp(o->lang, "ru", 2) == 0;
    f->coast = o ? o->coast : NULL;
    f->translate = o ? o->translate : NULL;
    f->has_overlay = o && o->overlay;
    if (def->kind < TL_FIG_LINE || def->kind > TL_FIG_BARS)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': kind %d is not one the renderer "
                            "draws (line, step, map, orbit, phase, bars)",
                            def->id ? def->id : "", (int)def->kind);
    if (def->ncurves == 0 || def->ncurves > TL_FIG_MAX_CURVES)
        return tl_error_set(err, TL_EINVAL,
                            "figure '%s': %zu curves; needs 1 to %d",
                            def->id ? def->id : "", def->ncurves,
                            TL_FIG_MAX_CURVES);
    if (def->kind == TL_FIG_BARS && bars_check_def(def, err) != TL_OK)
        return err ? err->code : TL_EINVAL;
    rd_units un = {1.0, 1.0, 1.0, NULL, NULL, NULL, NULL, NULL, NULL, 1.0, NULL};
    tl_status st = resolve_curves(f, res, &un, err);
    size_t nleg_own = f->nleg;
    if (st == TL_OK && f->has_overlay)
        st = resolve_overlay(f, o->overlay, &un, err);
    if (st == TL_OK && def->kind == TL_FIG_BARS)
        st = bars_categories(f, err);
    if (st == TL_OK)
        st = resolve_extras(f, res, &un, err);
    if (st == TL_OK)
        st = resolve_marks(f, res, &un, err);
    if (st != TL_OK) {
        rd_fig_free(f);
        return st;
    }
    /* one curve without a label of its own needs no legend: the axis
     * label names it */
    if (f->has_overlay)
        overlay_legend(f, nleg_own, o);
    else if (f->nleg == 1 && !def->group_by && !f->has_heat) {
        int labelled = 0;
        for (size_t k = 0; k < f->ncurves; k++)
            labelled |= !f->c[k].heat && f->c[k].def->label != NULL;
        if (!labelled)
            f->nleg = 0;
    }
    axis_labels(f, &un, res);
    add_caption(f, o);
    data_ranges(f);
    if (!isfinite(f->xmin) || !isfinite(f->ymin)) {
        rd_fig_free(f);
        return tl_error_set(err, TL_EINVAL, "figure '%s': nothing finite to draw",
                            def->id ? def->id : "");
    }
    return TL_OK;
}

/* ---- polyline pieces -------------------------------------------------- */

typedef struct piece_buf {
    double *x, *y;
    size_t n, cap;
    int ok;
} piece_buf;

static void pb_add(piece_buf *b, double x, double y)
{
    if (!b->ok)
        return;
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 256;
        double *nx = realloc(b->x, cap * sizeof *nx);
        if (!nx) {
            b->ok = 0;
            return;
        }
        b->x = nx;
        double *ny = realloc(b->y, cap * sizeof *ny);
        if (!ny) {
            b->ok = 0;
            return;
        }
        b->y = ny;
        b->cap = cap;
    }
    b->x[b->n] = x;
    b->y[b->n] = y;
    b->n++;
}

static void pb_flush(piece_buf *b, rd_piece_fn fn, void *ctx, int color)
{
    if (b->ok && b->n > 0)
        fn(ctx, b->x, b->y, b->n, color);
    b->n = 0;
}

void rd_curve_pieces(const rd_fig *f, const rd_curve *c, rd_piece_fn fn,
                     void *ctx)
{
    piece_buf b = {NULL, NULL, 0, 0, 1};
    int map = is_map(f), step = c->style == TL_CURVE_STEP;
    int color = c->base_color;
    int have = 0;
    double px = 0, py = 0;
    for (size_t i = 0; i < c->n; i++) {
        double x = c->x[i], y = c->y[i];
        int ci = c->color ? c->color[i] : c->base_color;
        if (!isfinite(x) || !isfinite(y)) {
            pb_flush(&b, fn, ctx, color);
            have = 0;
            continue;
        }
        if (!have) {
            color = ci;
            pb_add(&b, x, y);
        } else {
            if (ci != color) {
                /* a new group: its colour from the previous point on */
                pb_flush(&b, fn, ctx, color);
                color = ci;
                pb_add(&b, px, py);
            }
            if (map && fabs(x - px) > 180.0) {
                /* wrap: run to the edge, continue from the other edge */
                double xe = x > px ? x - 360.0 : x + 360.0;
                double edge = x > px ? -180.0 : 180.0;
                double t = (edge - px) / (xe - px);
                double ye = py + t * (y - py);
                pb_add(&b, edge, ye);
                pb_flush(&b, fn, ctx, color);
                pb_add(&b, -edge, ye);
            } else if (step) {
                pb_add(&b, x, py);
            }
            pb_add(&b, x, y);
        }
        have = 1;
        px = x;
        py = y;
    }
    pb_flush(&b, fn, ctx, color);
    free(b.x);
    free(b.y);
}
