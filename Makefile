# granheat -- plain POSIX make.  `make`, `make test`, `make demo`, `make install`.
.POSIX:

PREFIX = /usr/local
DESTDIR =
MANDIR = $(PREFIX)/share/man
CC = cc
OPT = -O2 -g
SANITIZE = 0
SAN_0 =
SAN_1 = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
B_0 = build
B_1 = build-san
B = $(B_$(SANITIZE))
# SuiteSparse 5.x on Debian ships no pkg-config file: headers are in
# /usr/include/suitesparse; a pkg-config file, if any, wins.
SS_CFLAGS = `pkg-config --cflags cholmod 2>/dev/null || echo -I/usr/include/suitesparse`
SS_LIBS = `pkg-config --libs cholmod 2>/dev/null || echo -lcholmod -lsuitesparseconfig`
CFLAGS = -std=c11 -Wall -Wextra -pedantic $(OPT) $(SAN_$(SANITIZE))
LDLIBS = -lz -lm
GH_CFLAGS = $(CFLAGS) $(SS_CFLAGS) -Ilib

TOOLS = gh-read gh-cat gh-neighbors gh-resist gh-solve gh-directed gh-stats gh-vtk
LIBSRC = lib/util.c lib/stream.c lib/dump.c lib/cells.c lib/physics.c \
	lib/plates.c lib/solver.c lib/linalg.c
MAN1 = man/gh-read.1 man/gh-cat.1 man/gh-neighbors.1 man/gh-resist.1 \
	man/gh-solve.1 man/gh-directed.1 man/gh-stats.1 man/gh-vtk.1
MAN5 = man/gh-format.5 man/gh-scene.5

all: tools

tools: $(LIBSRC) lib/gh.h
	@mkdir -p $(B)
	@for f in $(LIBSRC); do o=$(B)/`basename $$f .c`.o; \
	  if [ ! -f $$o ] || [ $$f -nt $$o ] || [ lib/gh.h -nt $$o ]; then \
	    echo "$(CC) -c $$f"; $(CC) $(GH_CFLAGS) -c $$f -o $$o || exit 1; fi; done
	@ar rcs $(B)/libgh.a $(B)/util.o $(B)/stream.o $(B)/dump.o $(B)/cells.o \
	  $(B)/physics.o $(B)/plates.o $(B)/solver.o $(B)/linalg.o
	@for t in $(TOOLS); do \
	  if [ ! -f $(B)/$$t ] || [ tools/$$t.c -nt $(B)/$$t ] || [ $(B)/libgh.a -nt $(B)/$$t ]; then \
	    echo "$(CC) tools/$$t.c"; ss=""; [ $$t = gh-solve ] && ss="$(SS_LIBS)"; \
	    $(CC) $(GH_CFLAGS) tools/$$t.c $(B)/libgh.a $$ss $(LDLIBS) -o $(B)/$$t || exit 1; fi; done

# Install the build dependencies on Debian when their headers are missing;
# OpenBLAS (CHOLMOD's supernodal kernels) when no optimised BLAS is there.
deps:
	@if [ ! -f /usr/include/suitesparse/cholmod.h ] && [ ! -f /usr/include/cholmod.h ] \
	  || [ ! -f /usr/include/zlib.h ]; then \
	  echo "granheat: installing libsuitesparse-dev zlib1g-dev"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y -qq libsuitesparse-dev zlib1g-dev >/dev/null; fi
	@if command -v apt-get >/dev/null && ! ls /usr/lib/*/libopenblas.so.0 >/dev/null 2>&1; then \
	  echo "granheat: installing libopenblas0-pthread"; \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libopenblas0-pthread >/dev/null \
	  || echo "granheat: no OpenBLAS: CHOLMOD runs on the reference BLAS"; fi

test: deps
	@$(MAKE) tools SANITIZE=$(SANITIZE)
	@$(CC) $(GH_CFLAGS) tests/unit.c $(B)/libgh.a $(SS_LIBS) $(LDLIBS) -o $(B)/unit
	@sh tests/run.sh $(B)

test-san:
	@$(MAKE) test SANITIZE=1

demo: deps
	@$(MAKE) tools
	@sh examples/demo.sh $(B)

bench: deps
	@$(MAKE) tools
	@sh bench/run.sh $(B)

valgrind: deps
	@$(MAKE) tools
	@command -v valgrind >/dev/null || apt-get install -y -qq valgrind >/dev/null
	@sh tests/valgrind.sh $(B)

# AFL++ on every reader, FUZZ_SECONDS each (default 60)
fuzz:
	@sh tests/fuzz/run.sh

install: tools
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	for t in $(TOOLS); do cp $(B)/$$t $(DESTDIR)$(PREFIX)/bin/; done
	cp $(MAN1) $(DESTDIR)$(MANDIR)/man1/
	cp $(MAN5) $(DESTDIR)$(MANDIR)/man5/

uninstall:
	for t in $(TOOLS); do rm -f $(DESTDIR)$(PREFIX)/bin/$$t; done

clean:
	rm -rf build build-san build-fuzz

.PHONY: all tools deps test test-san demo bench fuzz valgrind install uninstall clean
