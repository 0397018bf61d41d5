# granheat -- plain POSIX make.  `make`, `make test`, `make demo`, `make install`.
#
# A tool is tools/NAME.c, listed in TOOLS (and in CHOLMOD_TOOLS if it
# solves); a library file is lib/NAME.c, listed in LIBSRC.  The rules of
# the build directory $(B) are written from these lists into $(B)/rules.mk;
# the compiler writes the headers each file includes beside its object
# (-MMD -MP: $(B)/NAME.d, read by rules.mk), so `make` rebuilds what
# changed and nothing else.
.POSIX:

PREFIX = /usr/local
DESTDIR =
MANDIR = $(PREFIX)/share/man
CC = cc
OPT = -O2 -g
SANITIZE = 0
SAN_0 =
SAN_1 = -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=undefined
B_0 = build
B_1 = build-san
B = $(B_$(SANITIZE))
# SuiteSparse 5.x on Debian ships no pkg-config file: headers are in
# /usr/include/suitesparse; a pkg-config file, if any, wins.
SS_CFLAGS = `pkg-config --cflags cholmod 2>/dev/null || echo -I/usr/include/suitesparse`
SS_LIBS = `pkg-config --libs cholmod 2>/dev/null || echo -lcholmod -lsuitesparseconfig`
CFLAGS = -std=c11 -Wall -Wextra -pedantic $(OPT) $(SAN_$(SANITIZE))
LDLIBS = -lz -lm
GH_CFLAGS = $(CFLAGS) $(SS_CFLAGS) -Ilib -Itools

TOOLS = gh-read gh-cat gh-neighbors gh-resist gh-solve gh-directed gh-stats gh-vtk gh-transient
CHOLMOD_TOOLS = gh-solve gh-transient
LIBSRC = lib/util.c lib/stream.c lib/frame.c lib/meta.c lib/textread.c lib/textfield.c \
	lib/dump.c lib/xyzr.c lib/tsvread.c lib/particles.c lib/cells.c \
	lib/scene.c lib/scenefile.c lib/resolve.c lib/scenemeta.c lib/edge.c lib/sample.c \
	lib/plates.c lib/network.c lib/pairsearch.c lib/assemble.c lib/conduct.c lib/element.c \
	lib/element_green.c lib/element_gas.c lib/element_build.c lib/element_assemble.c \
	lib/element_op.c lib/element_cg.c \
	lib/directed.c lib/leastpath.c lib/solver.c lib/cg.c \
	lib/linalg.c lib/transient.c lib/vtkparse.c lib/vtklegacy.c lib/xmllex.c \
	lib/vtkxml.c lib/vtk.c lib/csv.c lib/stage_frame.c lib/stage_neighbors.c \
	lib/stage_resist.c lib/stage_solve.c lib/stage_warm.c \
	lib/stage_directed.c lib/stage_stats.c lib/stage_read.c lib/stage_transient.c
TOOLSRC = tools/tool.c
MAN1 = man/gh-read.1 man/gh-cat.1 man/gh-neighbors.1 man/gh-resist.1 \
	man/gh-solve.1 man/gh-directed.1 man/gh-stats.1 man/gh-vtk.1 man/gh-transient.1
MAN5 = man/gh-format.5 man/gh-scene.5
MAN7 = man/gh-physics.7
MAN3 = man/granheat.3
# the Python package (python/granheat, granheat(3)) for `make install`:
# Debian's site directory for /usr/local; `make install-python` puts it in
# PYTHON's own site-packages
PYDIR = $(PREFIX)/lib/python3/dist-packages

all: tools lib

# libgranheat.so: every lib/ file and the C API's, APISRC (granheat.h,
# man/granheat.3), in one position-independent link, apart from the tools'
# objects; only the API's symbols are exported
SONAME = libgranheat.so.0
LIBHDR = lib/gh.h lib/frame.h lib/element_int.h lib/vtk.h lib/granheat.h lib/vtkparse.h lib/text.h lib/scene.h \
	lib/stage.h lib/stage_solve.h lib/api_int.h
APISRC = lib/api.c lib/api_opts.c lib/api_frame.c lib/api_read.c lib/api_net.c \
	lib/api_solve.c lib/api_directed.c lib/api_stats.c \
	lib/api_transient.c
