# make -C examples: the study over the bundled DEM samples, with plots
# (examples/out/).  make -C examples dem: the paper-scale DEM runs (LIGGGHTS,
# hours; resumes from the last restart); quick-dem: the 1000-sphere set.
.POSIX:
B = build

all:
	@$(MAKE) -C .. tools
	@B=$(B) sh study.sh

dem:
	@sh liggghts/run.sh

quick-dem:
	@sh liggghts/quick/run.sh

clean:
	rm -rf out

.PHONY: all dem quick-dem clean
