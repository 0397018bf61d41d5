# The benches' common set-up, sourced by bench/run.sh, bench/speed_1e7.sh
# and bench/model/{accuracy,cost}.sh with top, B (absolute) and work (the
# work directory's name) set: a work directory in memory where there is a
# tmpfs ($W, removed at exit; BENCH_DISK=1: in $TMPDIR or /var/tmp, for
# streams that would not fit beside the tools in memory), a private copy
# of the tools on PATH (a rebuild during the run cannot touch it), the
# tiler ($W/tile), the walls of the bundled sample's last stage ($wbox)
# and the sample as a stream ($W/s6000.gh).
export LC_ALL=C
if [ -n "${BENCH_DISK:-}" ]; then
	W=$(mktemp -d "${TMPDIR:-/var/tmp}/$work.XXXXXX")
else
	[ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ] && TMPDIR=/dev/shm
	W=$(mktemp -d "${TMPDIR:-/tmp}/$work.XXXXXX")
fi
trap 'rm -rf "$W"' EXIT INT TERM
mkdir -p "$W/bin"
cp "$B"/gh-* "$W/bin/"
PATH=$W/bin:$PATH
CFLAGS="-std=c11 -O2 -I$top/lib -I$top/tools `pkg-config --cflags cholmod 2>/dev/null || echo -I/usr/include/suitesparse`"
LIBS="$B/tool.o $B/libgh.a `pkg-config --libs cholmod 2>/dev/null || echo -lcholmod -lsuitesparseconfig` -lz -lm -lpthread"
cc $CFLAGS "$top/bench/tile.c" $LIBS -o "$W/tile"
wbox=$(awk '$1=="s3_iso1500kPa"{printf "%s,%s,%s,%s,%s,%s",$5,$7,$9,$11,$13,$15}' \
	"$top/examples/data/iso_N6000_walls_at_stages.txt")
gh-read "$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz" > "$W/s6000.gh"
