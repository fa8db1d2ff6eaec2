ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir) -DLESSONDIR='"$(lessondir)"' \
	-DSTEERLAB_SRCDIR='"$(abs_top_srcdir)"'
AM_CFLAGS = -std=c99 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)

# ar's default "cru" makes GNU ar say "'u' modifier ignored" on every build.
ARFLAGS = cr

# The model: pure C99 on <math.h>, no I/O, no curses, no readline.
noinst_LIBRARIES = model/libmodel.a
model_libmodel_a_SOURCES = \
	model/model.h model/model_int.h model/veh.c model/sys.c model/law.c \
	model/resp.c model/freq.c model/mdl.c model/vtest.c \
	model/preset.c model/num.c model/drive.c model/locus.c \
	model/course.c model/tyre.c model/ode.c model/nldrive.c \
	model/driver.c model/nlstep.c

# Everything that talks to a person.
bin_PROGRAMS = steerlab
TUI_CORE_SRC = \
	tui/main.c tui/session.c tui/session.h tui/cmd.c tui/cmd.h \
	tui/cmd-expect.c tui/cmd-help.c tui/cmd-law.c tui/cmd-preset.c \
	tui/cmd-quit.c tui/cmd-set.c tui/cmd-show.c \
	tui/param.c tui/param.h tui/units.c tui/units.h tui/fmt.c tui/fmt.h \
	tui/readout.c tui/readout.h tui/lawtext.c tui/lawtext.h \
	tui/repl.c tui/repl.h tui/complete.c tui/complete.h \
	tui/batch.c tui/batch.h \
	tui/out.c tui/out.h tui/util.c tui/util.h \
	tui/dataset.c tui/dataset.h tui/cmd-step.c tui/cmd-sweep.c tui/cmd-test.c \
	tui/cmd-freq.c tui/cmd-handling.c tui/cmd-export.c tui/export.h tui/export-octave.c tui/export-drive.c \
	tui/manoeuvre.c tui/manoeuvre.h tui/cmd-drive.c tui/cmd-car.c \
	tui/course.c tui/course.h tui/cmd-course.c \
	tui/locus.c tui/locus.h tui/cmd-locus.c \
	tui/lessonname.c tui/lessonname.h \
	tui/pin.c tui/pin.h tui/cmd-pin.c
TUI_PLOT_SRC = \
	tui/plot.c tui/plot-draw.c tui/plot.h tui/plot-int.h tui/plot-poly.c
TUI_SCREEN_SRC = \
	tui/screen.h tui/crt.c tui/crt.h \
	tui/screen/screen.c tui/screen/keys.c tui/screen/keys.h \
	tui/screen/play.c tui/screen/play.h \
	tui/screen/core.c tui/screen/core.h \
	tui/screen/cmdline.c tui/screen/cmdline.h \
	tui/screen/view.h tui/screen/view-panel.c tui/screen/view-readout.c \
	tui/screen/view-plot.c tui/screen/view-bode.c tui/screen/view-narr.c \
	tui/screen/view-locus.c tui/screen/view-handling.c \
	tui/screen/view-car.c tui/screen/view-course.c
TUI_LESSON_SRC = \
	tui/lesson/lesson.c tui/lesson/lesson.h tui/lesson/lesson-int.h \
	tui/lesson/lesson-parse.c tui/lesson/lesson-parse.h \
	tui/lesson/lesson-dir.c tui/lesson/lesson-expr.c tui/lesson/lesson-dim.c \
	tui/lesson/lesson-func.c tui/lesson/lesson-eval.c \
	tui/lesson/lesson-text.c tui/lesson/lesson-play.c \
	tui/lesson/lesson-grade.c tui/lesson/lesson-check.c \
	tui/lesson/lesson-player.c \
	tui/lesson/cmd-lesson.c tui/lesson/cmd-answer.c
TUI_STATE_SRC = \
	tui/cmd-save.c tui/policy.c tui/policy.h tui/signals.c tui/signals.h \
	tui/statefile.c tui/statefile-io.c tui/statefile.h
