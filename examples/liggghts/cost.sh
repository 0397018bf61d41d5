#!/bin/sh
# cost.sh [DEM]: the DEM cost per job from the run state in $DEM (default
# $HOME/granheat-dem): TSV job, particles, steps (from the restart files: the last
# stage's step minus the starting state's), logged_steps and loop_s (the sum
# of the LIGGGHTS "Loop time" lines: wall seconds of the time stepping, on
# whatever share of a core the run got; a stage resumed from a mid-stage
# restart logs only its last piece, so logged_steps < steps there), and
# steps_per_s (logged_steps / loop_s).
#   sh liggghts/cost.sh > figures/dem_cost.tsv
D=${1:-${DEM:-$HOME/granheat-dem}}
LC_ALL=C
export LC_ALL
printf 'job\tparticles\tsteps\tlogged_steps\tloop_s\tsteps_per_s\n'
for d in "$D"/prep_* "$D"/paper_*; do
	[ -d "$d" ] || continue
	ls "$d"/*.log >/dev/null 2>&1 || continue
	s1=$(cat "$d"/*.restart.step 2>/dev/null | sort -n | tail -1)
	s0=0
	case $(basename "$d") in paper_*) s0=$(cut -f2 "$d/s0.walls") ;; esac
	awk -v j="$(basename "$d")" -v st=$((s1 - s0)) '
		/^Loop time of / { t += $4; s += $9; n = $12 }
		END { printf "%s\t%d\t%d\t%d\t%.0f\t%.0f\n", j, n, st, s, t, (t > 0) ? s / t : 0 }' "$d"/*.log
done
