/* trajlab ui: the book's chapters and sections.
 *
 * English titles as in the design (ROADMAP, the issue); Russian titles from
 * the book's table of contents (L34-L114) and its section headings, with
 * the OCR slips corrected («внеатмосферного» for «внегородского» in 4.2,
 * «Понтрягина» in 5.2, «спуском» in 5.8, «Компланарные маневры» in 2.5;
 * the chapter-5 heading is taken from the TOC, L101). */
#include "ui/ui-book.h"

#include <string.h>

#define N(a) (sizeof(a) / sizeof((a)[0]))

static const ui_section ch1[] = {
    {"1.1", "Transition (rotation) matrices", "Матрицы перехода между системами координат"},
    {"1.2", "Main coordinate systems", "Основные системы координат"},
    {"1.3", "Forces and moments on the launch vehicle",
     "Силы и моменты, действующие на РН на активном участке траектории"},
    {"1.4", "Equations of motion of the launch vehicle", "Дифференциальные уравнения движения РН"},
    {"1.5", "Planar motion of the launch vehicle", "Уравнения плоского движения РН"},
    {"1.6", "Approximate launch vehicle velocity (velocity losses)",
     "Приближенный метод определения скорости РН"},
};

static const ui_section ch2[] = {
    {"2.1", "Two-body problem", "Уравнения движения КА в центральном поле тяготения (задача двух тел)"},
    {"2.2", "Classification of unperturbed trajectories", "Классификация невозмущенных траекторий КА"},
    {"2.3", "Unperturbed orbital motion; orbital elements",
     "Орбитальное невозмущенное движение КА. Элементы орбиты"},
    {"2.4", "Ground tracks of Earth satellites", "Трассы искусственных спутников Земли"},
    {"2.5", "Coplanar manoeuvres", "Компланарные маневры КА"},
    {"2.6", "Non-coplanar (spatial) manoeuvres", "Пространственные маневры КА"},
    {"2.7", "Three-body problem; libration points", "Задача трех тел"},
};

static const ui_section ch3[] = {
    {"3.1", "Navigation basics", "Основные понятия. Классификация измерительных средств, измеряемых параметров и "
     "методов обработки результатов измерений"},
    {"3.2", "Least squares in processing measurements",
     "Использование метода наименьших квадратов при обработке результатов измерений"},
    {"3.3", "Position from measured ranges", "Определение координат КА по измеренным дальностям"},
    {"3.4", "Position from measured angles", "Определение координат КА по измеренным угловым величинам"},
    {"3.5", "Velocity vector determination", "Определение вектора скорости КА"},
    {"3.6", "Position from redundant ranges",
     "Определение координат КА по избыточному количеству измеренных дальностей"},
    {"3.7", "Navigation characteristics of satellite systems",
     "Навигационные характеристики спутниковых навигационных систем"},
    {"3.8", "The GLONASS constellation",
     "Орбитальная группировка спутниковой навигационной системы ГЛОНАСС"},
    {"3.9", "Methods of satellite navigation", "Методы решения навигационных задач СНС"},
};

static const ui_section ch4[] = {
    {"4.1", "Atmospheric entry conditions", "Условия входа КА в атмосферу"},
    {"4.2", "Exo-atmospheric (deorbit) segment", "Расчет внеатмосферного участка траектории"},
    {"4.3", "Equations of motion in the atmosphere", "Уравнения движения КА в атмосфере"},
    {"4.4", "Aerodynamic heating and thermal protection", "Аэродинамический нагрев и теплозащита КА"},
};

static const ui_section ch5[] = {
    {"5.1", "Classical calculus of variations", "Сведения из классического вариационного исчисления"},
    {"5.2", "Pontryagin's maximum principle", "Принцип максимума Л.С. Понтрягина"},
    {"5.3", "Numerical methods for optimal control",
     "Численные методы решения задач оптимального управления"},
    {"5.4", "Gradient method", "Метод градиента"},
    {"5.5", "Penalty-function method", "Метод штрафных функций"},
    {"5.6", "Optimal ascent program", "Задача о выборе оптимальной программы выведения на орбиту"},
    {"5.7", "Optimal rendezvous program",
     "Задача о выборе оптимальной программы сближения с целью, находящейся на орбите"},
    {"5.8", "Optimal bank program for maximum crossrange",
     "Задача о выборе оптимальной программы управления спуском с орбиты, "
     "обеспечивающей максимальный боковой маневр"},
    {"5.9", "Optimal bank program for minimum heat load",
     "Задача о выборе оптимальной программы управления спуском с орбиты, "
     "обеспечивающей минимальный приток тепловой энергии"},
    {"5.10", "Optimal lunar landing",
     "Задача о выборе оптимальной программы управления при посадке на Луну"},
};

static const ui_chapter chapters[] = {
    {1, "Launch vehicle: powered flight", "Выведение ракеты-носителя на околоземную орбиту", ch1,
     N(ch1)},
    {2, "Orbits, ground tracks and manoeuvres", "Движение космических аппаратов", ch2, N(ch2)},
    {3, "Navigation", "Основы космической навигации", ch3, N(ch3)},
    {4, "Atmospheric entry", "Вход в атмосферу и посадка", ch4, N(ch4)},
    {5, "Optimal control", "Оптимизация траекторий движения ЛА", ch5, N(ch5)},
};

const ui_chapter *ui_book_chapters(size_t *count)
{
    *count = N(chapters);
    return chapters;
}

const ui_chapter *ui_book_chapter(int n)
{
    return n >= 1 && n <= (int)N(chapters) ? &chapters[n - 1] : NULL;
}

const ui_section *ui_book_section(const ui_chapter *ch, const char *num)
{
    for (size_t i = 0; num && i < ch->nsections; i++)
        if (strcmp(ch->sections[i].num, num) == 0)
            return &ch->sections[i];
    return NULL;
}

/* The section a problem belongs to: its `section` itself, or the first
 * section number of a range or list ("1.1-1.2" -> 1.1). */
static const ui_section *section_of(const ui_chapter *ch, const char *num)
{
    char lead[16];
    size_t n = 0;
    const ui_section *s = ui_book_section(ch, num);
    if (s || !num)
        return s;
    while (n + 1 < sizeof lead && ((num[n] >= '0' && num[n] <= '9') || num[n] == '.'))
        lead[n] = num[n], n++;
    lead[n] = '\0';
    return n ? ui_book_section(ch, lead) : NULL;
}

int ui_book_holds(const ui_chapter *ch, const ui_section *s, const tl_problem *p)
{
    return p->chapter == ch->num && section_of(ch, p->section) == s;
}