TUI_HANDIN_SRC = \
	tui/lab/record.c tui/lab/record.h tui/lab/cmd-record.c \
	tui/lab/report.c tui/lab/report.h tui/lab/cmd-report.c \
	tui/lab/progress.c tui/lab/progress-time.c tui/lab/progress-sum.c \
	tui/lab/progress.h \
	tui/lab/handin.c tui/lab/handin.h tui/cmd-handin.c \
	tui/lab/handin-check.c tui/lab/handin-helper.h \
	tui/lab/class.c tui/lab/class.h tui/lab/class-int.h \
	tui/lab/class-read.c tui/lab/class-grade.c tui/lab/sha256.c \
	tui/lab/sha256.h
# All of steerlab but the one file built with the spool box's paths is
# a library, so that the suite links a steerlab with paths of its own.
STEERLAB_LIB_SRC = $(TUI_CORE_SRC) $(TUI_PLOT_SRC) $(TUI_SCREEN_SRC) \
	$(TUI_LESSON_SRC) $(TUI_STATE_SRC) $(TUI_HANDIN_SRC)
noinst_LIBRARIES += tui/libsteerlab.a
tui_libsteerlab_a_SOURCES = $(STEERLAB_LIB_SRC)
tui_libsteerlab_a_CFLAGS = $(AM_CFLAGS) $(CURSES_CFLAGS) $(READLINE_CFLAGS)
STEERLAB_LDADD = tui/libsteerlab.a model/libmodel.a $(CURSES_LIBS) \
	$(READLINE_LIBS) -lm
steerlab_SOURCES = tui/lab/handin-spool.c
steerlab_CPPFLAGS = $(AM_CPPFLAGS) $(HANDIN_PATHS)
steerlab_LDADD = $(STEERLAB_LDADD)

# The spool box's set-group-ID helper (tui/lab/steerlab-handin.c).  Its
# path and the box's are fixed here, for steerlab and the helper alike;
# make install run as root makes it set-group-ID to HANDIN_GROUP and the
# box root's and that group's, mode 1770, and says how otherwise.
HANDIN_HELPER = $(pkglibexecdir)/steerlab-handin
HANDIN_PATHS = -DHANDIN_SPOOL='"$(HANDIN_SPOOL)"' \
	-DHANDIN_HELPER='"$(HANDIN_HELPER)"' -DHANDIN_GROUP='"$(HANDIN_GROUP)"'
pkglibexec_PROGRAMS = steerlab-handin
steerlab_handin_SOURCES = tui/lab/steerlab-handin.c tui/lab/handin-check.c \
	tui/lab/handin-helper.h
steerlab_handin_CPPFLAGS = $(AM_CPPFLAGS) $(HANDIN_PATHS)
install-exec-hook:
	@h='$(DESTDIR)$(HANDIN_HELPER)'; \
	if test -z '$(DESTDIR)' && test "`id -u`" = 0; then \
		getent group '$(HANDIN_GROUP)' >/dev/null || \
		    groupadd --system '$(HANDIN_GROUP)' || exit 1; \
		chgrp '$(HANDIN_GROUP)' "$$h" && chmod 2755 "$$h" && \
		    install -d -o root -g '$(HANDIN_GROUP)' -m 1770 \
		    '$(HANDIN_SPOOL)' || exit 1; \
		echo "$$h: set-group-ID $(HANDIN_GROUP); spool box" \
		    "$(HANDIN_SPOOL): root:$(HANDIN_GROUP), mode 1770"; \
	else \
		echo "$$h is installed, not set-group-ID (not root, or" \
		    "DESTDIR is set).  For the spool box, as root:"; \
		echo "  groupadd --system $(HANDIN_GROUP)"; \
		echo "  chgrp $(HANDIN_GROUP) $(HANDIN_HELPER)"; \
		echo "  chmod 2755 $(HANDIN_HELPER)"; \
		echo "  install -d -o root -g $(HANDIN_GROUP) -m 1770" \
		    "$(HANDIN_SPOOL)"; \
	fi

