/* trajlab: the terminal interface (ncursesw), started by `trajlab` with no
 * arguments on a terminal. */
#ifndef TL_UI_H
#define TL_UI_H

/* Runs the interface until the user quits or the session ends (SIGHUP,
 * SIGTERM, SIGINT: the session state is saved and the terminal restored).
 * Returns 0, 128 + the signal number after a signal, or 1 when the
 * terminal cannot be used (a message is printed to stderr). The caller
 * has set the locale (LC_ALL from the environment, LC_NUMERIC "C"). */
int tl_ui_main(void);

#endif
