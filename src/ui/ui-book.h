/* trajlab ui: the book's table of contents (Savinov 2007): the five
 * chapters and their sections, in English and in the book's Russian. The
 * main menu hangs the registered problems under these by their
 * `chapter` and `section` fields. */
#ifndef TL_UI_BOOK_H
#define TL_UI_BOOK_H

#include <stddef.h>

#include "engine/problem.h"

typedef struct ui_section {
    const char *num;      /* "2.4" */
    const char *title;    /* English */
    const char *title_ru; /* the book's heading */
} ui_section;

typedef struct ui_chapter {
    int num; /* 1..5 */
    const char *title;
    const char *title_ru;
    const ui_section *sections;
    size_t nsections;
} ui_chapter;

/* The five chapters, in order. */
const ui_chapter *ui_book_chapters(size_t *count);

/* Chapter n (1..5) or NULL. */
const ui_chapter *ui_book_chapter(int n);

/* The section of chapter ch numbered num ("2.4"), or NULL. */
const ui_section *ui_book_section(const ui_chapter *ch, const char *num);

/* Does problem p belong under section s of chapter ch? A range or list
 * ("1.1-1.2") goes under its first section; a problem whose section names
 * no section of its chapter ("5", "A") goes under the chapter itself:
 * then s is NULL. */
int ui_book_holds(const ui_chapter *ch, const ui_section *s, const tl_problem *p);

#endif
