/* trajlab ui: running the open problem.
 *
 * The computation runs in this thread; its progress callback redraws the
 * progress screen (at most every 50 ms) and polls the keyboard without
 * waiting (at most every 20 ms): Esc asks the run to stop, a resize
 * redraws, a signal (SIGHUP, SIGTERM) stops it so the session can be saved.
 */
#include "ui/ui-impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct run_priv {
    double fraction; /* < 0: unknown */
    long iteration;
    double functional;
    double t0, drawn, polled; /* ms */
    int cancel;
} run_priv;

static void run_enter(ui *u)
{
    run_priv *r = calloc(1, sizeof *r);
    u->priv[UI_I_RUN] = r;
    if (r) {
        r->fraction = -1;
        r->functional = NAN;
        r->t0 = ui_now_ms();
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

static void run_draw(ui *u)
{
    run_priv *r = u->priv[UI_I_RUN];
    char var[64];
    ui_draw_header(u, _("running"));
    if (u->m.variant)
        snprintf(var, sizeof var, _("variant %zu"), u->m.variant);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    ui_putf(u, stdscr, 3, 4, COLS - 8, UI_R_TITLE, "%s: %s, %s", _("Computing"),
            ui_problem_title(u->m.p), var);
    if (!r)
        return;
    if (r->fraction >= 0)
        draw_bar(u, 5, r->fraction > 1 ? 1 : r->fraction);
    ui_putf(u, stdscr, 7, 4, COLS - 8, UI_R_NORMAL, "%s %ld", _("iteration"), r->iteration);
    if (isfinite(r->functional))
        ui_putf(u, stdscr, 8, 4, COLS - 8, UI_R_NORMAL, "%s %.10g", _("functional"),
                r->functional);
    ui_putf(u, stdscr, 9, 4, COLS - 8, UI_R_DIM, "%s %.1f s", _("time"),
            (ui_now_ms() - r->t0) / 1e3);
    ui_put(u, stdscr, 11, 4, COLS - 8, _("Esc cancels the run and goes back to the form."),
           UI_R_NORMAL);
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
        if (b && b->action == ACT_CANCEL)
            r->cancel = 1;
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
    if (t - r->polled >= 20 || r->polled == 0) {
        poll_keys(u, r);
        r->polled = t;
    }
    if (t - r->drawn >= 50) {
        ui_frame(u);
        r->drawn = t;
    }
    return r->cancel || ui_signalled();
}

void ui_run(ui *u)
{
    tl_result res;
    tl_result_init(&res);
    ui_push(u, &ui_screen_run);
    ui_frame(u);
    tl_run_opts o = {.method = u->m.method, .progress = progress, .progress_ctx = u,
                     .table = ui_model_table(&u->m)};
    double t0 = ui_now_ms();
    tl_problem_run(u->m.p, u->m.val, &o, &res);
    double secs = (ui_now_ms() - t0) / 1e3;
    ui_pop(u);
    if (res.status == TL_OK) {
        ui_set_result(u, &res);
        ui_push(u, &ui_screen_results);
        ui_msg(u, _("Done in %.2f s (%s)."), secs, res.method ? _(res.method) : "");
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