# Lessons are package data, in a directory of their own.
lessondir = $(pkgdatadir)/lessons
dist_lesson_DATA = \
	lessons/00-lessons.lesson \
	lessons/01-model.lesson \
	lessons/02-motion.lesson \
	lessons/03-understeer.lesson \
	lessons/04-tests.lesson \
	lessons/05-fourwheel.lesson \
	lessons/06-speeds.lesson \
	lessons/07-response-time.lesson \
	lessons/08-figures.lesson \
	lessons/09-feedforward.lesson \
	lessons/10-phase-lag.lesson \
	lessons/11-delay.lesson \
	lessons/12-feedback.lesson \
	lessons/13-manoeuvres.lesson \
	lessons/14-poles.lesson \
	lessons/15-limit.lesson \
	lessons/16-driver.lesson

# Tests: TAP throughout.
MODEL_TESTS = tests/test_model tests/test_resp tests/test_validate \
	tests/test_drive tests/test_locus tests/test_course tests/test_tyre \
	tests/test_driver \
	tests/test_nlstep \
	tests/layers.sh tests/style.sh
PLOT_TESTS = tests/test_plot tests/test_tables tests/test_expr \
	tests/test_lessonunits
TUI_TESTS = \
	tests/cli-step.sh tests/cli-sweep.sh tests/cli-test.sh \
	tests/cli-export.sh tests/cli-freq.sh \
	tests/cli-core.sh tests/cli-numbers.sh tests/cli-man.sh \
	tests/cli-beyond.sh tests/cli-edges.sh tests/cli-octave.sh tests/cli-octave-drive.sh tests/cli-drive.sh \
	tests/cli-locus.sh tests/cli-tyre.sh tests/cli-handling.sh \
	tests/cli-tyre-car.sh \
	tests/cli-course.sh tests/cli-ylim.sh tests/cli-pin.sh tests/cli-rows.sh
SCREEN_TESTS = tests/tui-screen.sh tests/tui-ascii.sh tests/tui-terms.sh \
	tests/tui-signals.sh \
	tests/tui-bode.sh tests/tui-locus.sh tests/tui-car.sh tests/tui-course.sh tests/repl-tty.sh tests/tui-class.sh \
	tests/tui-lesson.sh tests/tui-keys.sh tests/tui-start.sh \
	tests/tui-plots.sh tests/server-tty.sh tests/tui-popup-text.sh \
	tests/tui-answer.sh tests/tui-narration.sh tests/tui-lesson-walk.sh \
	tests/tui-prompt.sh tests/tui-fold.sh tests/tui-curves.sh tests/tui-hint.sh \
	tests/tui-lists.sh tests/tui-tyre.sh tests/tui-trap.sh \
	tests/tui-live-hint.sh
LESSON_TESTS = tests/lessons.sh tests/lesson-coverage.sh tests/lesson-format.sh \
	tests/lesson-course.sh \
	tests/lesson-questions.sh tests/lesson-labs.sh tests/lesson-values.sh \
	tests/lesson-text.sh tests/lesson-early.sh tests/lesson-record.sh \
	tests/lesson-readme.sh tests/lesson-goal.sh tests/lesson-beyond.sh
STATE_TESTS = tests/state-file.sh tests/state-atomic.sh tests/restricted.sh \
	tests/badinput.sh tests/signals.sh tests/load.sh \
	tests/record.sh tests/report.sh tests/progress.sh tests/handin.sh \
	tests/server.sh tests/ssh-lab.sh tests/class.sh tests/grade.sh \
	tests/changed.sh \
	tests/install.sh
ADMIN_TESTS = tests/lab-setup.sh
check_PROGRAMS = tests/test_model tests/test_resp tests/test_validate \
	tests/test_drive tests/test_locus tests/test_course tests/test_driver \
	tests/test_plot tests/test_tables tests/test_expr tests/test_tyre \
	tests/test_lessonunits \
	tests/test_nlstep \
	tests/steerlab-spool \
	tests/steerlab-handin-spool
# A steerlab and a helper whose spool lies in SPOOLTEST, a directory of
# /tmp for this build tree, that tests/handin.sh sets up as root.
SPOOLTEST_PATHS = -DHANDIN_SPOOL='"$(SPOOLTEST)/box"' \
	-DHANDIN_HELPER='"$(SPOOLTEST)/steerlab-handin"' \
	-DHANDIN_GROUP='"steerlab-test"'
