/* trajlab render: coastline outlines: rings of lon/lat points in degrees.
 *
 * Text format (share/maps/ne_110m_land_outlines.txt): lines starting with
 * '#' are comments; a ring is a block of "lon lat" lines, blocks are
 * separated by blank lines. Numbers are plain decimals, parsed here
 * without strtod so that the locale's decimal comma cannot change them.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/render.h"

#include "io/file.h"

void tl_polylines_free(tl_polylines *pl)
{
    if (!pl)
        return;
    free(pl->start);
    free(pl->count);
    free(pl->lon);
    free(pl->lat);
    memset(pl, 0, sizeof *pl);
}

/* [-+]digits[.digits][(e|E)[-+]digits]; returns the end or NULL. */
static const char *parse_num(const char *p, const char *end, double *out)
{
    int neg = 0, digits = 0, exp = 0, eneg = 0, scale = 0;
    double m = 0;
    if (p < end && (*p == '-' || *p == '+'))
        neg = *p++ == '-';
    for (; p < end && *p >= '0' && *p <= '9'; p++, digits++)
        m = m * 10 + (*p - '0');
    if (p < end && *p == '.')
        for (p++; p < end && *p >= '0' && *p <= '9'; p++, digits++, scale++)
            m = m * 10 + (*p - '0');
    if (digits == 0 || digits > 17)
        return NULL;
    if (p < end && (*p == 'e' || *p == 'E')) {
        p++;
        if (p < end && (*p == '-' || *p == '+'))
            eneg = *p++ == '-';
        int ed = 0;
        for (; p < end && *p >= '0' && *p <= '9' && ed < 4; p++, ed++)
            exp = exp * 10 + (*p - '0');
        if (ed == 0)
            return NULL;
    }
    int e10 = (eneg ? -exp : exp) - scale;
    /* one rounding: m is exact (<= 17 digits may round once), then scale */
    double v = e10 >= 0 ? m * pow(10.0, e10) : m / pow(10.0, -e10);
    *out = neg ? -v : v;
    return p;
}

typedef struct pl_build {
    tl_polylines *pl;
    size_t pcap, rcap;
    int open; /* a ring is being read */
} pl_build;

static int add_point(pl_build *b, double lon, double lat)
{
    tl_polylines *pl = b->pl;
    if (pl->npoints == b->pcap) {
        size_t cap = b->pcap ? 2 * b->pcap : 1024;
        double *a = realloc(pl->lon, cap * sizeof *a);
        if (!a)
            return -1;
        pl->lon = a;
        a = realloc(pl->lat, cap * sizeof *a);
        if (!a)
            return -1;
        pl->lat = a;
        b->pcap = cap;
    }
    if (!b->open) {
        if (pl->nrings == b->rcap) {
            size_t cap = b->rcap ? 2 * b->rcap : 64;
            size_t *s = realloc(pl->start, cap * sizeof *s);
            if (!s)
                return -1;
            pl->start = s;
            s = realloc(pl->count, cap * sizeof *s);
            if (!s)
                return -1;
            pl->count = s;
            b->rcap = cap;
        }
        pl->start[pl->nrings] = pl->npoints;
        pl->count[pl->nrings] = 0;
        pl->nrings++;
        b->open = 1;
    }
    pl->lon[pl->npoints] = lon;
    pl->lat[pl->npoints] = lat;
    pl->npoints++;
    pl->count[pl->nrings - 1]++;
    return 0;
}

static int blank(const char *p, const char *e)
{
    for (; p < e; p++)
        if (*p != ' ' && *p != '\t' && *p != '\r')
            return 0;
    return 1;
}

static const char *skip_ws(const char *p, const char *e)
{
    while (p < e && (*p == ' ' || *p == '\t' || *p == '\r'))
        p++;
    return p;
}

static tl_status parse_line(pl_build *b, const char *p, const char *e,
                            size_t lineno, tl_error *err)
{
    double lon, lat;
    const char *q = parse_num(skip_ws(p, e), e, &lon);
    const char *r = q && q < e && (*q == ' ' || *q == '\t') ? parse_num(skip_ws(q, e), e, &lat) : NULL;
    if (!r || skip_ws(r, e) != e) {
        int n = (int)(e - p > 40 ? 40 : e - p);
        return tl_error_set(err, TL_EINVAL,
                            "outlines, line %zu: expected \"lon lat\" in "
                            "degrees, got \"%.*s\"",
                            lineno, n, p);
    }
    if (!(lon >= -180 && lon <= 180 && lat >= -90 && lat <= 90))
        return tl_error_set(err, TL_EINVAL,
                            "outlines, line %zu: lon %g, lat %g outside "
                            "-180..180, -90..90 deg",
                            lineno, lon, lat);
    if (add_point(b, lon, lat) != 0)
        return tl_error_set(err, TL_ENOMEM, "outlines: out of memory");
    return TL_OK;
}

tl_status tl_polylines_parse(const char *text, size_t len, tl_polylines *out,
                             tl_error *err)
{
    memset(out, 0, sizeof *out);
    pl_build b = {out, 0, 0, 0};
    const char *p = text, *end = text + len;
    size_t lineno = 0;
    while (p < end) {
        const char *e = memchr(p, '\n', (size_t)(end - p));
        if (!e)
            e = end;
        lineno++;
        if (blank(p, e)) {
            b.open = 0;
        } else if (*skip_ws(p, e) != '#') {
            tl_status st = parse_line(&b, p, e, lineno, err);
            if (st != TL_OK) {
                tl_polylines_free(out);
                return st;
            }
        }
        p = e + (e < end);
    }
    if (out->npoints == 0)
        return tl_error_set(err, TL_EINVAL, "outlines: no points (%zu lines)", lineno);
    return TL_OK;
}

/* Natural Earth's 1:10m outlines are some 10 MB; the 1:110m we ship 156 kB. */
#define OUTLINES_MAX_BYTES ((size_t)32 << 20)

tl_status tl_polylines_load(const char *path, tl_polylines *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    size_t n = 0;
    tl_error why;
    char *buf = tl_file_read(path, OUTLINES_MAX_BYTES, &n, &why);
    if (!buf)
        return tl_error_set(err, why.code, "outlines: cannot read %s", why.msg);
    tl_status st = tl_polylines_parse(buf, n, out, err);
    if (st != TL_OK && err) {
        char msg[TL_MSG_MAX];
        snprintf(msg, sizeof msg, "%s", err->msg);
        tl_error_set(err, st, "%s: %s", path, msg);
    }
    free(buf);
    return st;
}
