# The Zehner-Bauer-Schluender correlation of bench/model/zbs.sh (the
# README's packed-bed sanity check) against values that do not come from it.
. "$top/tests/lib.sh"
z() { sh "$top/bench/model/zbs.sh" -z "$@"; }
near() {   # NAME GOT WANT RELTOL
	if awk -v g="$2" -v w="$3" -v t="$4" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= t * (w < 0 ? -w : w)) }'; then
		ok "$1"
	else
		fail "$1" "expected $3 (within $4), got $2"
	fi
}
# a solid as conductive as the gas: the bed is the gas (exact, any psi, phi)
for psi in 0.36 0.42; do
	for phi in 0 0.0077; do
		near "zbs: k_s = k_f gives k_f (psi $psi, phi $phi)" "$(z $psi 1.000001 $phi)" 1 1e-5
	done
done
# a near-insulating gas: only the flattened contacts conduct, k / k_s ->
# sqrt(1 - psi) phi (the parallel column of the correlation)
near "zbs: kappa -> infinity, k / k_s -> sqrt(1 - psi) phi" \
	"$(awk -v k="$(z 0.4 1e12 0.0077)" 'BEGIN { print k / 1e12 }')" 0.0059643 1e-3
# by hand (psi 0.4, kappa 100, phi 0): B = 1.25 * 1.5^(10/9) = 1.96140,
# N = 1 - B / 100 = 0.980386, ln(100 / B) = 3.93151; the bracket
# 7.94269 - 1.48070 - 0.98064 = 5.48135, k_c = 2 / N * 5.48135 = 11.1820;
# sqrt(0.6) = 0.774597: k / k_f = 0.225403 + 0.774597 * 11.1820 = 8.8870
near "zbs: psi 0.4, kappa 100, point contacts: 8.887 by hand" "$(z 0.4 100 0)" 8.8870 2e-4
# phi adds phi (kappa - k_c) sqrt(1 - psi): 0.0077 * 88.818 * 0.774597 = 0.52973
near "zbs: psi 0.4, kappa 100, phi 0.0077: 9.4167 by hand" "$(z 0.4 100 0.0077)" 9.4167 2e-4
# every network row of the stored table lies below the Hashin-Shtrikman
# upper bound of its porosity and contrast, the bound computed here (solid
# continuous, gas inclusions): k_U / k_f = kappa + psi / (1 / (1 - kappa)
# + (1 - psi) / (3 kappa)); kappa 10, psi 0.3905: 10 - 4.3010 = 5.699
near "zbs: the HS upper bound, kappa 10, psi 0.3905: 5.699 by hand" \
    "$(awk 'BEGIN { k = 10; p = 0.3905; print k + p / (1 / (1 - k) + (1 - p) / (3 * k)) }')" 5.699 2e-4
awk -F'\t' 'NR > 1 && $19 == "ok" {
	k = $4; p = $7; hs = k + p / (1 / (1 - k) + (1 - p) / (3 * k))
	printf "%s %s %s %.6g %.6g %.6g\n", $1, $13, k, $16, hs, $10
}' "$top/bench/results/zbs.tsv" > "$T/zbs_hs"
test -s "$T/zbs_hs" || fail "zbs: bench/results/zbs.tsv has ok rows" "none read"
while read -r s m k got hs col; do
	near "zbs: $s $m k_s/k_f $k: the table's HS column is the bound" "$col" "$hs" 1e-3
	if awk -v g="$got" -v h="$hs" 'BEGIN { exit !(g < h) }'; then
		ok "zbs: $s $m k_s/k_f $k: k_bulk/k_f $got below the HS bound $hs"
	else
		fail "zbs: $s $m k_s/k_f $k below the HS bound" "k_bulk/k_f $got, bound $hs"
	fi
done < "$T/zbs_hs"
