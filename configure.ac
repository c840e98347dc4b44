AC_PREREQ([2.69])
AC_INIT([trajlab], [0.1.0], [], [trajlab])
AC_CONFIG_SRCDIR([src/engine/problem.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AC_PROG_RANLIB
AM_PROG_AR
AC_REQUIRE_AUX_FILE([tap-driver.sh])
PKG_PROG_PKG_CONFIG

dnl Each missing library names the Debian 12 package that provides it.
AC_DEFUN([TL_NEED], [AC_MSG_ERROR([$1 not found: install the Debian package $2 (or run tools/bootstrap)])])

AC_SEARCH_LIBS([cos], [m], [], [TL_NEED([libm], [libc6-dev])])
dnl run --variant all and key: a pool of threads (in glibc itself since 2.34)
AC_SEARCH_LIBS([pthread_create], [pthread], [], [TL_NEED([POSIX threads], [libc6-dev])])

dnl SUNDIALS 6.4 has no pkg-config files in Debian 12: header and library checks.
AC_CHECK_HEADERS([cvode/cvode.h nvector/nvector_serial.h sunmatrix/sunmatrix_dense.h sunlinsol/sunlinsol_dense.h kinsol/kinsol.h],
                 [], [TL_NEED([SUNDIALS header $ac_header], [libsundials-dev])])
AC_SEARCH_LIBS([CVodeCreate], [sundials_cvode], [], [TL_NEED([SUNDIALS CVODE library], [libsundials-dev])])
AC_SEARCH_LIBS([KINCreate], [sundials_kinsol], [], [TL_NEED([SUNDIALS KINSOL library], [libsundials-dev])])
AC_SEARCH_LIBS([N_VNew_Serial], [sundials_nvecserial], [], [TL_NEED([SUNDIALS serial vector library], [libsundials-dev])])
AC_SEARCH_LIBS([SUNDenseMatrix], [sundials_sunmatrixdense], [], [TL_NEED([SUNDIALS dense matrix library], [libsundials-dev])])
AC_SEARCH_LIBS([SUNLinSol_Dense], [sundials_sunlinsoldense], [], [TL_NEED([SUNDIALS dense solver library], [libsundials-dev])])
dnl SUNDIALS 7 moved SUNContext and the logger into libsundials_core.
AC_SEARCH_LIBS([SUNContext_Create], [sundials_core sundials_generic], [], [])

PKG_CHECK_MODULES([NCURSES], [ncursesw menuw formw], [], [TL_NEED([ncursesw, menuw and formw], [libncurses-dev])])
PKG_CHECK_MODULES([CAIRO], [cairo], [], [TL_NEED([cairo], [libcairo2-dev])])
PKG_CHECK_MODULES([PANGO], [pangocairo], [], [TL_NEED([pangocairo], [libpango1.0-dev])])
PKG_CHECK_MODULES([PNG], [libpng], [], [TL_NEED([libpng], [libpng-dev])])
PKG_CHECK_MODULES([FONTCONFIG], [fontconfig], [], [TL_NEED([fontconfig], [libfontconfig-dev])])
dnl gettext: the catalogue is built by msgfmt, `make update-po` extracts
dnl the messages (xgettext) and merges po/ru.po (msgmerge).
AC_PATH_PROG([MSGFMT], [msgfmt])
AC_PATH_PROG([XGETTEXT], [xgettext])
AC_PATH_PROG([MSGMERGE], [msgmerge])
AS_IF([test -z "$MSGFMT" || test -z "$XGETTEXT" || test -z "$MSGMERGE"],
      [TL_NEED([msgfmt, xgettext and msgmerge], [gettext])])

PKG_CHECK_MODULES([CHECK], [check >= 0.11], [], [TL_NEED([the Check unit-test framework], [check])])

AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors, with -Wshadow -Wmissing-prototypes -Wstrict-prototypes -Wwrite-strings -Wcast-qual])],
  [], [enable_werror=no])
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with -fsanitize=address,undefined])],
  [], [enable_sanitizers=no])

AC_ARG_ENABLE([fuzz],
  [AS_HELP_STRING([--enable-fuzz],
    [build the libFuzzer targets of tests/fuzz (needs clang: ./configure --enable-fuzz CC=clang)])],
  [], [enable_fuzz=no])

TL_CFLAGS="-std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wpedantic"
TL_LDFLAGS=""
dnl The werror build (CI's, distcheck's) also refuses shadowed names,
dnl functions without prototypes and casts that drop const.
AS_IF([test "x$enable_werror" = xyes],
      [TL_CFLAGS="$TL_CFLAGS -Wshadow -Wmissing-prototypes -Wstrict-prototypes -Wwrite-strings -Wcast-qual -Werror"])
AS_IF([test "x$enable_sanitizers" = xyes],
      [TL_CFLAGS="$TL_CFLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
       TL_LDFLAGS="-fsanitize=address,undefined"])
AS_IF([test "x$enable_fuzz" = xyes], [
  tl_save_CFLAGS=$CFLAGS
  CFLAGS="$CFLAGS -fsanitize=fuzzer"
  AC_MSG_CHECKING([whether $CC links libFuzzer targets])
  AC_LINK_IFELSE([AC_LANG_SOURCE([[#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { (void)data; (void)size; return 0; }
]])],
    [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no])
     AC_MSG_ERROR([--enable-fuzz needs clang with libFuzzer: install the Debian package clang and run ./configure --enable-fuzz CC=clang])])
  CFLAGS=$tl_save_CFLAGS
  TL_CFLAGS="$TL_CFLAGS -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  TL_LDFLAGS="-fsanitize=address,undefined"])
AM_CONDITIONAL([TL_FUZZ], [test "x$enable_fuzz" = xyes])
AC_SUBST([TL_CFLAGS])
AC_SUBST([TL_LDFLAGS])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
