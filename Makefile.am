ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir) -DPKGDATADIR='"$(pkgdatadir)"'
AM_CFLAGS = -std=c99 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)

# The model: pure C99 on <math.h>, no I/O, no curses, no readline.
noinst_LIBRARIES = model/libmodel.a
model_libmodel_a_SOURCES = \
	model/model.h

# Everything that talks to a person.
bin_PROGRAMS = steerlab
TUI_CORE_SRC = \
	tui/main.c tui/session.c tui/session.h tui/cmd.c tui/cmd.h \
	tui/cmd-expect.c tui/cmd-help.c tui/cmd-law.c tui/cmd-preset.c \
	tui/cmd-quit.c tui/cmd-set.c tui/cmd-show.c \
	tui/param.c tui/param.h tui/units.c tui/units.h tui/fmt.c tui/fmt.h \
	tui/readout.c tui/readout.h tui/lawtext.c tui/lawtext.h \
	tui/repl.c tui/repl.h tui/batch.c tui/batch.h \
	tui/out.c tui/out.h tui/util.c tui/util.h
TUI_PLOT_SRC = \
	tui/plot.h
TUI_SCREEN_SRC = \
	tui/screen.c tui/screen.h tui/screen-cmdline.c tui/crt.c tui/crt.h \
	tui/view.h tui/view-panel.c tui/view-readout.c tui/view-plot.c \
	tui/view-narr.c
TUI_LESSON_SRC = \
	tui/lesson.c tui/lesson.h
TUI_STATE_SRC = \
	tui/cmd-save.c tui/policy.c tui/policy.h tui/signals.c tui/signals.h \
	tui/statefile.c tui/statefile.h
steerlab_SOURCES = $(TUI_CORE_SRC) $(TUI_PLOT_SRC) $(TUI_SCREEN_SRC) \
	$(TUI_LESSON_SRC) $(TUI_STATE_SRC)
steerlab_CFLAGS = $(AM_CFLAGS) $(CURSES_CFLAGS) $(READLINE_CFLAGS)
steerlab_LDADD = model/libmodel.a $(CURSES_LIBS) $(READLINE_LIBS) -lm

# Lessons are package data.
dist_pkgdata_DATA =

# Tests: TAP throughout.
MODEL_TESTS =
TUI_TESTS =
SCREEN_TESTS =
LESSON_TESTS =
STATE_TESTS =
check_PROGRAMS =
TESTS = $(MODEL_TESTS) $(TUI_TESTS) $(SCREEN_TESTS) $(LESSON_TESTS) $(STATE_TESTS)
EXTRA_DIST = autogen.sh tests/tap.h tests/lib.sh
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	STEERLAB='$(abs_top_builddir)/steerlab'; export STEERLAB; \
	srcdir='$(abs_top_srcdir)'; export srcdir; \
	LESSONDIR='$(abs_top_srcdir)/lessons'; export LESSONDIR;
