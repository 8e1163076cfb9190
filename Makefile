# prvsim — GNU Makefile.
#   make                 bin/prv and its man page build/prv.1
#   make check           every figure rendered into build/figures and compared
#                        with the references in figures/, then every test
#   make report          every case, every figure (build/figures), the report
#   make figures         every figure into build/figures, nothing compared
#   make accept-figures  copy build/figures over figures/ (after a look)
#   make install         bin/prv, man page, bash completion, example cases
#                        under $(DESTDIR)$(PREFIX) (PREFIX=/usr/local)
#   make asan            the test suite under ASan and UBSan
#   make bench           the 100 bar transient benchmark
#   make fuzz            every fuzz target (fuzz/) for FUZZ_SECONDS (60) each
#   V=1                  print every command in full
# Missing Debian packages are installed with apt-get when run as root;
# otherwise make stops and prints the command to run.

SHELL := /bin/bash
BUILD ?= build
BIN := bin
GEN := $(BUILD)/gen
PREFIX ?= /usr/local

DEB_PACKAGES := pkg-config libsundials-dev libgsl-dev libcairo2-dev \
  libpango1.0-dev libcmark-gfm-dev libcmark-gfm-extensions-dev libinih-dev \
  libjansson-dev libopenmpi-dev openmpi-bin fonts-dejavu-core help2man man-db
PKG_MODULES := gsl cairo pangocairo inih libcmark-gfm jansson
# make fuzz only: clang, and its runtimes (libFuzzer, ASan, UBSan) for the
# default clang's version (libclang-rt-14-dev on Debian 12).
FUZZ_PACKAGES := clang libclang-rt-dev

# Quiet lines ("  CC src/x.c") unless V=1.
ifeq ($(V),1)
Q :=
say = @:
else
Q := @
say = @printf '  %-6s %s\n' '$(1)' '$(2)'
endif

.PHONY: all deps man check test asan bench fuzz clean report figures figures-check browser-check \
  accept-figures install uninstall FORCE
all: $(BIN)/prv $(BIN)/prv-mpi.so $(BUILD)/prv.1

# ---- Debian packages --------------------------------------------------------
# DEB_PACKAGES for every build; FUZZ_PACKAGES the same way, when make fuzz
# needs them.
DEPS_STAMP := $(BUILD)/.deps-ok
FUZZ_DEPS_STAMP := $(BUILD)/.fuzz-deps-ok
deps: $(DEPS_STAMP)
$(DEPS_STAMP): PACKAGES = $(DEB_PACKAGES)
$(FUZZ_DEPS_STAMP): PACKAGES = $(FUZZ_PACKAGES)
$(DEPS_STAMP) $(FUZZ_DEPS_STAMP):
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' \
	    || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "prvsim: installing$$missing"; \
	    apt-get update -q && DEBIAN_FRONTEND=noninteractive \
	      apt-get install -y -q --no-install-recommends $$missing || exit 1; \
	  else \
	    echo "prvsim: missing Debian packages. Run:"; \
	    echo "  sudo apt-get install -y$$missing"; \
	    exit 1; \
	  fi; \
	fi
	@mkdir -p $(@D) && touch $@

# ---- Flags, asked of pkg-config once -----------------------------------------
# build/flags.mk holds pkg-config's answers. It is made only after the
# packages exist (so on a fresh machine they are installed first), then make
# restarts and reads it; later runs read it without asking again.
# SUNDIALS 6 (Debian 12) ships no pkg-config file; SUNDIALS 7 adds sundials_core.
# OpenMPI's flags build the plugin bin/prv-mpi.so only (util/cluster.h):
# bin/prv itself loads MPI only when mpirun or srun started it.
FLAGS_MK := $(BUILD)/flags.mk
$(FLAGS_MK): Makefile | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(call say,GEN,$@)
	$(Q)pkg-config --exists --print-errors $(PKG_MODULES) && { \
	  echo "PKG_CFLAGS := $$(pkg-config --cflags $(PKG_MODULES))"; \
	  echo "PKG_LIBS := $$(pkg-config --libs $(PKG_MODULES))"; \
	  echo "INIH_VERSION := $$(pkg-config --modversion inih)"; \
	  echo "MPI_CFLAGS := $$(pkg-config --cflags ompi-c 2>/dev/null)"; \
	  echo "MPI_LIBS := $$(pkg-config --libs ompi-c 2>/dev/null)"; \
	  printf 'int main(void){return 0;}' | $(CC) -x c - -lsundials_core -o /dev/null \
	    2>/dev/null && echo "SUNDIALS_CORE := -lsundials_core"; \
	  true; } > $@.tmp && mv $@.tmp $@