tests_steerlab_spool_SOURCES = tui/lab/handin-spool.c
tests_steerlab_spool_CPPFLAGS = $(AM_CPPFLAGS) $(SPOOLTEST_PATHS)
tests_steerlab_spool_LDADD = $(STEERLAB_LDADD)
tests_steerlab_handin_spool_SOURCES = tui/lab/steerlab-handin.c \
	tui/lab/handin-check.c
tests_steerlab_handin_spool_CPPFLAGS = $(AM_CPPFLAGS) $(SPOOLTEST_PATHS)
tests_test_model_SOURCES = tests/test_model.c tests/fixture.h tests/tap.h
tests_test_model_LDADD = model/libmodel.a -lm
tests_test_resp_SOURCES = tests/test_resp.c tests/fixture.h tests/tap.h
tests_test_resp_LDADD = model/libmodel.a -lm
tests_test_validate_SOURCES = tests/test_validate.c tests/fixture.h \
	tests/tap.h
tests_test_validate_LDADD = model/libmodel.a -lm
tests_test_drive_SOURCES = tests/test_drive.c tests/fixture.h tests/tap.h
tests_test_drive_LDADD = model/libmodel.a -lm
tests_test_locus_SOURCES = tests/test_locus.c tests/fixture.h tests/tap.h
tests_test_locus_LDADD = model/libmodel.a -lm
tests_test_course_SOURCES = tests/test_course.c tests/fixture.h tests/tap.h
tests_test_course_LDADD = model/libmodel.a -lm
tests_test_driver_SOURCES = tests/test_driver.c tests/fixture.h tests/tap.h
tests_test_driver_LDADD = model/libmodel.a -lm
tests_test_tyre_SOURCES = tests/test_tyre.c tests/fixture.h tests/tap.h
tests_test_tyre_LDADD = model/libmodel.a -lm
tests_test_nlstep_SOURCES = tests/test_nlstep.c tests/fixture.h tests/tap.h
tests_test_nlstep_LDADD = model/libmodel.a -lm
tests_test_plot_SOURCES = tests/test_plot.c tests/tap.h \
	tui/plot.c tui/plot-draw.c tui/plot.h tui/plot-int.h \
	tui/util.c tui/util.h
tests_test_plot_LDADD = -lm
EXTRA_tests_test_plot_SOURCES = tests/golden/plot-step-ascii.txt
# The tables a contributor adds rows to, walked row by row: the files
# that hold them and what those call, without the screen or readline.
tests_test_tables_SOURCES = tests/test_tables.c tests/tap.h \
	tui/param.c tui/param.h tui/readout.c tui/readout.h \
	tui/lawtext.c tui/lawtext.h tui/statefile.c tui/statefile-io.c \
	tui/statefile.h \
	tui/session.c tui/session.h tui/units.c tui/units.h \
	tui/fmt.c tui/fmt.h tui/policy.c tui/policy.h tui/util.c tui/util.h
tests_test_tables_LDADD = model/libmodel.a -lm
# The lesson expression language: its parser, names and functions, and
# evaluator, with the session they read.
tests_test_expr_SOURCES = tests/test_expr.c tests/tap.h \
	tui/lesson/lesson-expr.c tui/lesson/lesson-dim.c tui/lesson/lesson-func.c \
	tui/lesson/lesson-eval.c tui/lesson/lesson-int.h \
	tui/param.c tui/param.h tui/readout.c tui/readout.h \
	tui/lawtext.c tui/lawtext.h tui/statefile.c tui/statefile-io.c \
	tui/statefile.h \
	tui/session.c tui/session.h tui/units.c tui/units.h \
	tui/fmt.c tui/fmt.h tui/policy.c tui/policy.h tui/util.c tui/util.h \
	tui/out.c tui/out.h tui/signals.c tui/signals.h
