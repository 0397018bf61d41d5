# make -C examples: the study over the bundled DEM samples, with plots
# (examples/out/).  make -C examples dem: regenerate the samples (LIGGGHTS).
.POSIX:
B = build

all:
	@$(MAKE) -C .. tools
	@B=$(B) sh study.sh

dem:
	@sh liggghts/run.sh

clean:
	rm -rf out

.PHONY: all dem clean
