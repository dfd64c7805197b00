# libcagefree - build, test, install.
#
# The version comes from include/cagefree/core.h alone; the SONAME, the file
# names and the pkg-config version are derived from it here.

CC ?= cc
CXX ?= c++
# Debian's python3-numpy serves /usr/bin/python3, which need not be the python3 on PATH
PYTHON ?= $(firstword $(wildcard /usr/bin/python3) python3)
PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
BINDIR ?= $(PREFIX)/bin
MANDIR ?= $(PREFIX)/share/man
CMAKEDIR ?= $(LIBDIR)/cmake/cagefree
DESTDIR ?=

version_field = $(shell sed -n 's/^\#define CF_VERSION_$(1) \([0-9]*\)$$/\1/p' include/cagefree/core.h)
MAJOR := $(call version_field,MAJOR)
MINOR := $(call version_field,MINOR)
PATCH := $(call version_field,PATCH)
VERSION := $(MAJOR).$(MINOR).$(PATCH)

SONAME := libcagefree.so.$(MAJOR)
SHARED := lib/libcagefree.so.$(VERSION)
STATIC := lib/libcagefree.a
MAP := lib/libcagefree.map

WARN := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
OPT ?= -O2 -g
CFLAGS ?= $(OPT)
LIB_CFLAGS := -std=c11 $(WARN) -fPIC -fvisibility=hidden -DCF_BUILDING -Iinclude -Ilib $(CFLAGS)
APP_CFLAGS := -std=c11 $(WARN) -Iinclude $(CFLAGS)
RPATH := -Wl,-rpath,'$$ORIGIN/../lib'