tests_test_expr_LDADD = model/libmodel.a -lm
# Every value every shipped lesson shows, in a unit of its dimension.
tests_test_lessonunits_SOURCES = tests/test_lessonunits.c tests/tap.h \
	tui/lab/handin-spool.c
tests_test_lessonunits_CPPFLAGS = $(AM_CPPFLAGS) $(SPOOLTEST_PATHS)
tests_test_lessonunits_LDADD = $(STEERLAB_LDADD)
TESTS = $(MODEL_TESTS) $(PLOT_TESTS) $(TUI_TESTS) $(SCREEN_TESTS) $(LESSON_TESTS) $(STATE_TESTS) \
	$(ADMIN_TESTS)
EXTRA_DIST = README.md autogen.sh setup tests/tap.h tests/lib.sh \
	tests/questions.lesson tests/values.lesson \
	tests/tmux.sh tests/layers.sh tests/style.sh $(TUI_TESTS) $(SCREEN_TESTS) $(LESSON_TESTS) \
	$(STATE_TESTS) $(ADMIN_TESTS)
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	STEERLAB='$(abs_top_builddir)/steerlab'; export STEERLAB; \
	srcdir='$(abs_top_srcdir)'; export srcdir; \
	LESSONDIR='$(abs_top_srcdir)/lessons'; export LESSONDIR; \
	LAB_SETUP='$(abs_top_builddir)/admin/steerlab-lab-setup'; export LAB_SETUP; \
	SPOOLTEST='$(SPOOLTEST)'; export SPOOLTEST; \
	STEERLAB_SPOOL='$(abs_top_builddir)/tests/steerlab-spool'; \
	export STEERLAB_SPOOL; \
	STEERLAB_SPOOL_HELPER='$(abs_top_builddir)/tests/steerlab-handin-spool'; \
	export STEERLAB_SPOOL_HELPER;

# Benchmarks: built and run only by "make bench", never by make check.
EXTRA_PROGRAMS = bench/bench_model
bench_bench_model_SOURCES = bench/bench_model.c
bench_bench_model_LDADD = model/libmodel.a -lm
bench: bench/bench_model$(EXEEXT) steerlab$(EXEEXT)
	STEERLAB='$(abs_top_builddir)/steerlab$(EXEEXT)' \
	BENCH_MODEL='$(abs_top_builddir)/bench/bench_model$(EXEEXT)' \
	$(SHELL) $(top_srcdir)/bench/run.sh
.PHONY: bench
EXTRA_DIST += bench/run.sh bench/machine.sh bench/tui.sh \
	bench/compare-octave.sh bench/fig8_sweep.m

# libFuzzer harnesses: ./configure --enable-fuzzing CC=clang.  They link
# a library of every TUI source built with main() renamed (libFuzzer
# brings its own) and file writes compiled out (STEERLAB_FUZZING).
if FUZZING
FUZZ_CFLAGS = -fsanitize=fuzzer-no-link,address,undefined \
	-fno-omit-frame-pointer
FUZZ_LINK = -fsanitize=fuzzer,address,undefined
noinst_LIBRARIES += fuzz/libfuzztui.a
fuzz_libfuzztui_a_SOURCES = $(STEERLAB_LIB_SRC) tui/lab/handin-spool.c
fuzz_libfuzztui_a_CPPFLAGS = $(AM_CPPFLAGS) $(HANDIN_PATHS) -DSTEERLAB_FUZZING \
	-Dmain=steerlab_main
fuzz_libfuzztui_a_CFLAGS = $(AM_CFLAGS) -Wno-missing-prototypes \
	$(FUZZ_CFLAGS) $(CURSES_CFLAGS) $(READLINE_CFLAGS)
FUZZ_LDADD = fuzz/libfuzztui.a model/libmodel.a $(CURSES_LIBS) \
	$(READLINE_LIBS) -lm
noinst_PROGRAMS = fuzz/cmd_fuzzer fuzz/lesson_fuzzer fuzz/state_fuzzer \
	fuzz/handin_fuzzer