ifneq ($(filter-out clean deps uninstall,$(or $(MAKECMDGOALS),all)),)
include $(FLAGS_MK)
endif

CFLAGS ?= -O2 -g
WARN := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
CPPFLAGS_ALL := -std=c11 -D_POSIX_C_SOURCE=200809L -Isrc -I$(GEN) $(WARN) $(PKG_CFLAGS) \
  $(CPPFLAGS)
LDLIBS_ALL := $(PKG_LIBS) -lcmark-gfm-extensions -lsundials_cvode -lsundials_sunlinsoldense \
  -lsundials_sunmatrixdense -lsundials_nvecserial $(SUNDIALS_CORE) -ldl -lpthread -lm $(LDLIBS)

# ---- Build ------------------------------------------------------------------
LIB_SRC := $(sort $(filter-out src/cli/main.c src/mpi/%,$(wildcard src/*/*.c)))
LIB_OBJ := $(LIB_SRC:%.c=$(BUILD)/obj/%.o)
TEST_SRC := $(sort $(wildcard tests/test_*.c))
TEST_SH := $(sort $(wildcard tests/test_*.sh))
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%) $(TEST_SH:tests/%.sh=$(BUILD)/tests/%)

# The compile command, recorded: a build made again with other flags (make
# asan's, or CFLAGS=...) recompiles every object instead of mixing the two.
COMPILE_ID := $(BUILD)/compile-command
$(COMPILE_ID): FORCE
	@mkdir -p $(@D)
	@printf '%s\n' '$(CC) $(CFLAGS) $(LDFLAGS)' > $@.tmp; \
	  if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

$(BUILD)/obj/%.o: %.c $(COMPILE_ID) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(call say,CC,$<)
	$(Q)$(CC) $(CPPFLAGS_ALL) $(CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/libprv.a: $(LIB_OBJ)
	@rm -f $@
	$(call say,AR,$@)
	$(Q)ar rcs $@ $^

$(BIN)/prv: $(BUILD)/obj/src/cli/main.o $(BUILD)/libprv.a
	@mkdir -p $(@D)
	$(call say,LD,$@)
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS_ALL)

# The plugin carries its own copy of util/error.c: bin/prv exports nothing.
$(BIN)/prv-mpi.so: src/mpi/prv_mpi.c src/util/error.c src/util/cluster.h src/util/error.h \
    $(COMPILE_ID) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(call say,CC,$<)
	$(Q)$(CC) -shared -fPIC -std=c11 -Isrc $(WARN) $(MPI_CFLAGS) $(CFLAGS) -o $@ \
	  $(filter %.c,$^) $(MPI_LIBS)

$(BUILD)/tests/%: $(BUILD)/obj/tests/%.o $(BUILD)/libprv.a
	@mkdir -p $(@D)
	$(call say,LD,$@)
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS_ALL)

# A shell test is run from build/tests like the C ones.
$(BUILD)/tests/%: tests/%.sh
	@mkdir -p $(@D)
	$(Q)install -m 755 $< $@

# The commit, baked into util/version.c. Rewritten only when it changes, so
# an unchanged commit recompiles and relinks nothing.
$(GEN)/prv_build.h: FORCE | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@commit=$$(git describe --always --dirty 2>/dev/null || echo unknown); \
	printf '#define PRV_COMMIT "%s"\n#define PRV_INIH_VERSION "%s"\n' \
	  "$$commit" "$(INIH_VERSION)" > $@.tmp; \
	if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
$(BUILD)/obj/src/util/version.o: $(GEN)/prv_build.h

-include $(LIB_OBJ:.o=.d) $(TEST_SRC:%.c=$(BUILD)/obj/%.d) $(BUILD)/obj/src/cli/main.d \
  $(wildcard $(BUILD)/obj/tests/bench_*.d)

# ---- Man page ----------------------------------------------------------------
# help2man reads `prv --help` (the version string is given: the rest of
# `prv --version` is no man page text); man/prv.h2m adds the file formats,
# and every command's help becomes the COMMANDS section (man/commands-h2m.sh).
# help2man makes "Exit status:" a subsection of OPTIONS; sed makes it the
# EXIT STATUS section that follows OPTIONS in a man page.
man: $(BUILD)/prv.1
$(BUILD)/prv.1: $(BIN)/prv man/prv.h2m man/commands-h2m.sh
	$(call say,MAN,$@)
	$(Q)bash man/commands-h2m.sh $(BIN)/prv > $(BUILD)/commands.h2m
	$(Q)SOURCE_DATE_EPOCH=$(REPORT_EPOCH) help2man --no-info --section=1 \
	  --name='dynamics of a compound pressure relief valve' \
	  --version-string="$$($(BIN)/prv --version | head -n 1 | cut -d' ' -f2)" \
	  --include=man/prv.h2m --include=$(BUILD)/commands.h2m --output=$@.tmp $(BIN)/prv
	$(Q)sed -i 's/^\.SS "Exit status:"$$/.SH "EXIT STATUS"/' $@.tmp
	$(Q)grep -q '^\.SH "EXIT STATUS"' $@.tmp && mv $@.tmp $@

# ---- Install -----------------------------------------------------------------
# $(DESTDIR)$(PREFIX)/bin/prv, lib/prvsim/prv-mpi.so (util/cluster.c looks
# there), share/man/man1/prv.1, share/bash-completion/completions/prv,
# share/prvsim/cases/ (the cases tree).
DEST := $(DESTDIR)$(PREFIX)
install: $(BIN)/prv $(BIN)/prv-mpi.so $(BUILD)/prv.1
	install -d $(DEST)/bin $(DEST)/lib/prvsim $(DEST)/share/man/man1 \
	  $(DEST)/share/bash-completion/completions
	install -m 755 $(BIN)/prv $(DEST)/bin/prv
	install -m 755 $(BIN)/prv-mpi.so $(DEST)/lib/prvsim/prv-mpi.so
	install -m 644 $(BUILD)/prv.1 $(DEST)/share/man/man1/prv.1
	install -m 644 completions/prv.bash $(DEST)/share/bash-completion/completions/prv
	rm -rf $(DEST)/share/prvsim/cases
	cd cases && find . -type f -exec install -D -m 644 {} $(abspath $(DEST))/share/prvsim/cases/{} \;

uninstall:
	rm -f $(DEST)/bin/prv $(DEST)/share/man/man1/prv.1 \
	  $(DEST)/share/bash-completion/completions/prv
	rm -rf $(DEST)/share/prvsim $(DEST)/lib/prvsim

# ---- Cases, figures and the report -----------------------------------------
CASES := $(sort $(wildcard cases/*.ini))
CASE_NAMES := $(patsubst cases/%.ini,%,$(CASES))
N_CASES := $(words $(CASE_NAMES))
ALL_INI := $(sort $(wildcard cases/*.ini cases/*/*.ini))
# Datasheets: the paper's valve and every variant.
STUDIES := $(sort $(wildcard cases/studies/*.ini))
STUDY_NAMES := $(patsubst cases/studies/%.ini,%,$(STUDIES))
SHEET_VALVES := cases/valves/paper.ini $(sort $(wildcard cases/variants/*.ini))
SHEET_NAMES := $(basename $(notdir $(SHEET_VALVES)))
CASE_STAMPS := $(CASE_NAMES:%=$(BUILD)/stamps/case/%)
STUDY_STAMPS := $(STUDY_NAMES:%=$(BUILD)/stamps/study/%)
SHEET_STAMPS := $(SHEET_NAMES:%=$(BUILD)/stamps/datasheet/%)
FIGURE_STAMPS := $(CASE_STAMPS) $(STUDY_STAMPS) $(SHEET_STAMPS)

# What a case's results depend on, besides its files (build/cases.mk):
# the code that computes and writes them. A stamp depends on a hash of the
# object files of that code, not on bin/prv, so a relink that changes no
# object (a new commit baked into util/version.o, help text, the report or
# figdiff code) re-runs nothing, while a change of the model, solver,
# analysis, io, plot, render or util code, or of the run and datasheet
# commands, re-runs every case. Objects are hashed rather than the results
# because the results are what would have to be computed to hash them.
RESULT_OBJ := $(filter-out $(BUILD)/obj/src/report/% $(BUILD)/obj/src/figdiff/% \
  $(BUILD)/obj/src/cli/% $(BUILD)/obj/src/util/version.o,$(LIB_OBJ)) \
  $(BUILD)/obj/src/cli/cmd_run.o $(BUILD)/obj/src/cli/cmd_datasheet.o \
  $(BUILD)/obj/src/cli/cmd_study.o
REPORT_OBJ := $(filter $(BUILD)/obj/src/report/%,$(LIB_OBJ)) $(BUILD)/obj/src/cli/cmd_report.o

# hash/NAME holds the SHA-256 of the objects and is rewritten only when that
# changes, so its time is that of the last change of code, and what depends
# on it re-runs only then. hash/NAME.checked records when the objects were
# last hashed, so that they are hashed again only when one is rebuilt.
define hash_of
	@mkdir -p $(@D)
	@sha256sum $^ > $(@:.checked=).tmp; \
	if cmp -s $(@:.checked=).tmp $(@:.checked=); then rm -f $(@:.checked=).tmp; \
	else mv $(@:.checked=).tmp $(@:.checked=); fi; touch $@
endef
$(BUILD)/hash/results.checked: $(RESULT_OBJ)
	$(hash_of)
$(BUILD)/hash/report.checked: $(REPORT_OBJ)
	$(hash_of)
$(BUILD)/hash/results: $(BUILD)/hash/results.checked ;
$(BUILD)/hash/report: $(BUILD)/hash/report.checked ;

# Each case depends on its file, its valve file and the files that one
# extends (base = ...), and its flow table file; mk/ini-deps.sh finds them.
# ini_deps: the rules of the stamps of KIND ($(1)) for the files $(2).
ini_deps = for f in $(2); do \
  bash mk/ini-deps.sh $(BUILD)/stamps/$(1)/$$(basename $$f .ini) $$f || exit 1; done;
$(BUILD)/cases.mk: $(ALL_INI) mk/ini-deps.sh
	@mkdir -p $(@D)
	@{ $(call ini_deps,case,$(CASES)) $(call ini_deps,study,$(STUDIES)) \
	   $(call ini_deps,datasheet,$(SHEET_VALVES)) } > $@.tmp && mv $@.tmp $@
ifneq ($(filter figures report check figures-check browser-check accept-figures,$(MAKECMDGOALS)),)
include $(BUILD)/cases.mk
endif

# A stamp's recipe: the command $(1), then one progress line, the label $(2)
# (the shell expands it), the stamp's name and the command's time. A
# command that fails stops make with its exit code.
define timed_stamp
	@mkdir -p $(@D)
	@start=$$(date +%s.%N); \
	$(1) || exit $$?; \
	awk -v s=$$start -v e=$$(date +%s.%N) -v l="$(2)" -v c='$*' \
	  'BEGIN { printf "%s %s %.2f s\n", l, c, e - s }'
	@touch $@
endef

# One progress line per case, with its time: [I/N] NAME T s. Results go to
# build/out, figures to build/figures: the report and the figure check share them.
case_index = $$(printf '%s\n' $(CASE_NAMES) | grep -nx '$*' | cut -d: -f1)
$(BUILD)/stamps/case/%: $(BUILD)/hash/results | $(BIN)/prv
	$(call timed_stamp,$(BIN)/prv run cases/$*.ini -o $(BUILD)/out \
	  --figures $(BUILD)/figures,[$(case_index)/$(N_CASES)])

# Datasheets: the PDF beside the report (SHEET_DIR), the charts with the figures.
# A study: its table, summary and figures, with the cases' results.
$(BUILD)/stamps/study/%: $(BUILD)/hash/results | $(BIN)/prv $(BIN)/prv-mpi.so
	$(call timed_stamp,$(BIN)/prv study cases/studies/$*.ini -o $(BUILD)/out \
	  --figures $(BUILD)/figures >/dev/null,[study])

SHEET_DIR ?= report/build/datasheets
$(BUILD)/stamps/datasheet/%: $(BUILD)/hash/results | $(BIN)/prv
	$(call timed_stamp,$(BIN)/prv datasheet $(filter %/$*.ini,$(SHEET_VALVES)) \
	  -o $(SHEET_DIR)/$* --figures $(BUILD)/figures >/dev/null,[datasheet])

REPORT_EPOCH = $(or $(SOURCE_DATE_EPOCH),$(shell git log -1 --format=%ct 2>/dev/null),0)
# The files the report includes (```prv include file: PATH), read from
# report/report.md only when a goal builds the report.
ifneq ($(filter report browser-check report/build/report.html,$(MAKECMDGOALS)),)
REPORT_INCLUDES := $(shell sed -n '/^```prv include/,/^```$$/s/^file: *//p' report/report.md)
endif

report: report/build/report.html

report/build/report.html: report/report.md $(REPORT_INCLUDES) $(ALL_INI) $(FIGURE_STAMPS) \
    $(BUILD)/hash/report | $(BIN)/prv
	@mkdir -p $(@D)
	$(call say,REPORT,$@)
	$(Q)SOURCE_DATE_EPOCH=$(REPORT_EPOCH) $(BIN)/prv report $< --data $(BUILD)/out \
	  --figures $(BUILD)/figures --cases cases -o $@

# The report in headless Chromium, every image loaded (installs chromium
# when missing and root).
browser-check: report/build/report.html
	@bash tests/report_browser.sh $< $(BUILD)/report-screenshot.png

# Every figure rendered into build/figures (what changed), and compared with figures/.
figures: $(FIGURE_STAMPS)
figures-check: $(FIGURE_STAMPS)
	@$(BIN)/prv figdiff figures $(BUILD)/figures --diff-dir $(BUILD)/figdiff $(FIG_TOLERANCES) \
	  && echo "figures: every figure matches figures/" \
	  || { echo "figures differ from figures/: open $(BUILD)/figdiff/index.html."; \
	       echo "If the change is intended, run 'make accept-figures' (it copies"; \
	       echo "$(BUILD)/figures over figures/), review 'git diff --stat figures/',"; \
	       echo "and commit figures/ saying why the curves changed."; \
	       exit 1; }

# Figure CSVs are compared column by column with tolerances derived from the
# solver's (README, "Figure regression"): 100 x atol_p for pressures, 1000 x
# atol_x and atol_v for openings and velocities, 1000 x rtol.
FIG_TOLERANCES := --rms 1 --rtol 1e-4 --atol '[bar]=1e-3' --atol '[mm]=1e-4' \
  --atol '[L/min]=1e-3' --atol '[m/s]=1e-4' --atol '[ms]=1e-6' --atol '[%]=1e-3'

# The new references: figures/ becomes a copy of build/figures (a file
# that no longer renders is removed). Nothing is committed.
accept-figures: $(FIGURE_STAMPS)
	@changed=0; removed=0; \
	for f in figures/*; do \
	  [ -e "$(BUILD)/figures/$${f#figures/}" ] || { rm -f "$$f"; removed=$$((removed + 1)); }; \
	done; \
	for f in $(BUILD)/figures/*; do \
	  cmp -s "$$f" "figures/$${f##*/}" || { cp "$$f" figures/; changed=$$((changed + 1)); }; \
	done; \
	echo "accept-figures: $$changed figure files copied into figures/, $$removed removed."; \
	echo "Review 'git status figures/' and 'git diff --stat figures/', then commit figures/."

# ---- Tests ------------------------------------------------------------------
# The suite learns how this build was made (PRV_MAKE_*), so that a test that
# runs make on it (tests/harness.sh, imake: make install) makes the same
# build, spelt the same, and rebuilds nothing under the tests' feet.
test: $(TEST_BIN) $(BIN)/prv $(BUILD)/prv.1
	@PRV_MAKE_BUILD='$(BUILD)' PRV_MAKE_BIN='$(BIN)' PRV_MAKE_CFLAGS='$(CFLAGS)' \
	  PRV_MAKE_LDFLAGS='$(LDFLAGS)' bash tests/run.sh $(BUILD)/tests $(BIN)/prv

# The figures first, then the suite, whose total is the closing line; both
# run even when the figures differ.
check:
	@$(MAKE) --no-print-directory figures-check; figures=$$?; \
	$(MAKE) --no-print-directory test || exit 1; exit $$figures

.SECONDARY: $(TEST_SRC:%.c=$(BUILD)/obj/%.o) $(BUILD)/obj/tests/bench_transient.o

# fontconfig keeps a cache for the life of the process (288 bytes, once):
# LeakSanitizer is told to ignore that library only.
asan:
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	$(MAKE) --no-print-directory BUILD=build/asan BIN=build/asan/bin \
	  CFLAGS="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" test

bench: $(BUILD)/tests/bench_transient $(BIN)/prv $(BIN)/prv-mpi.so
	@$(BUILD)/tests/bench_transient
	@echo
	@bash tests/bench_study.sh $(BIN)/prv

# ---- Fuzzing ------------------------------------------------------------------
# A libFuzzer program per reader of outside input (fuzz/fuzz_*.c, fuzz/fuzz.h:
# case, valve and flow table files, --set, units, calibration and study
# files, the report's directives, claims file, metrics and summary JSON and
# study tables, figdiff's PNG and CSV), built with clang against prvsim's
# library compiled again with the same sanitizers into $(FUZZ)/obj (the
# ordinary build is not touched). Seeds come from cases/, figures/, report/,
# fuzz/seeds/ and fuzz/regressions/ (fuzz/seeds.sh); each target runs
# FUZZ_SECONDS (fuzz/run.sh, which replays its regressions first; -j2 runs
# two at once), and the executions of each and in all are printed. A
# finding stops make, with the input in $(FUZZ)/findings/.
FUZZ_SECONDS ?= 60
FUZZ_RSS_MB ?= 2048
FUZZ_TIMEOUT ?= 30
FUZZ_CC ?= clang
FUZZ := $(BUILD)/fuzz
FUZZ_SAN := -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
  -fno-sanitize-recover=undefined
FUZZ_NAMES := $(sort $(patsubst fuzz/fuzz_%.c,%,$(wildcard fuzz/fuzz_*.c)))
FUZZ_BINS := $(FUZZ_NAMES:%=$(FUZZ)/bin/fuzz_%)
FUZZ_RUNS := $(FUZZ_NAMES:%=fuzz-run-%)
FUZZ_LIB_OBJ := $(LIB_SRC:%.c=$(FUZZ)/obj/%.o)
# The INI readers share a dictionary: fuzz/ini.dict and every parameter key.
fuzz_dict = $(if $(filter report,$(1)),fuzz/report.dict,$(if $(filter \
  case set units calibrate study claims,$(1)),$(FUZZ)/ini.dict))

# The library's objects take -fsanitize=fuzzer-no-link: libFuzzer's coverage
# without its main(), which only the programs link.
$(FUZZ)/obj/%.o: %.c | $(DEPS_STAMP) $(FUZZ_DEPS_STAMP)
	@mkdir -p $(@D)
	$(call say,CLANG,$<)
	$(Q)$(FUZZ_CC) $(CPPFLAGS_ALL) $(FUZZ_SAN) -fsanitize=fuzzer-no-link -MMD -MP -c $< -o $@
$(FUZZ)/obj/src/util/version.o: $(GEN)/prv_build.h

$(FUZZ)/libprv.a: $(FUZZ_LIB_OBJ)
	@rm -f $@
	$(call say,AR,$@)
	$(Q)ar rcs $@ $^

FUZZ_COMMON := $(FUZZ)/obj/fuzz/fuzz.o $(FUZZ)/obj/fuzz/report_data.o
$(FUZZ)/bin/fuzz_%: $(FUZZ)/obj/fuzz/fuzz_%.o $(FUZZ_COMMON) $(FUZZ)/libprv.a
	@mkdir -p $(@D)
	$(call say,LD,$@)
	$(Q)$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $^ $(LDLIBS_ALL)

$(FUZZ)/seeds.stamp: fuzz/seeds.sh $(ALL_INI) report/report.md report/claims.ini \
    $(wildcard figures/*.png figures/*.csv fuzz/seeds/*/* fuzz/regressions/*/*)
	$(call say,SEEDS,$(FUZZ)/seeds)
	$(Q)bash fuzz/seeds.sh $(FUZZ)/seeds && touch $@

$(FUZZ)/ini.dict: fuzz/ini.dict $(BIN)/prv
	@mkdir -p $(@D)
	$(Q){ cat fuzz/ini.dict; $(BIN)/prv params --names | sed 's/.*/"&"/'; } > $@

.SECONDARY: $(FUZZ_COMMON) $(FUZZ_NAMES:%=$(FUZZ)/obj/fuzz/fuzz_%.o)
-include $(FUZZ_LIB_OBJ:.o=.d) $(FUZZ_COMMON:.o=.d) $(FUZZ_NAMES:%=$(FUZZ)/obj/fuzz/fuzz_%.d)

.PHONY: fuzz-build $(FUZZ_RUNS)
fuzz-build: $(FUZZ_BINS) $(FUZZ)/seeds.stamp $(FUZZ)/ini.dict
$(FUZZ_RUNS): fuzz-run-%: fuzz-build
	@bash fuzz/run.sh $(FUZZ) $* $(FUZZ_SECONDS) $(FUZZ_RSS_MB) $(FUZZ_TIMEOUT) $(call fuzz_dict,$*)
fuzz: $(FUZZ_RUNS)
	@total=0; for n in $(FUZZ_NAMES); do total=$$((total + $$(cat $(FUZZ)/counts/$$n))); done; \
	echo "fuzz: $$total executions in all, $(words $(FUZZ_NAMES)) targets of $(FUZZ_SECONDS) s"

clean:
	rm -rf $(BUILD) $(BIN) out report/build   # figures/ holds the references: kept
