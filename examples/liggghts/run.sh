#!/bin/sh
# make -C examples dem: the paper's six experiments at the paper's scale with
# Debian's LIGGGHTS 3.8.0 (scripts in paper/, choices in ../README.md).
# Idempotent: every experiment is a chain of stages in $DEM/NAME/ (default
# $HOME/granheat-dem, outside the git tree); a finished stage leaves NAME.done, a
# running one a restart every 20000 steps (NAME.mid.restart), so re-running
# this script skips finished stages and resumes the others from their newest
# restart.  Finished experiments are assembled into ../data/paper_*.
#   LANES=2        how many jobs at once (one MPI rank each; default 2)
#   JOBS="a b"     only these jobs (default: all, in the order of the list below)
#   COMMIT=1       commit ../data/paper_* and state/ after each job (and the
#                  state every 25 min), only these files
# The state of an unfinished job is also kept in state/JOB.restart.gz (its
# newest finished stage), so a fresh clone or an empty $DEM resumes there.
here=$(cd "$(dirname "$0")" && pwd)
D=${DEM:-$HOME/granheat-dem}
S=$D/scripts
NICE=${NICE:-15}
DT=${DT:-5e-7}   # time step, s: 19 % of the Rayleigh time of the smallest sphere
mkdir -p "$S"
cp "$here"/paper/*.in "$here"/paper/walls.sh "$S"/
sh "$here/../../tests/deps.sh" liggghts || exit 1
log() { echo "$(date -u +%FT%TZ) $*" >> "$D/progress.log"; }

# stage DIR NAME SCRIPT PREV_RESTART VARS...: run one stage unless done
stage() {
	dir=$1 name=$2 script=$3 prev=$4; shift 4
	[ -f "$dir/$name.done" ] && return 0
	mkdir -p "$dir"
	[ -d "$dir/stl" ] || [ -z "$prev" ] || cp -r "$(dirname "$prev")/stl" "$dir/"
	if [ -f "$dir/$name.mid.restart" ]; then init=resume.in rs=$dir/$name.mid.restart
	elif [ -n "$prev" ]; then init=resume.in rs=$prev
	else init=fresh.in rs=none; fi
	# the step and simulated time of the starting state (older restarts
	# without a .time file were written at dt 2.5e-7)
	s0=0 t0=0
	[ $rs = none ] || { s0=$(cat "$rs.step"); t0=$(cat "$rs.time" 2>/dev/null || awk -v s=$s0 'BEGIN { printf "%.10g", s * 2.5e-7 }'); }
	log "$dir $name start from $rs"
	w0=$(date +%s)
	(cd "$S" && nice -n "$NICE" liggghts -in "$script" -var dir "$dir" -var stage "$name" \
		-var init $init -var rs "$rs" -var s0 $s0 -var t0 $t0 -var dt $DT -var ch "${ch_:-500}" -var nmid "${nmid_:-40}" "$@" \
		-echo none -log "$dir/$name.log" > "$dir/$name.screen" 2>&1)
	rc=$?
	if [ $rc -ne 0 ] || [ ! -f "$dir/$name.restart" ]; then
		log "$dir $name FAILED (rc $rc), see $dir/$name.screen"
		return 1
	fi
	touch "$dir/$name.done"
	rm -f "$dir/$name.mid.restart" "$dir/$name.mid.restart.step" "$dir/$name.mid.restart.time"
	log "$dir $name done in $(( $(date +%s) - w0 )) s, step $(cat "$dir/$name.restart.step")"
}
# hold DIR NAME PREV TIME CKPT SX SY SZ V MU MUR: servo-hold the stresses for TIME (s)
hold() {
	[ -f "$1/$2.done" ] && return 0
	end=$(awk -v s=$(cat "$3.step") -v T=$4 -v dt=$DT 'BEGIN { printf "%d", s + T / dt + 0.5 }')
	stage "$1" "$2" hold.in "$3" -var end $end -var ckpt $5.in -var Sx $6 -var Sy $7 -var Sz $8 \
		-var Vx $9 -var Vy $9 -var Vz $9 -var Kp 0.5 -var Ki 0 -var mu ${10} -var mur ${11}
}
# prep DIR N LX LY LZ ZF MU MUR PHISTOP SEEDSET PSTAGE MU_TEST: compaction
# (walls at constant speed, z zf times faster) to 10 kPa mean stress or
# porosity PHISTOP; servo to PSTAGE (Pa); s0 (a checkpoint) with the test's
# friction MU_TEST (rolling 0)
prep() {
	stage "$1" prep prepA.in "" -var N $2 -var Lx $3 -var Ly $4 -var Lz $5 -var zf $6 \
		-var mu $7 -var mur $8 -var phistop $9 -var seedset ${10} -var vA 0.2 -var pstop 1e4 || return 1
	hold "$1" prepB "$1/prep.restart" 0.005 save ${11} ${11} ${11} 0.2 $7 $8 || return 1
	hold "$1" s0 "$1/prepB.restart" 0.003 checkpoint ${11} ${11} ${11} 0.2 ${12} 0
}
# path NAME RATIO: nine stress steps of sigma_z (100 to 1500 kPa), sigma_x =
# sigma_y = sigma_z / RATIO, frictionless, 7.5 ms each
path() {
	d=$D/$1 p=$D/prep_cube/s0.restart
	mkdir -p "$d"; cp "$D/prep_cube/s0.walls" "$D/prep_cube/s0.dump" "$d/"
	for k in 1 2 3 4 5 6 7 8 9; do
		sz=$((100000 + 175000 * (k - 1)))
		sx=$(awk -v s=$sz -v r=$2 'BEGIN { printf "%.10g", s / r }')
		hold "$d" s$k "$p" 0.0075 checkpoint $sx $sx $sz 0.2 0 0 || return 1
		p=$d/s$k.restart
	done
}
# shear NAME PREPDIR AX AXN SG RATE: a triaxial test from PREPDIR/s0 at 100 kPa
# confinement, strain rate RATE (1/s) of axis AX (sign SG: 1 compression); the
# confining walls: PI servo, top speed VC (1 m/s), kp KP (0.5), ki KI (3000 /s)
shear() {
	d=$D/$1 p=$2/s0.restart
	mkdir -p "$d"; cp "$2/s0.walls" "$2/s0.dump" "$d/"
	L0=$(awk -F'\t' -v a=$3 '{ print (a == "z") ? $9 - $8 : $5 - $4 }' "$d/s0.walls")
	Vm=$(awk -v r=$6 -v L=$L0 'BEGIN { printf "%.6g", r * L }')
	# chunks of 0.025 % strain (the checkpoint overshoot), a restart every 20000 steps
	ch_=$(awk -v r=$6 -v dt=$DT 'BEGIN { print int(2.5e-4 / (r * dt)) }'); nmid_=$((20000 / ch_))
	for e in 0.25 0.5 0.75 1 2 3 4 5 10 15 20 25 30; do
		stage "$d" e$e shear.in "$p" -var ax $3 -var axn $4 -var sg $5 -var L0 $L0 -var e $e \
			-var Vm $Vm -var Vc ${VC:-1.0} -var Kp ${KP:-0.5} -var Ki ${KI:-3000} -var Sc 1e5 \
			-var mu 0.5 -var mur 0 || return 1
		p=$d/e$e.restart
	done
	ch_=500 nmid_=40
}

# --- jobs: NAME DEPS, the order in which free lanes pick them
JOBLIST="prep_dense: prep_cube: prep_loose: triax_dense:prep_dense iso:prep_cube
latext:prep_dense k0:prep_cube triax_loose:prep_loose latcomp:prep_dense
prep_dense2: triax_dense2:prep_dense2 triax_dense_slow:prep_dense
prep_dense3: triax_dense3:prep_dense3 prep_dense4: triax_dense4:prep_dense4
triax_dense2_slow:prep_dense2"
SHEAR_STAGES="e0.25 e0.5 e0.75 e1 e2 e3 e4 e5 e10 e15 e20 e25 e30"
PATH_STAGES="s1 s2 s3 s4 s5 s6 s7 s8 s9"
stages() {  # the checkpoint stages of a job, in order (s0 from its preparation)
	case $1 in
	prep_*) echo s0 ;;
	iso|k0) echo s0 $PATH_STAGES ;;
	*) echo s0 $SHEAR_STAGES ;;
	esac
}
out() { case $1 in prep_*) echo "$1" ;; *) echo "paper_$1" ;; esac; }
job() {
	case $1 in
	prep_dense) prep "$D/prep_dense" 9549 0.015 0.015 0.030 2 0 0 0 1 1e5 0.5 ;;
	prep_dense2) prep "$D/prep_dense2" 9549 0.015 0.015 0.030 2 0 0 0 2 1e5 0.5 ;;
	prep_dense3) prep "$D/prep_dense3" 9549 0.015 0.015 0.030 2 0 0 0 3 1e5 0.5 ;;
	prep_dense4) prep "$D/prep_dense4" 9549 0.015 0.015 0.030 2 0 0 0 4 1e5 0.5 ;;
	prep_loose) prep "$D/prep_loose" 9549 0.015 0.015 0.030 2 0.95 0.1 0.432 1 1e5 0.5 ;;
	prep_cube) prep "$D/prep_cube" 5968 0.015 0.015 0.015 1 0 0 0.40 1 1e4 0 ;;
	iso) path paper_iso 1 ;;
	k0) path paper_k0 1.2 ;;
	triax_dense) shear paper_triax_dense "$D/prep_dense" z 3 1 ${RATE_TAC:-20} ;;
	triax_dense2) shear paper_triax_dense2 "$D/prep_dense2" z 3 1 ${RATE_TAC:-20} ;;
	triax_dense3) shear paper_triax_dense3 "$D/prep_dense3" z 3 1 ${RATE_TAC:-20} ;;
	triax_dense4) shear paper_triax_dense4 "$D/prep_dense4" z 3 1 ${RATE_TAC:-20} ;;
	triax_dense_slow) shear paper_triax_dense_slow "$D/prep_dense" z 3 1 $(awk -v r=${RATE_TAC:-20} 'BEGIN { print r / 10 }') ;;
	triax_dense2_slow) shear paper_triax_dense2_slow "$D/prep_dense2" z 3 1 $(awk -v r=${RATE_TAC:-20} 'BEGIN { print r / 10 }') ;;
	triax_loose) shear paper_triax_loose "$D/prep_loose" z 3 1 ${RATE_LOOSE:-19} ;;
	latext) shear paper_latext "$D/prep_dense" x 1 -1 ${RATE_LE:-8} ;;
	latcomp) shear paper_latcomp "$D/prep_dense" x 1 1 ${RATE_LC:-10} ;;
	esac
}
# assemble JOB: the wall table and dump of the finished checkpoints into ../data
assemble() {
	aj=$1 ao=$(out $1); ad=$D/$ao
	case $aj in prep_*) return 0 ;; esac
	{ printf 'stage\tstep\ttime\txlo\txhi\tylo\tyhi\tzlo\tzhi\tsx\tsy\tsz\tporosity\n'
	  for as_ in $(stages $aj); do [ -f "$ad/$as_.walls" ] && cat "$ad/$as_.walls"; done; } > "$here/../data/${ao}_walls.tsv.tmp"
	mv "$here/../data/${ao}_walls.tsv.tmp" "$here/../data/${ao}_walls.tsv"
	for as_ in $(stages $aj); do [ -f "$ad/$as_.dump" ] && cat "$ad/$as_.dump"; done | gzip -9 > "$here/../data/$ao.dump.gz.tmp"
	mv "$here/../data/$ao.dump.gz.tmp" "$here/../data/$ao.dump.gz"
}
# keep JOB: its newest finished stage's restart into state/ (gzipped); for a
# preparation also its s0 checkpoint (the first frame of its tests)
keep() {
	kj=$1 ko=$(out $1); kd=$D/$ko; klast=
	for ks in prep prepB $(stages $kj); do [ -f "$kd/$ks.done" ] && klast=$ks; done
	[ -n "$klast" ] || return 0
	[ "$(cut -d' ' -f1-2 "$here/state/$kj.stage" 2>/dev/null)" = "$klast $(cat "$kd/$klast.restart.step")" ] && return 0
	mkdir -p "$here/state"
	gzip -c "$kd/$klast.restart" > "$here/state/$kj.restart.gz.tmp" && mv "$here/state/$kj.restart.gz.tmp" "$here/state/$kj.restart.gz"
	echo "$klast $(cat "$kd/$klast.restart.step") $(cat "$kd/$klast.restart.time" 2>/dev/null)" > "$here/state/$kj.stage"
	case $kj in prep_*) [ -f "$kd/s0.done" ] && cp "$kd/s0.walls" "$here/state/$kj.s0.walls" &&
		gzip -9 -c "$kd/s0.dump" > "$here/state/$kj.s0.dump.gz" ;; esac
}
statefiles() {  # the committed state files of JOB
	for f in "$1.restart.gz" "$1.stage" "$1.s0.walls" "$1.s0.dump.gz" finished; do
		[ -f "$here/state/$f" ] && echo "examples/liggghts/state/$f"
	done
}
commit() {  # commit FILES... (ours only), retrying while another commit runs
	[ "${COMMIT:-0}" = 1 ] || return 0
	for i in 1 2 3 4 5 6 7 8 9 10; do
		(cd "$here/../.." && git add -- "$@" && git commit -q -m "$MSG" -- "$@") >> "$D/git.log" 2>&1 && return 0
		sleep 7
	done
	log "commit failed: $*"
}
# seed JOB: an empty $DEM/JOB from state/ and ../data (a new machine or session)
seed() {
	sj=$1 so=$(out $1); sd=$D/$so
	[ -d "$sd" ] || [ ! -f "$here/state/$sj.stage" ] || {
		mkdir -p "$sd"; set -- $(cat "$here/state/$sj.stage")
		gunzip -c "$here/state/$sj.restart.gz" > "$sd/$1.restart"; echo "$2" > "$sd/$1.restart.step"
		[ -z "$3" ] || echo "$3" > "$sd/$1.restart.time"
		for ss in prep prepB $(stages $sj); do touch "$sd/$ss.done"; [ $ss = $1 ] && break; done
		case $sj in
		prep_*) [ -f "$here/state/$sj.s0.walls" ] && cp "$here/state/$sj.s0.walls" "$sd/s0.walls" &&
			gunzip -c "$here/state/$sj.s0.dump.gz" > "$sd/s0.dump" ;;
		*)	awk -F'\t' -v sd="$sd" 'NR > 1 { f = sd "/" $1 ".walls"; print > f; close(f) }' "$here/../data/${so}_walls.tsv"
			gunzip -c "$here/../data/$so.dump.gz" | awk -v sd="$sd" -v w="$here/../data/${so}_walls.tsv" '
				BEGIN { while ((getline l < w) > 0) { split(l, a, "\t"); st[a[2]] = a[1] } }
				/^ITEM: TIMESTEP/ { getline n; f = sd "/" st[n] ".dump"; print "ITEM: TIMESTEP" > f; print n > f; next }
				{ print > f }' ;;
		esac
		sh "$S/walls.sh" "$sd/stl" 0.036 0 0.015 0 0.015 0 0.030   # topology only: meshes come from the restart
		log "$sj seeded from state/ at stage $1"
	}
}
jobdone() { [ -f "$D/jobs/$1.done" ] || grep -qx "$1" "$here/state/finished" 2>/dev/null; }
alive() { [ -n "$1" ] && grep -q run.sh "/proc/$1/cmdline" 2>/dev/null; }
runjob() {  # run JOB under its lock; 0 if it ran to the end, 1 if busy, 2 if failed
	j=$1 dep=$2
	mkdir "$D/jobs/$j.lock" 2>/dev/null || return 1
	seed $j; [ -z "$dep" ] || seed $dep
	log "job $j start"
	( job $j; rc=$?; assemble $j; keep $j; exit $rc ) &
	jp=$!; echo $jp > "$D/jobs/$j.lock/pid"
	lastc=$(date +%s)
	while kill -0 $jp 2>/dev/null; do
		sleep 20
		# the state of a long job, committed every 25 min
		if [ $(( $(date +%s) - lastc )) -ge 1500 ] && kill -0 $jp 2>/dev/null; then
			keep $j
			MSG="examples: DEM state of $j (unfinished)" commit $(statefiles $j)
			lastc=$(date +%s)
		fi
	done
	wait $jp; rc=$?
	rm -rf "$D/jobs/$j.lock"
	[ $rc -eq 0 ] || { log "job $j FAILED"; touch "$D/jobs/$j.failed"; return 2; }
	touch "$D/jobs/$j.done"
	grep -qx "$j" "$here/state/finished" 2>/dev/null || echo "$j" >> "$here/state/finished"
	o=$(out $j)
	case $j in
	prep_*) MSG="examples: DEM preparation $j finished (state)" commit $(statefiles $j) ;;
	*) MSG="examples: DEM experiment $o finished" commit "examples/data/$o.dump.gz" "examples/data/${o}_walls.tsv" $(statefiles $j) ;;
	esac
	log "job $j done"
	return 0
}
lane() {
	while :; do
		left=0 ran=0
		for e in $JOBLIST; do
			j=${e%%:*} dep=${e#*:}
			[ -z "$JOBS" ] || case " $JOBS " in *" $j "*) ;; *) continue ;; esac
			jobdone $j && continue
			[ -f "$D/jobs/$j.failed" ] && continue
			[ -z "$dep" ] || [ ! -f "$D/jobs/$dep.failed" ] || continue
			left=1
			[ -z "$dep" ] || jobdone $dep || continue
			runjob $j "$dep" && ran=1 && break
		done
		[ $left = 0 ] && return 0
		[ $ran = 1 ] || sleep 30
	done
}
mkdir -p "$D/jobs" "$here/state"
# locks of jobs whose runner is gone (a stopped session), and failure marks
for l in "$D"/jobs/*.lock; do [ -d "$l" ] && ! alive "$(cat "$l/pid" 2>/dev/null)" && rm -rf "$l"; done
rm -f "$D"/jobs/*.failed
n=0
while [ $n -lt ${LANES:-2} ]; do lane & n=$((n + 1)); sleep 2; done
wait
log "run.sh: all jobs done"