# lib/ is layered: common (helpers, keyed tables), model (the bearing and its
# equations), sim (the integrators and the simulation driver), signal.
LIB_SRC := $(wildcard lib/*/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=build/obj/%.o)
LIB_HEADERS := $(wildcard lib/*/*.h)
HEADERS := $(wildcard include/cagefree/*.h)
CLI_SRC := $(wildcard examples/cli/*.c)
# every examples/*.c is a one-file driver
EXAMPLE_BIN := $(patsubst %.c,%,$(wildcard examples/*.c))
TEST_SRC := $(wildcard tests/unit/test_*.c)
# tests/internal/ tests reach hidden functions, so they link the static library
INTERNAL_SRC := $(wildcard tests/internal/test_*.c)
# tests/cli/ tests check parts of the CLI's own code
CLI_TEST_SRC := $(wildcard tests/cli/test_*.c)
TEST_BIN := $(TEST_SRC:tests/unit/%.c=build/tests/%) $(INTERNAL_SRC:tests/internal/%.c=build/tests/%) \
	$(CLI_TEST_SRC:tests/cli/%.c=build/tests/%)

.PHONY: all check deps unit-tests install uninstall abi-check abi-baseline docs clean \
	fuzz check-sanitize figures

all: $(SHARED) lib/$(SONAME) lib/libcagefree.so $(STATIC) examples/cagefree $(EXAMPLE_BIN)

build/obj/%.o: lib/%.c $(HEADERS) $(LIB_HEADERS)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

$(SHARED): $(LIB_OBJ) $(MAP)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--version-script=$(MAP) \
	    -Wl,--no-undefined $(LDFLAGS) -o $@ $(LIB_OBJ) -lm

lib/$(SONAME): $(SHARED)
	ln -sf $(notdir $<) $@

lib/libcagefree.so: lib/$(SONAME)
	ln -sf $(notdir $<) $@

$(STATIC): $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

CLI_LINK = $(CC) $(APP_CFLAGS) -pthread $(CLI_SRC) -Llib -lcagefree -lm

examples/cagefree: $(CLI_SRC) $(wildcard examples/cli/*.h) $(HEADERS) lib/libcagefree.so
	$(CLI_LINK) -o $@ $(RPATH)

examples/%: examples/%.c $(HEADERS) lib/libcagefree.so
	$(CC) $(APP_CFLAGS) -o $@ $< -Llib -lcagefree -lm $(RPATH)

build/tests/%: tests/unit/%.c tests/unit/testutil.h $(HEADERS) lib/libcagefree.so
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -pthread -o $@ $< -Llib -lcagefree -lcmocka -lm -Wl,-rpath,'$$ORIGIN/../../lib'

build/tests/%: tests/internal/%.c tests/unit/testutil.h $(wildcard tests/internal/*.h) $(HEADERS) \
	    $(LIB_HEADERS) $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -Ilib -Itests/unit -o $@ $< $(STATIC) -lcmocka -lm

build/tests/test_number: tests/cli/test_number.c examples/cli/number.c examples/cli/pow10_table.h \
	    examples/cli/cli.h $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -Iexamples/cli -o $@ $< examples/cli/number.c -lcmocka -lm

build/tests/test_row_writer: tests/cli/test_row_writer.c examples/cli/row_writer.c \
	    examples/cli/cli.h $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -pthread -Iexamples/cli -o $@ $< examples/cli/row_writer.c -lcmocka

# The paper's figures (not part of `all`: it takes minutes). Each
# examples/figures/fig_X.c is one figure group, linked with figures.c, and
# `make figures` runs every one with $(FIG_DIR) as its output directory
# (`make -j2 figures` runs two at a time), each figure as PNG and SVG.
# gnuplot draws them: as root on Debian tests/deps.sh installs it first,
# else it prints the command.
FIG_DIR ?= docs/figures
FIG_SRC := $(wildcard examples/figures/fig_*.c)
FIG_RUNS := $(FIG_SRC:examples/figures/%.c=figures-%)
.PHONY: $(FIG_RUNS) figure-tools

build/figures/%: examples/figures/%.c examples/figures/figures.c examples/figures/figures.h \
    $(HEADERS) lib/libcagefree.so
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -o $@ $< examples/figures/figures.c -Llib -lcagefree -lm \
	    -Wl,-rpath,'$$ORIGIN/../../lib'

figures: $(FIG_RUNS)

figure-tools:
	@sh tests/deps.sh figures

$(FIG_RUNS): figures-%: build/figures/% figure-tools
	@mkdir -p $(FIG_DIR)
	./$< $(FIG_DIR)

# `make check` installs what the tests need when it can (root on Debian).
deps:
	@PYTHON=$(PYTHON) sh tests/deps.sh

unit-tests: $(TEST_BIN)
	@fail=0; for t in $(TEST_BIN); do ./$$t || fail=1; done; exit $$fail

check: deps all
	@$(MAKE) --no-print-directory unit-tests
	@$(PYTHON) examples/cli/pow10_table.py --check examples/cli/pow10_table.h
	@sh tests/symbols.sh $(SHARED)
	@sh tests/cli.sh examples/cagefree
	@sh tests/man.sh examples/cagefree
	@sh tests/sweep.sh examples/cagefree
	@sh tests/consumers/run.sh
	@$(PYTHON) -m unittest discover -s tests/python

# Hardening (not part of `make check`): sanitizers and valgrind, and a
# bounded libFuzzer run. FUZZ_SECONDS=600 make fuzz for a longer one.
FUZZ_SECONDS ?= 60

check-sanitize:
	@sh tests/sanitize.sh

fuzz:
	@sh tests/fuzz/run.sh $(FUZZ_SECONDS)

# Benchmarks (not part of `make check`, about 7 minutes; STUDY_POINTS=1000
# makes the study figure the issue's 10^3-point grid, some 6 minutes more): the figures that
# docs/performance.md quotes, with the NumPy reference. The driver times the
# internal right-hand side, so it links the static library with -Ilib.
# BENCH_REPEATS=N make bench repeats each measurement N times (default 7).
BENCH_SRC := $(wildcard tests/bench/*.c)
.PHONY: bench

build/bench/bench: $(BENCH_SRC) tests/bench/bench.h $(HEADERS) $(LIB_HEADERS) $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -Ilib -pthread -o $@ $(BENCH_SRC) $(STATIC) -lm

bench: all build/bench/bench
	@CC="$(CC)" LIB_FLAGS="$(LIB_CFLAGS)" sh tests/bench/run.sh build/bench/bench examples/cagefree

# The soak (not part of `make check`; SOAK_SECONDS of simulated time,
# about 1 s of wall time per 2 s simulated): a long run with collisions,
# memory and counters checked every simulated second (docs/reliability.md).
SOAK_SECONDS ?= 180
.PHONY: soak

build/soak/soak: tests/soak/soak.c $(HEADERS) lib/libcagefree.so
	@mkdir -p $(@D)
	$(CC) $(APP_CFLAGS) -o $@ $< -Llib -lcagefree -lm -Wl,-rpath,'$$ORIGIN/../../lib'

soak: build/soak/soak
	./build/soak/soak $(SOAK_SECONDS)

# The cluster paths of docs/scaling.md run for real (not part of `make
# check`: it installs GNU parallel and Slurm, and starts Slurm's daemons):
# a sweep's shards under GNU parallel and as a Slurm job array, merged
# against the serial sweep (tests/cluster/run.sh).
.PHONY: check-cluster
check-cluster: all
	@sh tests/deps.sh cluster
	@sh tests/cluster/run.sh examples/cagefree

# Octave (and MATLAB): the MEX gateway examples/octave/cagefree_mex.c, built
# with Octave's mkoctfile against the build tree's library (not part of
# `all` or `make check`: it needs octave and liboctave-dev, which these
# targets install as root on Debian, as `make check` installs its tools).
OCTAVE_MEX := examples/octave/cagefree_mex.mex
OCTAVE := octave-cli --norc --no-history --quiet --path examples/octave
.PHONY: octave octave-deps check-octave octave-figure

octave-deps:
	@sh tests/deps.sh octave

$(OCTAVE_MEX): examples/octave/cagefree_mex.c $(HEADERS) lib/libcagefree.so
	CFLAGS='-std=c11 $(WARN) $(CFLAGS)' mkoctfile --mex -Iinclude -Llib -lcagefree \
	    '-Wl,-rpath,\$$ORIGIN/../../lib' -o $@ $<

octave: octave-deps all
	@$(MAKE) --no-print-directory $(OCTAVE_MEX)

check-octave: octave
	@$(OCTAVE) tests/octave/test_cagefree.m

# Fig. 12 remade with Octave's own plotting (gnuplot), into $(OCTAVE_FIG_DIR).
OCTAVE_FIG_DIR ?= build/octave
octave-figure: octave
	@mkdir -p $(OCTAVE_FIG_DIR)
	@$(OCTAVE) --eval "cagefree_fig12('$(OCTAVE_FIG_DIR)')"

# `make install` puts the library, its headers, pkg-config file and CMake
# package, the CLI and the manual pages under PREFIX (each directory can be
# set on its own). The CLI is linked again for its place: its RPATH is
# $ORIGIN and the path from BINDIR to LIBDIR, so the installed program finds
# the installed library wherever the tree is moved, DESTDIR staging
# included; the CMake package finds its files from its own place likewise.
MAN_PAGES := docs/man/cagefree.1 docs/man/libcagefree.3
CMAKE_FILES := cagefreeConfig.cmake cagefreeConfigVersion.cmake
# The path to $(1) from the directory $(2), neither of which need exist yet.
relative = $(shell realpath -m -s --relative-to='$(2)' '$(1)')
POINTER_SIZE = $(shell echo | $(CC) -dM -E - | sed -n 's/^\#define __SIZEOF_POINTER__ //p')

install: all
	install -d $(DESTDIR)$(INCLUDEDIR)/cagefree $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PKGCONFIGDIR) \
	    $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man3 $(DESTDIR)$(CMAKEDIR)
	install -m 644 $(HEADERS) $(DESTDIR)$(INCLUDEDIR)/cagefree/
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libcagefree.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libcagefree.so
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@VERSION@|$(VERSION)|' \
	    pkgconfig/cagefree.pc.in > $(DESTDIR)$(PKGCONFIGDIR)/cagefree.pc
	for f in $(CMAKE_FILES); do \
	    sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@MAJOR@|$(MAJOR)|g' -e 's|@SONAME@|$(SONAME)|g' \
	        -e 's|@SIZEOF_VOID_P@|$(POINTER_SIZE)|g' \
	        -e 's|@CMAKEDIR_TO_LIBDIR@|$(call relative,$(LIBDIR),$(CMAKEDIR))|g' \
	        -e 's|@CMAKEDIR_TO_INCLUDEDIR@|$(call relative,$(INCLUDEDIR),$(CMAKEDIR))|g' \
	        pkgconfig/$$f.in > $(DESTDIR)$(CMAKEDIR)/$$f || exit 1; \
	done
	@mkdir -p build/install
	$(CLI_LINK) -o build/install/cagefree -Wl,-rpath,'$$ORIGIN/$(call relative,$(LIBDIR),$(BINDIR))'
	install -m 755 build/install/cagefree $(DESTDIR)$(BINDIR)/
	install -m 644 $(filter %.1,$(MAN_PAGES)) $(DESTDIR)$(MANDIR)/man1/
	install -m 644 $(filter %.3,$(MAN_PAGES)) $(DESTDIR)$(MANDIR)/man3/

uninstall:
	rm -f $(addprefix $(DESTDIR)$(INCLUDEDIR)/cagefree/,$(notdir $(HEADERS)))
	-rmdir $(DESTDIR)$(INCLUDEDIR)/cagefree 2>/dev/null
	rm -f $(DESTDIR)$(LIBDIR)/libcagefree.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	rm -f $(DESTDIR)$(LIBDIR)/libcagefree.so $(DESTDIR)$(LIBDIR)/libcagefree.a
	rm -f $(DESTDIR)$(PKGCONFIGDIR)/cagefree.pc
	rm -f $(addprefix $(DESTDIR)$(CMAKEDIR)/,$(CMAKE_FILES))
	-rmdir $(DESTDIR)$(CMAKEDIR) 2>/dev/null
	rm -f $(DESTDIR)$(BINDIR)/cagefree
	rm -f $(DESTDIR)$(MANDIR)/man1/cagefree.1 $(DESTDIR)$(MANDIR)/man3/libcagefree.3

# One baseline per minor release of this major version: the library must
# keep every one of them (docs/abi.md). abi-baseline writes this version's.
ABI_BASELINES := $(sort $(wildcard lib/abi/libcagefree.so.$(MAJOR).*.abi))
ABI_BASELINE := lib/abi/libcagefree.so.$(MAJOR).$(MINOR).abi

abi-check: $(SHARED)
	@test -n "$(ABI_BASELINES)" || { echo "abi: no baseline in lib/abi: make abi-baseline" >&2; exit 1; }
	@for b in $(ABI_BASELINES); do sh tests/abi.sh check $(SHARED) $$b || exit 1; done

abi-baseline: $(SHARED)
	@sh tests/abi.sh update $(SHARED) $(ABI_BASELINE)

# The HTML reference in docs/html/; as root on Debian tests/deps.sh installs
# doxygen, else it prints the command. A doxygen warning fails it.
docs:
	@sh tests/deps.sh docs
	doxygen docs/Doxyfile

clean:
	rm -rf build lib/libcagefree.so* $(STATIC) examples/cagefree $(EXAMPLE_BIN) $(OCTAVE_MEX)
