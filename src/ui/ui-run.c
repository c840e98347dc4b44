/* trajlab ui: running the open problem.
 *
 * The computation runs in this thread; its progress callback redraws the
 * progress screen (at most every 50 ms) and polls the keyboard without
 * waiting (at most every 20 ms, by the clock: the engine may call it a
 * thousand times a millisecond or once in a while): Esc asks the run to
 * stop, a resize redraws, a signal (SIGHUP, SIGTERM) stops it so the
 * session can be saved. The screen shows a progress bar where the end is
 * known (fraction >= 0), the iteration and the functional, and the
 * functional's curve as the iterations come in (braille dots, or '*'
 * without UTF-8). The methods of chapter 5 also report every iterate
 * (tl_run_opts.iterate): its constraint violation and step are shown, and
 * Esc stops them with their best iterate, which is shown as the result.
 */
#include "ui/ui-impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define POLL_MS 20
#define DRAW_MS 50
#define CURVE_MAX 256

/* The functional per iteration, thinned by 2 whenever it fills up, so a
 * long run keeps its whole curve at a coarser step. */
typedef struct curve {
    double y[CURVE_MAX];
    size_t n;
    long every;      /* one point kept per this many iterations */
    long last_iter;  /* the last iteration seen */
} curve;

typedef struct run_priv {
    double fraction; /* < 0: unknown */
    long iteration;
    double functional;
    double violation, step; /* of the last iterate (NAN: none reported) */
    double t0, drawn, polled; /* ms */
    int cancel;
    curve c;
} run_priv;

static void curve_add(curve *c, long iteration, double f)
{
    if (!isfinite(f) || iteration == c->last_iter)
        return;
    c->last_iter = iteration;
    if (iteration % c->every != 0 && c->n > 0)
        return;
    if (c->n == CURVE_MAX) {
        for (size_t i = 0; i < CURVE_MAX / 2; i++)
            c->y[i] = c->y[2 * i];
        c->n = CURVE_MAX / 2;
        c->every *= 2;
    }
    c->y[c->n++] = f;
}

static void run_enter(ui *u)
{
    run_priv *r = calloc(1, sizeof *r);
    u->priv[UI_I_RUN] = r;
    if (r) {
        r->fraction = -1;
        r->functional = NAN;
        r->violation = r->step = NAN;
        r->t0 = ui_now_ms();
        r->c.every = 1;
        r->c.last_iter = -1;
    }
}

static void run_leave(ui *u)
{
    free(u->priv[UI_I_RUN]);
    u->priv[UI_I_RUN] = NULL;
}

static void draw_bar(ui *u, int y, double fraction)
{
    int w = COLS - 20, fill = (int)lround(fraction * w);
    const char *on = u->utf8 ? "\xE2\x96\x88" : "#", *off = u->utf8 ? "\xE2\x96\x91" : "-";
    ui_put(u, stdscr, y, 4, 1, "[", UI_R_NORMAL);
    for (int i = 0; i < w; i++)
        ui_put(u, stdscr, y, 5 + i, 1, i < fill ? on : off, i < fill ? UI_R_BAR : UI_R_DIM);
    ui_putf(u, stdscr, y, 5 + w, 12, UI_R_NORMAL, "] %3.0f %%", fraction * 100);
}

