# What tests/t_hostile.sh and tests/t_hostile_read.sh share: the samples,
# the refused/finite/col helpers and the reference runs (sourced after lib.sh).
. "$top/tests/lib.sh"
E=$top/examples/data
# a walled LIGGGHTS sample of 1000 spheres, and a periodic LIGGGHTS cell of
# 1000 (bundled examples; the 6000-sphere test sample and a jittered FCC
# cell generated here stand in if they move)
k0=$E/k0_N1000_s2_iso100kPa.dump.gz
[ -f "$k0" ] || k0=$D/iso_N6000_s3_iso1500kPa.dump.gz
per=
for f in "$E/quick_periodic.dump.gz" "$E/paper_periodic.dump.gz"; do [ -f "$f" ] && per=$f && break; done
TO="timeout 20"

# ---- helpers ---------------------------------------------------------------
# chain IN STAGE...: the shell commands STAGE one after the other, each
# reading the previous one's output (the first reads IN); stops at the first
# that fails.  Sets crc (its exit, 0 if all passed), cstage; leaves $T/c.out
# (the last output) and $T/c.err (the last stage's stderr).
chain() {
	cp "$1" "$T/c.in"; shift
	crc=0 cstage=0
	for s in "$@"; do
		cstage=$((cstage + 1))
		$TO sh -c "$s" < "$T/c.in" > "$T/c.out" 2> "$T/c.err"
		crc=$?
		[ "$crc" -ne 0 ] && return 0
		cp "$T/c.out" "$T/c.in"
	done
}
_why() { head -c 300 "$1" | tr -c '[:print:]\n\t' '?' | tr '\n\t' '|  '; }
# _refusal CODES PAT: was the chain's failure a proper refusal? sets why
_refusal() {
	why=
	case " $1 " in *" $crc "*) ;; *)
		if [ "$crc" -eq 124 ]; then why="expected an end within 20 s, got a timeout in stage $cstage"
		else why="expected exit $1, got stage $cstage: exit $crc: $(_why "$T/c.err")"; fi
		return 1 ;;
	esac
	if [ "$(wc -l < "$T/c.err")" -ne 1 ]; then
		why="expected one line on stderr, got stage $cstage: $(wc -l < "$T/c.err") lines: $(_why "$T/c.err")"; return 1; fi
	if ! grep -q -- "$2" "$T/c.err"; then why="expected a message matching '$2', got stage $cstage: '$(_why "$T/c.err")'"; return 1; fi
	# every input here is small: "out of memory" is a wrong count, not a refusal
	if grep -q "out of memory" "$T/c.err"; then why="expected a message on the input, got stage $cstage: a bogus '$(_why "$T/c.err")'"; return 1; fi
	if [ -s "$T/c.out" ]; then why="expected nothing on stdout, got stage $cstage: $(wc -c < "$T/c.out") bytes"; return 1; fi
	return 0
}
# refused NAME CODES PAT IN STAGE...: some stage refuses (exit in CODES, one
# line matching PAT, empty stdout)
refused() {
	n=$1 codes=$2 pat=$3 in=$4; shift 4
	chain "$in" "$@"
	if [ "$crc" -eq 0 ]; then fail "$n" "expected a refusal (exit $codes, one line), got exit 0: $(_why "$T/c.out")"
	elif _refusal "$codes" "$pat"; then ok "$n"; else fail "$n" "$why"; fi
}
# accepted NAME IN CHECK STAGE...: every stage exits 0 and CHECK (a shell
# function of the last output file) holds
accepted() {
	n=$1 in=$2 chk=$3; shift 3
	chain "$in" "$@"
	why=
	if [ "$crc" -ne 0 ]; then fail "$n" "expected exit 0, got stage $cstage: exit $crc: $(_why "$T/c.err")"
	elif $chk "$T/c.out"; then ok "$n"; else fail "$n" "expected ${why:-$chk}, got: $(_why "$T/c.out")"; fi
}
# either NAME IN CHECK STAGE...: a refusal (exit 1 or 2, one line), or
# exit 0 with CHECK holding: never a crash, a timeout, or a wrong number
either() {
	n=$1 in=$2 chk=$3; shift 3
	chain "$in" "$@"
	why=
	if [ "$crc" -eq 0 ]; then
		if $chk "$T/c.out"; then ok "$n"; else fail "$n" "expected a refusal or ${why:-$chk}, got exit 0 with: $(_why "$T/c.out")"; fi
	elif _refusal "1 2" ""; then ok "$n"; else fail "$n" "$why"; fi
}
# finite FILE: no nan or inf anywhere (a tool never prints them with exit 0)
finite() {
	why="no nan or inf"
	! grep -qiwE 'nan|inf|infinity' "$1"
}
# no_nan FILE: no nan (gh-directed's R = inf, with a message, is its answer
# for a sample without a path, as k_eff = 0 is gh-solve's)
no_nan() { why="no nan"; ! grep -qiw 'nan' "$1"; }
# a virtual memory limit for a command, except under ASan (which reserves
# terabytes of address space at start)
if grep -q __asan_init "$(command -v gh-read)" 2>/dev/null; then vlimit=; else vlimit="ulimit -v 4000000 2>/dev/null;"; fi
# col FILE NAME [ROW]: a column of a TSV with a header line (row from 1)
col() { awk -F'\t' -v c="$2" -v r="${3:-1}" 'NR==1{for(i=1;i<=NF;i++) if($i==c) k=i; next}
	NR==r+1{print (k ? $k : "NOCOLUMN")}' "$1"; }
# close A B REL: |A - B| <= REL |B|, both finite
close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN{ if (a !~ /^[-+0-9.eE]+$/ || b !~ /^[-+0-9.eE]+$/) exit 1;
	d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= t * m) }'; }
