#!/bin/sh
# zbs.sh [-t] [SAMPLES]: a packed bed in a gas against the Zehner-Bauer-
# Schluender correlation, a sanity check of both networks (a correlation:
# +- 20 % against measured beds).  Writes bench/results/zbs.tsv.
#   SAMPLES  bundled dumps (examples/data/NAME.dump.gz) whose box porosity
#            lies in 0.36 to 0.42; default (ZBS_SAMPLES) the 1000-sphere
#            K0 test's isotropic start (0.404) and half-way frame (0.364);
#            iso_N6000_s1_compacted (0.402) and iso_N6000_s2_iso100kPa
#            (0.377) qualify too, but the element model in a gas takes
#            about 70 s of CPU and 2.2 GB at 1000 spheres (its gas bands:
#            gh-physics(7)), several times that at 6000
#   -t       print the README's table from bench/results/zbs.tsv, run nothing
#   GH_BIN   the tools (default the work tree's build/)
#   ZBS_OUT  the table (default bench/results/zbs.tsv)
#   ZBS_KAPPA  the k_s / k_f of the runs (default "10 100 1000")
#   ZBS_CONTACTS  dem (the dump's own contacts, E = 1 GPa) and/or glass
#            (young.sim = 1e9, young.real = 6.3e10: the same forces on glass
#            beads, contact radii times 63^(-1/3) = 0.251); default dem
#            (on glass contacts, inside the spheres' intersection circle,
#            the element model's gas is bounded by spheres that meet on the
#            contact's rim: gh-physics(7))
#
# The correlation, as VDI Heat Atlas, 2nd ed. (Springer 2010), D6.3
# (E. Tsotsas, "Thermal conductivity of packed beds"), after
# Zehner and Schluender, Chem. Ing. Tech. 42 (1970) 933-941 and Bauer and
# Schluender, Int. Chem. Eng. 18 (1978) 189-204, without radiation (the
# scenes have none: effects=-radiation) and without the Smoluchowski term
# (k_G = 1, effects=-rarefaction):
#   k_bed / k_f = 1 - sqrt(1 - psi)
#                 + sqrt(1 - psi) [phi kappa + (1 - phi) k_c]
#   k_c = 2 / N [B (kappa - 1) / (N^2 kappa) ln(kappa / B)
#                - (B + 1) / 2 - (B - 1) / N],  N = 1 - B / kappa,
#   B = C_f ((1 - psi) / psi)^(10/9), C_f = 1.25 (spheres),
# psi the porosity, kappa = k_s / k_f, phi the flattening coefficient
# (the solid contact area's share of the cell core): 0.0077 for spheres as
# the Heat Atlas gives it; phi = 0 is Zehner and Schluender's point
# contact.  Both columns are written (zbs_phi0, zbs).
#
# The networks: gh-read | gh-neighbors | gh-resist | gh-solve -z (CHOLMOD),
# k_s = 3, gas = custom with gas.k = 3 / kappa, effects
# -radiation,-rarefaction, network=paper (the default) and network=element.
# k is the interior slope k_bulk (gh-solve(1)), psi the porosity of the same
# middle half of the box along z (gh-stats --sample --box: the caps cut by
# the box and the contact lenses removed); k_eff (the plates) and the box's
# porosity are in the table too, and the Hashin-Shtrikman upper bound at
# the same porosity (hs_upper, a bound, not a correlation).
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
B=${GH_BIN:-$top/build}
R=${ZBS_OUT:-$top/bench/results/zbs.tsv}
export LC_ALL=C

# zbs PSI KAPPA PHI: the correlation (awk; also used by tests/t_zbs.py)
zbs() {
	awk -v psi="$1" -v ka="$2" -v phi="$3" 'BEGIN {
		B = 1.25 * ((1 - psi) / psi) ^ (10 / 9); N = 1 - B / ka
		kc = 2 / N * (B * (ka - 1) / (N * N * ka) * log(ka / B) - (B + 1) / 2 - (B - 1) / N)
		s = sqrt(1 - psi)
		printf "%.6g\n", 1 - s + s * (phi * ka + (1 - phi) * kc) }'
}
if [ "$1" = "-z" ]; then shift; zbs "$@"; exit; fi

if [ "$1" = "-t" ]; then
	# the README table: per sample, contacts and kappa, k / k_f of ZBS and
	# of both networks, and each network over ZBS (phi = 0.0077)
	awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ k = $c["sample"] "\t" $c["contacts"] "\t" $c["kappa"]
		  if (!(k in seen)) { seen[k] = 1; order[++n] = k; por[k] = $c["porosity"]; rc[k] = $c["rc_over_r"]; hs[k] = $c["hs_upper"]
		    z0[k] = $c["zbs_phi0"]; z[k] = $c["zbs"] }
		  v[k, $c["model"]] = $c["k_over_kf"]; q[k, $c["model"]] = $c["ratio"] }
		END { print "sample\tcontacts\tporosity\trc/r\tk_s/k_f\tHS upper\tZBS phi=0\tZBS\tpaper\telement\tpaper/ZBS\telement/ZBS"
		  for (i = 1; i <= n; i++) { k = order[i]; split(k, f, "\t")
		    printf "%s\t%s\t%.3f\t%.3f\t%s\t%.3g\t%.3g\t%.3g\t%s\t%s\t%s\t%s\n", f[1], f[2], por[k], rc[k], f[3],
		      hs[k], z0[k], z[k], g(v[k, "paper"], "%.3g"), g(v[k, "element"], "%.3g"), g(q[k, "paper"], "%.2f"), g(q[k, "element"], "%.2f") } }
		function g(x, f) { return x == "nan" || x == "" ? "failed" : sprintf(f, x) }' "$R"
	exit