/* One braille cell (U+2800 + dots) as UTF-8. */
static void braille(unsigned dots, char out[4])
{
    unsigned cp = 0x2800u + dots;
    out[0] = (char)(0xE0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[2] = (char)(0x80 | (cp & 0x3F));
    out[3] = '\0';
}

/* Bit of the braille dot at (column dx 0..1, row dy 0..3 from the top). */
static unsigned dot_bit(int dx, int dy)
{
    static const unsigned bits[2][4] = {{0x01, 0x02, 0x04, 0x40}, {0x08, 0x10, 0x20, 0x80}};
    return bits[dx][dy];
}

#define PLOT_W 60
#define PLOT_H 8

/* The functional's curve in rows y..y+h-1, w cells wide after a label
 * column of 12: min at the bottom, max at the top. */
static void draw_curve(ui *u, const curve *c, int y, int h, int w)
{
    unsigned char cells[PLOT_H][PLOT_W];
    double lo = INFINITY, hi = -INFINITY;
    if (c->n < 2 || h < 2 || w < 4)
        return;
    h = h < PLOT_H ? h : PLOT_H;
    w = w < PLOT_W ? w : PLOT_W;
    for (size_t i = 0; i < c->n; i++) {
        lo = c->y[i] < lo ? c->y[i] : lo;
        hi = c->y[i] > hi ? c->y[i] : hi;
    }
    double span = hi > lo ? hi - lo : 1;
    int sub_x = u->utf8 ? 2 : 1, sub_y = u->utf8 ? 4 : 1;
    int px = w * sub_x, py = h * sub_y;
    memset(cells, 0, sizeof cells);
    for (size_t i = 0; i < c->n; i++) {
        int x = (int)lround((double)i / (double)(c->n - 1) * (px - 1));
        int yy = (int)lround((hi - c->y[i]) / span * (py - 1));
        cells[yy / sub_y][x / sub_x] |= (unsigned char)(u->utf8 ? dot_bit(x % 2, yy % 4) : 1);
    }
    ui_putf(u, stdscr, y, 1, 11, UI_R_DIM, "%11.4g", hi);
    ui_putf(u, stdscr, y + h - 1, 1, 11, UI_R_DIM, "%11.4g", lo);
    for (int r = 0; r < h; r++)
        for (int x = 0; x < w; x++) {
            char b[4] = " ";
            if (cells[r][x])
                u->utf8 ? braille(cells[r][x], b) : (void)snprintf(b, sizeof b, "*");
            else if (x == 0)
                snprintf(b, sizeof b, "|");
            ui_put(u, stdscr, y + r, 13 + x, 1, b, cells[r][x] ? UI_R_BAR : UI_R_DIM);
        }
}

static void run_draw(ui *u)
{
    run_priv *r = u->priv[UI_I_RUN];
    char var[64];
    ui_draw_header(u, _("running"));
    if (u->m.task)
        snprintf(var, sizeof var, _("task %s"), u->m.task->id);
    else if (u->m.variant)
        snprintf(var, sizeof var, _("variant %zu"), u->m.variant);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    ui_putf(u, stdscr, 3, 4, COLS - 8, UI_R_TITLE, "%s: %s, %s", _("Computing"),
            ui_problem_title(u->m.p), var);
    if (!r)
        return;
    if (r->fraction >= 0)
        draw_bar(u, 5, r->fraction > 1 ? 1 : r->fraction);
    else
        ui_put(u, stdscr, 5, 4, COLS - 8, _("(the end is not known in advance)"), UI_R_DIM);
    ui_putf(u, stdscr, 7, 4, COLS - 8, UI_R_NORMAL, "%s %ld", _("iteration"), r->iteration);
    if (isfinite(r->functional))
        ui_putf(u, stdscr, 8, 4, COLS - 8, UI_R_NORMAL, "%s %.10g", _("functional"),
                r->functional);
    if (isfinite(r->violation) || isfinite(r->step)) {
        char v[40] = "", st[40] = "";
        if (isfinite(r->violation))
            snprintf(v, sizeof v, "%.4g", r->violation);
        if (isfinite(r->step))
            snprintf(st, sizeof st, "%.4g", r->step);
        ui_putf(u, stdscr, 9, 4, COLS - 8, UI_R_NORMAL, "%s %s   %s %s", _("violation"),
                v[0] ? v : "-", _("step"), st[0] ? st : "-");
    }
    /* the wall clock since F5, not the problem's own time t */
    ui_putf(u, stdscr, 10, 4, COLS - 8, UI_R_DIM, "%s %.1f s", _("elapsed time"),
            (ui_now_ms() - r->t0) / 1e3);
    ui_put(u, stdscr, 11, 4, COLS - 8,
           r->cancel ? _("Cancelling...")
           : r->c.n > 0 ? _("Esc stops the iterations and keeps the best iterate.")
                        : _("Esc cancels the run and goes back to the form."),
           UI_R_NORMAL);
    draw_curve(u, &r->c, 13, LINES - 15, COLS - 16);
}

static void poll_keys(ui *u, run_priv *r)
{
    ui_key k;
    while (ui_read_key(u, &k, 0)) {
        if (k.is_key && k.code == KEY_RESIZE) {
            ui_relayout(u);
            clearok(curscr, TRUE);
            r->drawn = 0;
            continue;
        }
        const ui_binding *b = ui_key_find(UI_S_RUN, &k);
        if (b && b->action == ACT_CANCEL && !r->cancel) {
            r->cancel = 1;
            r->drawn = 0; /* show "Cancelling..." at once */
        } else if (!b && !r->cancel) {
            /* F1, q, F10...: not now, and said so (not silently dropped) */
            ui_error(u, "%s", _("The computation is running: Esc cancels it (help and quit "
                                "work again after it)."));
            r->drawn = 0;
        }
    }
}

static int progress(void *ctx, double fraction, long iteration, double functional)
{
    ui *u = ctx;
    run_priv *r = u->priv[UI_I_RUN];
    double t = ui_now_ms();
    if (!r)
        return 0;
    r->fraction = fraction;
    r->iteration = iteration;
    r->functional = functional;
    curve_add(&r->c, iteration, functional);
    if (t - r->polled >= POLL_MS || r->polled == 0) {
        poll_keys(u, r);
        r->polled = t;
    }
    if (t - r->drawn >= DRAW_MS) {
        ui_frame(u);
        r->drawn = t;
    }
    return r->cancel || ui_signalled();
}

/* Every iterate of an optimisation: its numbers and its point of the curve;
 * the keyboard and the screen as in progress(). */
static int iterate(void *ctx, const tl_iter_info *it)
{
    ui *u = ctx;
    run_priv *r = u->priv[UI_I_RUN];
    if (r) {
        r->violation = it->violation;
        r->step = it->step;
    }
    return progress(ctx, -1, it->iteration, it->functional);
}

void ui_run(ui *u)
{
    tl_result res;
    tl_result_init(&res);
    ui_push(u, &ui_screen_run);
    ui_frame(u);
    tl_run_opts o = {.method = u->m.method, .progress = progress, .progress_ctx = u,
                     .table = ui_model_table(&u->m), .iterate = iterate, .clock = tl_app_clock};
    double t0 = ui_now_ms();
    tl_problem_run(u->m.p, u->m.val, &o, &res);
    double secs = (ui_now_ms() - t0) / 1e3;
    ui_pop(u);
    if (res.status == TL_OK) {
        ui_set_result(u, &res);
        ui_push(u, &ui_screen_results);
        if (u->res.interrupted)
            tl_app_say_interrupted(&u->res, u->res_said, sizeof u->res_said);
        else
            snprintf(u->res_said, sizeof u->res_said, _("Done in %.2f s (%s)."), secs,
                     res.method ? _(res.method) : "");
        ui_msg(u, "%s", u->res_said); /* and kept on the summary after it is gone */
        return;
    }
    if (res.status == TL_ECANCEL)
        ui_msg(u, "%s", _("The run was cancelled; nothing was changed."));
    else
    {
        char why[TL_MSG_MAX];
        ui_error(u, "%s: %s", _("The computation failed"),
                 tl_app_say_result(&res, why, sizeof why));
    }
    tl_result_free(&res);
}

static int run_key(ui *u, ui_action a, const ui_key *k)
{
    (void)u;
    (void)a;
    (void)k;
    return UI_HANDLED; /* keys during a run are read by the progress callback */
}

const ui_screen ui_screen_run = {
    .index = UI_I_RUN,
    .name = N_("Running"),
    .help = N_("The computation is running. Esc stops it and goes back to the form."),
    .enter = run_enter,
    .leave = run_leave,
    .draw = run_draw,
    .key = run_key,
};
