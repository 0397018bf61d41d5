# make -C examples: the study over the bundled DEM samples, with plots
# (examples/out/).  make -C examples dem: the paper-scale DEM runs (LIGGGHTS,
# hours; resumes from the last restart); quick-dem: the 1000-sphere set.
# Parallel: make -C examples -j2 runs the experiments (one target each, a
# name of EXPS) and the other parts at once; combine joins them in the order
# of EXPS, so summary.tsv and fit.tsv are the same bytes as with -j1.
# EXPS="paper_iso paper_k0" (on the command line): only these experiments.
.POSIX:
B = build
EXPS != sh study.sh list
PARTS = periodic temps vtk

all: combine

# make deps first (gnuplot for the figures, and what the build needs): what
# it cannot install stops the run here, with one line, not at the figures
tools:
	@$(MAKE) -C .. deps tools

$(EXPS): tools
	@B=$(B) sh study.sh exp $@

$(PARTS): tools
	@B=$(B) sh study.sh $@

combine: $(EXPS) $(PARTS)
	@B=$(B) EXPS="$(EXPS)" sh study.sh combine

dem:
	@sh liggghts/run.sh

quick-dem:
	@sh liggghts/quick/run.sh

clean:
	rm -rf out

.PHONY: all tools combine $(EXPS) $(PARTS) dem quick-dem clean