fi

samples=${*:-${ZBS_SAMPLES:-k0_N1000_s2_iso100kPa k0_N1000_sB_K0_half}}
kappas=${ZBS_KAPPA:-10 100 1000}
contacts=${ZBS_CONTACTS:-dem}
W=$(mktemp -d "${TMPDIR:-/tmp}/gh_zbs.XXXXXX")
trap 'rm -rf "$W"' EXIT INT TERM
# a header column by name: col FILE NAME (row 2)
col() { awk -F'\t' -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; if (!k) exit 1 } NR == 2 { print $k }' "$1"; }

printf 'sample\tn\tcontacts\tkappa\tk_s\tk_f\tporosity\tporosity_box\trc_over_r\ths_upper\tzbs_phi0\tzbs\tmodel\tk_bulk\tk_eff\tk_over_kf\tratio\tsolve_s\tstatus\n' > "$W/out.tsv"
for s in $samples; do
	d=$top/examples/data/$s.dump.gz
	[ -f "$d" ] || { echo "zbs.sh: $d: no such sample" >&2; exit 1; }
	"$B/gh-read" "$d" > "$W/p.gh"
	for ct in $contacts; do
		case $ct in
		dem) CK="" ;;
		glass) CK="--set young.sim=1e9 --set young.real=6.3e10" ;;
		*) echo "zbs.sh: contacts $ct: not dem or glass" >&2; exit 2 ;;
		esac
		# porosity of the box and of its middle half along z, the mean
		# contact radius over the mean particle radius
		V="--set gas=vacuum $CK"
		"$B/gh-neighbors" $V < "$W/p.gh" | "$B/gh-resist" $V > "$W/v.gh"
		"$B/gh-stats" --sample < "$W/v.gh" > "$W/box.tsv"
		pbox=$(col "$W/box.tsv" porosity)
		mid=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } NR == 2 {
			z0 = $c["zlo"]; z1 = $c["zhi"]; m = (z0 + z1) / 2; q = (z1 - z0) / 4
			printf "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", $c["xlo"], $c["xhi"], $c["ylo"], $c["yhi"], m - q, m + q }' "$W/box.tsv")
		"$B/gh-stats" --sample --box "$mid" < "$W/v.gh" > "$W/mid.tsv"
		psi=$(col "$W/mid.tsv" porosity)
		n=$(col "$W/box.tsv" n_particles)
		rcr=$("$B/gh-cat" -t edges "$W/v.gh" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
			$c["kind"] == 1 { s += $c["rc_eff"]; m++ } END { printf "%.6g", m ? s / m : 0 }')
		rbar=$("$B/gh-cat" -t particles "$W/p.gh" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
			{ s += $c["r"]; m++ } END { printf "%.17g", s / m }')
		rcr=$(awk -v a="$rcr" -v b="$rbar" 'BEGIN { printf "%.4f", a / b }')
		for ka in $kappas; do
			kf=$(awk -v k="$ka" 'BEGIN { printf "%.17g", 3 / k }')
			z0=$(zbs "$psi" "$ka" 0)
			z=$(zbs "$psi" "$ka" 0.0077)
			# the Hashin-Shtrikman upper bound at the same porosity (solid
			# matrix; gh-stats --bounds' hs_upper), over k_f: no isotropic
			# two-phase medium of this porosity conducts more
			hs=$(awk -v p="$psi" -v k="$ka" 'BEGIN { printf "%.5g", k * (1 + 3 * p * (1 / k - 1) / (3 + (1 - p) * (1 / k - 1))) }')
			for m in paper element; do
				S="--set solid.k=3 --set gas=custom --set gas.k=$kf --set effects=-radiation,-rarefaction --set network=$m $CK"
				"$B/gh-neighbors" $S < "$W/p.gh" | "$B/gh-resist" $S > "$W/e.gh"
				if "$B/gh-solve" -z < "$W/e.gh" > "$W/k.tsv" 2> "$W/err"; then
					kb=$(col "$W/k.tsv" k_bulk); ke=$(col "$W/k.tsv" k_eff); sec=$(col "$W/k.tsv" seconds)
					st=ok
				else
					# a model that fails is a row that says so, not a stop
					kb=nan ke=nan sec=nan
					st="failed: $(tail -1 "$W/err" | tr '\t' ' ')"
				fi
				awk -v s="$s" -v n="$n" -v ct="$ct" -v ka="$ka" -v kf="$kf" -v psi="$psi" -v pb="$pbox" \
				    -v rcr="$rcr" -v hs="$hs" -v z0="$z0" -v z="$z" -v m="$m" -v kb="$kb" -v ke="$ke" -v sec="$sec" -v st="$st" 'BEGIN {
					if (kb == "nan") { printf "%s\t%d\t%s\t%s\t3\t%.6g\t%.4f\t%.4f\t%s\t%s\t%s\t%s\t%s\tnan\tnan\tnan\tnan\tnan\t%s\n",
					    s, n, ct, ka, kf, psi, pb, rcr, hs, z0, z, m, st; exit }
					printf "%s\t%d\t%s\t%s\t3\t%.6g\t%.4f\t%.4f\t%s\t%s\t%s\t%s\t%s\t%.6g\t%.6g\t%.4g\t%.3f\t%s\t%s\n",
					    s, n, ct, ka, kf, psi, pb, rcr, hs, z0, z, m, kb, ke, kb / kf, kb / kf / z, sec, st }' >> "$W/out.tsv"
				echo "zbs.sh: $s $ct k_s/k_f=$ka $m: k_bulk/k_f $(tail -1 "$W/out.tsv" | cut -f16), ZBS $z" >&2
			done
		done
	done
done
cp "$W/out.tsv" "$R"
sh "$0" -t
