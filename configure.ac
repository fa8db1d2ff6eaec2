# Process this file with autoconf to produce a configure script.
AC_PREREQ([2.69])
AC_INIT([steerlab], [0.1.0], [], [steerlab])
AC_CONFIG_SRCDIR([model/model.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([-Wall -Werror foreign subdir-objects 1.14])
AM_SILENT_RULES([yes])
AC_REQUIRE_AUX_FILE([tap-driver.sh])

AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AC_PROG_AWK
AC_PROG_RANLIB
AM_PROG_AR
PKG_PROG_PKG_CONFIG
AC_SEARCH_LIBS([sqrt], [m])

AC_CHECK_FUNCS([fsync nl_langinfo])

dnl The spool box and the group of its set-group-ID helper, fixed at
dnl build time (Makefile.am, tui/lab/handin-helper.h); SPOOLTEST is
dnl where the suite, as root, sets up a spool of this build tree's own.
AC_ARG_WITH([handin-spool],
	[AS_HELP_STRING([--with-handin-spool=DIR],
		[the spool box steerlab-handin writes into [LOCALSTATEDIR/spool/steerlab]])],
	[HANDIN_SPOOL=$withval], [HANDIN_SPOOL='${localstatedir}/spool/steerlab'])
AC_ARG_WITH([handin-group],
	[AS_HELP_STRING([--with-handin-group=NAME],
		[the group steerlab-handin is set-group-ID to [steerlab]])],
	[HANDIN_GROUP=$withval], [HANDIN_GROUP=steerlab])
AC_SUBST([HANDIN_SPOOL])
AC_SUBST([HANDIN_GROUP])
SPOOLTEST=/tmp/steerlab-spooltest-`pwd | cksum | cut -d' ' -f1`
AC_SUBST([SPOOLTEST])
AC_CHECK_HEADERS([langinfo.h])

dnl ncursesw: pkg-config first, then a plain link search. A user's
dnl CURSES_CFLAGS / CURSES_LIBS win over both.
AC_ARG_VAR([CURSES_CFLAGS], [C compiler flags for ncursesw, overriding detection])
AC_ARG_VAR([CURSES_LIBS], [linker flags for ncursesw, overriding detection])
have_curses=no
AS_IF([test -n "$CURSES_LIBS"], [have_curses=yes], [
	PKG_CHECK_MODULES([CURSES], [ncursesw], [have_curses=yes], [
		save_LIBS=$LIBS
		LIBS=
		AC_SEARCH_LIBS([initscr], [ncursesw], [have_curses=yes])
		AC_SEARCH_LIBS([keypad], [tinfow tinfo])
		CURSES_LIBS=$LIBS
		LIBS=$save_LIBS
	])
])
AS_IF([test "x$have_curses" != xyes],
	[AC_MSG_ERROR([ncursesw not found: install libncurses-dev (Debian, Ubuntu), ncurses-devel (Fedora) or ncurses (Homebrew: then add its lib/pkgconfig to PKG_CONFIG_PATH), or set CURSES_CFLAGS and CURSES_LIBS])])
save_CPPFLAGS=$CPPFLAGS
CPPFLAGS="$CPPFLAGS $CURSES_CFLAGS"
AC_CHECK_HEADERS([ncursesw/curses.h ncurses.h curses.h], [break])
CPPFLAGS=$save_CPPFLAGS

dnl GNU readline: pkg-config first, then a link search with a terminfo provider.
AC_ARG_VAR([READLINE_CFLAGS], [C compiler flags for readline, overriding detection])
AC_ARG_VAR([READLINE_LIBS], [linker flags for readline, overriding detection])
have_readline=no
AS_IF([test -n "$READLINE_LIBS"], [have_readline=yes], [
	PKG_CHECK_MODULES([READLINE], [readline], [have_readline=yes], [
		save_LIBS=$LIBS
		LIBS=
		AC_SEARCH_LIBS([tgetent], [tinfo ncursesw])
		AC_SEARCH_LIBS([readline], [readline], [have_readline=yes])
		READLINE_LIBS=$LIBS
		LIBS=$save_LIBS
	])
])
AS_IF([test "x$have_readline" != xyes],
	[AC_MSG_ERROR([GNU readline not found: install libreadline-dev (Debian, Ubuntu), readline-devel (Fedora) or readline (Homebrew: then add its lib/pkgconfig to PKG_CONFIG_PATH), or set READLINE_CFLAGS and READLINE_LIBS])])

dnl Optional builds.
AC_ARG_ENABLE([werror],
	[AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
	[], [enable_werror=no])
AC_ARG_ENABLE([sanitizers],
	[AS_HELP_STRING([--enable-sanitizers], [build everything with ASan and UBSan])],
	[], [enable_sanitizers=no])
AC_ARG_ENABLE([fuzzing],
	[AS_HELP_STRING([--enable-fuzzing], [build the libFuzzer harnesses (needs clang)])],
	[], [enable_fuzzing=no])
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wno-format-nonliteral"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
SAN_CFLAGS=
AS_IF([test "x$enable_sanitizers" = xyes],
	[SAN_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"])
AC_SUBST([WARN_CFLAGS])
AC_SUBST([SAN_CFLAGS])
AM_CONDITIONAL([FUZZING], [test "x$enable_fuzzing" = xyes])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