fuzz_handin_fuzzer_SOURCES = fuzz/handin_fuzzer.c tui/lab/handin-check.c
fuzz_handin_fuzzer_CFLAGS = $(AM_CFLAGS) $(FUZZ_CFLAGS)
fuzz_handin_fuzzer_LDFLAGS = $(FUZZ_LINK)
fuzz_cmd_fuzzer_SOURCES = fuzz/cmd_fuzzer.c
fuzz_cmd_fuzzer_CFLAGS = $(AM_CFLAGS) $(FUZZ_CFLAGS)
fuzz_cmd_fuzzer_LDFLAGS = $(FUZZ_LINK)
fuzz_cmd_fuzzer_LDADD = $(FUZZ_LDADD)
fuzz_lesson_fuzzer_SOURCES = fuzz/lesson_fuzzer.c
fuzz_lesson_fuzzer_CFLAGS = $(AM_CFLAGS) $(FUZZ_CFLAGS)
fuzz_lesson_fuzzer_LDFLAGS = $(FUZZ_LINK)
fuzz_lesson_fuzzer_LDADD = $(FUZZ_LDADD)
fuzz_state_fuzzer_SOURCES = fuzz/state_fuzzer.c
fuzz_state_fuzzer_CFLAGS = $(AM_CFLAGS) $(FUZZ_CFLAGS)
fuzz_state_fuzzer_LDFLAGS = $(FUZZ_LINK)
fuzz_state_fuzzer_LDADD = $(FUZZ_LDADD)
endif
EXTRA_DIST += fuzz/cmd.dict fuzz/lesson.dict fuzz/state.dict fuzz/corpus-cmd \
	fuzz/corpus-lesson fuzz/corpus-state fuzz/handin.dict fuzz/corpus-handin

# The manual page, with the version filled in; cli-man.sh checks it
# against the command table and the options.
man_MANS = doc/steerlab.1 doc/steerlab-lab-setup.8
EXTRA_DIST += doc/steerlab.1.in doc/steerlab-lab-setup.8.in
CLEANFILES = doc/steerlab.1 doc/steerlab-lab-setup.8
doc/steerlab.1: $(srcdir)/doc/steerlab.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) doc && \
	sed -e 's/[@]VERSION[@]/$(PACKAGE_VERSION)/g' \
	    -e 's|[@]PKGLIBEXECDIR[@]|$(pkglibexecdir)|g' \
	    -e 's|[@]HANDIN_SPOOL[@]|$(HANDIN_SPOOL)|g' \
	    $(srcdir)/doc/steerlab.1.in >$@

# The lab server's set-up tool, with the installed paths filled in.
sbin_SCRIPTS = admin/steerlab-lab-setup
EXTRA_DIST += admin/steerlab-lab-setup.in
CLEANFILES += admin/steerlab-lab-setup
lab_subst = sed -e 's|[@]VERSION[@]|$(PACKAGE_VERSION)|g' -e 's|[@]bindir[@]|$(bindir)|g' \
	-e 's|[@]localstatedir[@]|$(localstatedir)|g' \
	-e 's|[@]HANDIN_SPOOL[@]|$(HANDIN_SPOOL)|g' \
	-e 's|[@]HANDIN_HELPER[@]|$(HANDIN_HELPER)|g' \
	-e 's|[@]HANDIN_GROUP[@]|$(HANDIN_GROUP)|g'
admin/steerlab-lab-setup: $(srcdir)/admin/steerlab-lab-setup.in Makefile
	$(AM_V_GEN)$(MKDIR_P) admin && \
	$(lab_subst) $(srcdir)/admin/steerlab-lab-setup.in >$@ && chmod +x $@
doc/steerlab-lab-setup.8: $(srcdir)/doc/steerlab-lab-setup.8.in Makefile
	$(AM_V_GEN)$(MKDIR_P) doc && \
	$(lab_subst) $(srcdir)/doc/steerlab-lab-setup.8.in >$@

# The Debian packaging, so that the release tarball builds the package.
EXTRA_DIST += debian/changelog debian/control debian/copyright \
	debian/rules debian/source/format debian/steerlab.docs \
	debian/steerlab.links debian/steerlab.lintian-overrides \
	debian/steerlab.postinst debian/steerlab.postrm debian/steerlab.dirs
