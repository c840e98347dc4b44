/* trajlab: the list of problems, in the book's order. One line a problem:
 * TL_PROBLEM(id) for `const tl_problem tl_problem_<id>` defined in
 * src/engine/problems/<id>.c. The registry, the tests that run every
 * problem and the documentation's checklist read this list only. */
TL_PROBLEM(ascent)
TL_PROBLEM(frames)
TL_PROBLEM(sidereal)
TL_PROBLEM(tsiolkovsky)
TL_PROBLEM(groundtrack)
TL_PROBLEM(transfer)
TL_PROBLEM(hohmann)
TL_PROBLEM(planechange)
TL_PROBLEM(libration)
TL_PROBLEM(threebody)
TL_PROBLEM(lsqpoly)
TL_PROBLEM(trilateration)
TL_PROBLEM(numdiff)
TL_PROBLEM(deorbit)
TL_PROBLEM(entry)
TL_PROBLEM(entry2d)
TL_PROBLEM(entryranges)
