# trajlab: one non-recursive Makefile. Each area keeps its file lists in a
# fragment next to its sources; this file ties them together.
ACLOCAL_AMFLAGS = -I m4
ARFLAGS = cr
AM_DISTCHECK_CONFIGURE_FLAGS = --enable-werror

AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_srcdir)/src/engine -DTL_DATADIR='"$(pkgdatadir)"'
# Programs (tests, tools, benchmarks) see the headers of Check, cairo and
# libpng; the engine's libraries are compiled with ENGINE_CFLAGS only, so
# that no engine file can include them.
ENGINE_CFLAGS = $(TL_CFLAGS)
AM_CFLAGS = $(TL_CFLAGS) $(CHECK_CFLAGS) $(CAIRO_CFLAGS) $(PNG_CFLAGS) $(FONTCONFIG_CFLAGS)
AM_LDFLAGS = $(TL_LDFLAGS)

# The engine's libraries, in link order: tests/test_engine_pure.sh checks
# each of them (TESTS_ENVIRONMENT passes this list), the fuzz targets and
# every test link them. A new engine library is one more word here.
ENGINE_LIBS = libtlproblems.a libtloptim.a libtlmodels.a libtlode.a libtlcore.a libtlbase.a
# Everything but the interface, in link order.
ALL_LIBS = libtlapp.a libtlrender.a libtlio.a $(ENGINE_LIBS) \
	$(PANGO_LIBS) $(CAIRO_LIBS) $(PNG_LIBS) $(FONTCONFIG_LIBS) $(LIBS)
# Every program links these unless it says otherwise: a test is one line,
# `TESTS_C += tests/test_x` (sources: tests/test_x.c).
LDADD = $(ALL_LIBS) $(CHECK_LIBS)
# (the names the fragments used before the shared LDADD)
TEST_LIBS = $(CHECK_LIBS)
TEST_CFLAGS = $(AM_CFLAGS)

bin_PROGRAMS =
noinst_LIBRARIES =
# Check suites (one line each: TESTS_C += tests/test_x) and shell tests
# (TESTS_SH += tests/test_x.sh, distributed).
TESTS_C =
TESTS_SH =
check_PROGRAMS = $(TESTS_C)
noinst_PROGRAMS =
EXTRA_PROGRAMS =
BENCHES =
TESTS = $(TESTS_C) $(TESTS_SH)
EXTRA_DIST =
CLEANFILES =
dist_pkgdata_DATA =
nobase_dist_pkgdata_DATA =

# Every test speaks TAP, so the harness counts each check, not each program.
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
# Check's per-case timeouts guard against hangs, not slowness: a loaded CI
# runner or a sanitizer build gets three times as long.
TESTS_ENVIRONMENT = TRAJLAB_DATA='$(abs_top_srcdir)/share'; export TRAJLAB_DATA; \
	top_srcdir='$(abs_top_srcdir)'; export top_srcdir; \
	top_builddir='$(abs_top_builddir)'; export top_builddir; \
	CK_TAP_LOG_FILE_NAME=-; export CK_TAP_LOG_FILE_NAME; \
	LSAN_OPTIONS='suppressions=$(abs_top_srcdir)/tests/lsan.supp:print_suppressions=0'; export LSAN_OPTIONS; \
	LC_ALL=C.UTF-8; export LC_ALL; \
	ENGINE_LIBS='$(ENGINE_LIBS)'; export ENGINE_LIBS; \
	CK_TIMEOUT_MULTIPLIER=$${CK_TIMEOUT_MULTIPLIER:-3}; export CK_TIMEOUT_MULTIPLIER;

include $(srcdir)/src/engine/base.am
include $(srcdir)/src/engine/core.am
include $(srcdir)/src/engine/ode.am
include $(srcdir)/src/engine/models/models.am
include $(srcdir)/src/engine/optim/optim.am
include $(srcdir)/src/engine/problems.am
include $(srcdir)/src/engine/problems/ch1.am
include $(srcdir)/src/engine/problems/ch2.am
include $(srcdir)/src/engine/problems/ch3.am
include $(srcdir)/src/engine/problems/ch4.am
include $(srcdir)/src/engine/problems/ch5_pontryagin.am
include $(srcdir)/src/engine/problems/ch5_optascent.am
include $(srcdir)/src/engine/problems/ch5_rendezvous.am
include $(srcdir)/src/engine/problems/ch5_crossrange.am
include $(srcdir)/src/engine/problems/ch5_minheat.am
include $(srcdir)/src/engine/problems/ch5_lunar.am
include $(srcdir)/src/io/io.am
include $(srcdir)/src/app/app.am
include $(srcdir)/src/render/render.am
include $(srcdir)/src/ui/ui.am
include $(srcdir)/src/cli/cli.am
include $(srcdir)/share/help/help.am
include $(srcdir)/tests/tests.am
include $(srcdir)/tests/fuzz/fuzz.am
include $(srcdir)/po/po.am
include $(srcdir)/bench/bench.am

EXTRA_DIST += tools/bootstrap tools/test tests/tap.sh tests/cli_lib.sh tests/check_tap.h tests/problem_test.h \
	tests/l10n_util.h tests/render_fixtures.h tests/render_test_util.h tests/lsan.supp \
	tests/fuzz/run tests/fuzz/corpus README.md .ci/run doc $(TESTS_SH)
dist_man_MANS = man/trajlab.1

# Data: variant tables and the coastline outline, installed under pkgdatadir.
variantsdir = $(pkgdatadir)/variants
dist_variants_DATA = share/variants/groundtrack.csv share/variants/ascent.csv \
	share/variants/transfer.csv share/variants/navigation.csv \
	share/variants/navigation_construction.csv share/variants/entry.csv
mapsdir = $(pkgdatadir)/maps
dist_maps_DATA = share/maps/ne_110m_land_outlines.txt

# make installcheck (and so make distcheck): the installed binary finds its
# installed data without TRAJLAB_DATA, and the man page is there.
installcheck-local:
	test -f '$(DESTDIR)$(man1dir)/trajlab.1'
	test -f '$(DESTDIR)$(variantsdir)/groundtrack.csv'
	test -f '$(DESTDIR)$(mapsdir)/ne_110m_land_outlines.txt'
	test -f '$(DESTDIR)$(helpdir)/entry.ru.txt'
	env -u TRAJLAB_DATA '$(DESTDIR)$(bindir)/trajlab' help entry | grep -q '^What is computed$$'
	env -u TRAJLAB_DATA '$(DESTDIR)$(bindir)/trajlab' --help | grep -q -- '$(pkgdatadir)'
	d=`mktemp -d` && env -u TRAJLAB_DATA '$(DESTDIR)$(bindir)/trajlab' run groundtrack --variant 3 --out "$$d" >/dev/null && \
	  test -s "$$d/groundtrack-v3-map.png" && rm -rf "$$d"