lib: $(B)/libgranheat.so
$(B)/libgranheat.so: Makefile $(LIBSRC) $(APISRC) $(LIBHDR)
	@mkdir -p $(B)
	@echo cc -shared -o $@
	@$(CC) $(GH_CFLAGS) -fPIC -fvisibility=hidden -shared -Wl,-soname,$(SONAME) \
	  $(LIBSRC) $(APISRC) -o $@ $(SS_LIBS) $(LDLIBS)
	@ln -sf libgranheat.so $(B)/$(SONAME)

# the rules of $(B), from the lists above; remade when this file changes
tools: $(B)/rules.mk
	@$(MAKE) -s -f $(B)/rules.mk B="$(B)" CC="$(CC)" GH_CFLAGS="$(GH_CFLAGS)" \
	  SS_LIBS="$(SS_LIBS)" LDLIBS="$(LDLIBS)" all

$(B)/rules.mk: Makefile
	@mkdir -p $(B)
	@{ echo '# written by make from the Makefile: do not edit'; \
	  echo '.POSIX:'; \
	  printf 'all:'; for t in $(TOOLS); do printf ' $$(B)/%s' $$t; done; echo; \
	  objs=""; deps=""; \
	  for f in $(LIBSRC) $(TOOLSRC); do \
	    o=$(B)/`basename $$f .c`.o; \
	    case $$f in lib/*) objs="$$objs $$o" ;; esac; \
	    deps="$$deps $(B)/`basename $$f .c`.d"; \
	    echo "$$o: $$f"; \
	    echo "	@echo cc -c $$f; \$$(CC) \$$(GH_CFLAGS) -MMD -MP -MF $(B)/`basename $$f .c`.d -c $$f -o $$o"; \
	  done; \
	  echo "$(B)/libgh.a:$$objs"; \
	  echo "	@rm -f \$$@; ar rcs \$$@$$objs"; \
	  for t in $(TOOLS); do \
	    ss=""; for c in $(CHOLMOD_TOOLS); do [ $$c = $$t ] && ss=' $$(SS_LIBS)'; done; \
	    deps="$$deps $(B)/$$t.d"; \
	    echo "$(B)/$$t: tools/$$t.c $(B)/tool.o $(B)/libgh.a"; \
	    echo "	@echo cc tools/$$t.c; \$$(CC) \$$(GH_CFLAGS) -MMD -MP -MF $(B)/$$t.d -MT $(B)/$$t tools/$$t.c $(B)/tool.o $(B)/libgh.a$$ss \$$(LDLIBS) -o \$$@"; \
	  done; \
	  echo "$(B)/unit: tests/unit.c $(B)/tool.o $(B)/libgh.a"; \
	  echo "	@\$$(CC) \$$(GH_CFLAGS) -MMD -MP -MF $(B)/unit.d -MT $(B)/unit tests/unit.c $(B)/tool.o $(B)/libgh.a \$$(SS_LIBS) \$$(LDLIBS) -o \$$@"; \
	  echo "# the headers each file includes, as the compiler found them"; \
	  echo "-include$$deps $(B)/unit.d"; \
} > $(B)/rules.mk

# Install on Debian (apt-get) what the build, the tests, the demo, the
# README's commands and the examples use, when missing (tests/deps.sh lists
# them); what it cannot install stops it with one line naming the package.
# tests/deps.sh installs, where missing, Debian's libsuitesparse-dev
# zlib1g-dev python3-numpy python3-scipy python3-pandas python3-vtk9
# python3-venv gnuplot-nox parallel valgrind (and OpenBLAS when it can)
deps:
	@sh tests/deps.sh

test: deps
	@$(MAKE) tools SANITIZE=$(SANITIZE)
	@[ "$(SANITIZE)" = 1 ] || $(MAKE) -s lib
	@$(MAKE) -s -f $(B)/rules.mk B="$(B)" CC="$(CC)" GH_CFLAGS="$(GH_CFLAGS)" \
	  SS_LIBS="$(SS_LIBS)" LDLIBS="$(LDLIBS)" $(B)/unit
	@sh tests/run.sh $(B)

test-san:
	@$(MAKE) test SANITIZE=1

demo: deps
	@$(MAKE) tools
	@sh examples/demo.sh $(B)

bench: deps
	@$(MAKE) tools
	@sh bench/run.sh $(B)

# the finite-element reference (bench/fem/README.md): installs gmsh and
# DOLFINx when missing, rewrites bench/results/fem.tsv; hours, not in test
fem: deps
	@$(MAKE) tools
	@GH_BIN=`pwd`/$(B) sh bench/fem/run.sh

valgrind: deps
	@$(MAKE) tools
	@sh tests/deps.sh valgrind
	@sh tests/valgrind.sh $(B)

# AFL++ on every reader, FUZZ_SECONDS each (default 60)
fuzz:
	@sh tests/fuzz/run.sh

install: tools lib
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(MANDIR)/man1 \
	  $(DESTDIR)$(MANDIR)/man3 $(DESTDIR)$(MANDIR)/man5 \
	  $(DESTDIR)$(MANDIR)/man7 $(DESTDIR)$(PYDIR)
	for t in $(TOOLS); do cp $(B)/$$t $(DESTDIR)$(PREFIX)/bin/; done
	cp $(MAN1) $(DESTDIR)$(MANDIR)/man1/
	cp $(MAN3) $(DESTDIR)$(MANDIR)/man3/
	$(MAKE) -s install-lib install-python PURELIB="$(PYDIR)"
	cp $(MAN5) $(DESTDIR)$(MANDIR)/man5/
	cp $(MAN7) $(DESTDIR)$(MANDIR)/man7/

uninstall:
	for t in $(TOOLS); do rm -f $(DESTDIR)$(PREFIX)/bin/$$t; done
	for m in $(MAN1); do rm -f $(DESTDIR)$(MANDIR)/man1/`basename $$m`; done
	for m in $(MAN3); do rm -f $(DESTDIR)$(MANDIR)/man3/`basename $$m`; done
	$(MAKE) -s uninstall-lib uninstall-python PURELIB="$(PYDIR)"
	for m in $(MAN5); do rm -f $(DESTDIR)$(MANDIR)/man5/`basename $$m`; done
	for m in $(MAN7); do rm -f $(DESTDIR)$(MANDIR)/man7/`basename $$m`; done

# libgranheat.so.0 and granheat.h for C programs (cc prog.c -lgranheat)
LIBDIR = $(PREFIX)/lib
INCDIR = $(PREFIX)/include
install-lib: lib
	mkdir -p $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR)
	cp $(B)/libgranheat.so $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libgranheat.so
	cp lib/granheat.h $(DESTDIR)$(INCDIR)/

uninstall-lib:
	rm -f $(DESTDIR)$(LIBDIR)/$(SONAME) $(DESTDIR)$(LIBDIR)/libgranheat.so \
	  $(DESTDIR)$(INCDIR)/granheat.h

# the Python package (python/granheat, its stream module lib/granheat.py,
# a copy of libgranheat.so) into PYTHON's own site-packages: a venv's, a
# pyenv's, Debian's /usr/local one; or `pip install .` (pyproject.toml)
PYTHON = python3
PURELIB = `$(PYTHON) -c 'import sysconfig; print(sysconfig.get_path("purelib"))'`
install-python: lib
	d=$(DESTDIR)$(PURELIB)/granheat; mkdir -p $$d && \
	  cp python/granheat/__init__.py python/granheat/_core.py $$d/ && \
	  cp lib/granheat.py $$d/stream.py && cp $(B)/libgranheat.so $$d/
	rm -f $(DESTDIR)$(PURELIB)/granheat.py

uninstall-python:
	d=$(DESTDIR)$(PURELIB)/granheat; rm -rf $$d/__pycache__ && \
	  rm -f $$d/__init__.py $$d/_core.py $$d/stream.py $$d/libgranheat.so && \
	  { [ ! -d $$d ] || rmdir $$d; }

clean:
	rm -rf build build-san build-fuzz

.PHONY: all tools lib install-lib uninstall-lib install-python uninstall-python deps test test-san demo bench fem fuzz valgrind install uninstall clean
