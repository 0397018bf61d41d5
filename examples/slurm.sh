#!/bin/sh
# A Slurm job array over the frames of one DEM run: task K of N takes frames
# K, K+N, K+2N, ... (gh-read --shard) and writes its rows without a header;
# afterwards `sort -s -n -k1,1 out/k.*.tsv` equals the rows of one serial run.
# Not run here (no Slurm on the development machine); the same sharding is
# tested with GNU parallel and xargs -P in tests/t_parallel.sh.
#
#   sbatch --array=0-15 examples/slurm.sh run.dump.gz
#   sort -s -n -k1,1 out/k.*.tsv > k.tsv; sort -s -n -k1,1 out/R.*.tsv > R.tsv
#
#SBATCH --job-name=granheat
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=01:00:00
set -e
dump=${1:?usage: sbatch --array=0-N examples/slurm.sh DUMP}
k=${SLURM_ARRAY_TASK_ID:?not in a Slurm array}
n=${SLURM_ARRAY_TASK_COUNT:?not in a Slurm array}
mkdir -p out
net=${TMPDIR:-/tmp}/granheat.$k.gh
trap 'rm -f "$net"' EXIT
gh-read --shard "$k/$n" "$dump" | gh-neighbors | gh-resist > "$net"
gh-solve -a -H < "$net" > "out/k.$k.tsv"
gh-directed -a -H < "$net" > "out/R.$k.tsv"