# same_col FILE REFFILE COLUMN REL: the column equal row by row, finite
same_col() {
	paste "$1" "$2" > "$T/pp" || return 1
	nA=$(awk -F'\t' 'NR==1{print NF; exit}' "$1")
	why="column $3 equal to the reference"
	awk -F'\t' -v c="$3" -v t="$4" -v n="$nA" 'NR==1{for(i=1;i<=n;i++) if($i==c) k=i; if(!k) {bad=1; exit} next}
	{ a=$k; b=$(k+n); if (a !~ /^[-+0-9.eE]+$/ || b !~ /^[-+0-9.eE]+$/) {bad=1; exit}
	  d=a-b; if(d<0)d=-d; m=b<0?-b:b; if (d > t*m) {bad=1; exit} rows++ }
	END{ exit bad || !(rows > 0) }' "$T/pp"
}

# ---- inputs ----------------------------------------------------------------
$TO gh-read "$k0" > "$T/s.gh"
$TO gh-neighbors < "$T/s.gh" > "$T/n.gh"
$TO gh-resist < "$T/n.gh" > "$T/r.gh"
$TO gh-solve -a < "$T/r.gh" > "$T/k.ref"
$TO gh-directed -a < "$T/r.gh" > "$T/R.ref"
if [ -n "$per" ]; then zcat "$per" > "$T/per.dump"; else
python3 - > "$T/per.dump" <<'EOF2'
import random
random.seed(14)
n, a = 5, 1e-3
r = a / 8 ** 0.5 * 1.004          # FCC: touching at a / sqrt 8, overlap 0.4 %
base = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]
print("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS pp pp pp" % (4 * n ** 3))
for _ in range(3):
    print("0 %r" % (n * a))
print("ITEM: ATOMS id type x y z radius")
k = 0
for i in range(n):
    for j in range(n):
        for l in range(n):
            for b in base:
                k += 1
                p = [((c + d) * a + random.uniform(-1, 1) * 2e-6) % (n * a) for c, d in zip((i, j, l), b)]
                print(k, 1, "%r %r %r" % tuple(p), repr(r * (1 + random.uniform(-0.002, 0.002))))
EOF2
fi
L=$(awk 'NR==6{print $2 - $1}' "$T/per.dump")
$TO gh-read "$T/per.dump" | $TO gh-neighbors | $TO gh-resist > "$T/pr.gh"
$TO gh-solve -a < "$T/pr.gh" > "$T/pk.ref"
$TO gh-directed -a < "$T/pr.gh" > "$T/pR.ref"
: > "$T/empty"
finite "$T/k.ref" && [ "$(wc -l < "$T/k.ref")" = 4 ] && ok "hostile: reference runs" \
	|| fail "hostile: reference runs" "$(cat "$T/k.ref")"
