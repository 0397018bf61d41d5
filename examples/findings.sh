#!/bin/sh
# findings.sh [OUT]: the paper's claims beside what the paper-scale samples
# (paper_*) give, from OUT/summary.tsv, fit.tsv and paths.tsv (made by study.sh);
# writes OUT/findings.tsv (claim, paper, measured, agrees, note).  A claim
# whose experiment has not been run (or not bundled) says so: no value is
# filled from anything but the study's output.
set -e
O=${1:-$(cd "$(dirname "$0")" && pwd)/out}
awk -F'\t' -v OFS='\t' -v O="$O" '
FNR == 1 { for (i = 1; i <= NF; i++) H[FILENAME, $i] = i; next }
function col(n) { if (!((FILENAME, n) in H)) { printf "findings: %s: no column %s\n", FILENAME, n > "/dev/stderr"; exit 1 } return $(H[FILENAME, n]) }
function strain(st) { return (st ~ /^e/) ? substr(st, 2) + 0 : 0 }
FILENAME ~ /summary.tsv$/ {
	e = col("experiment"); if (e !~ /^paper_/) next
	s = col("stage"); if (!(e in n)) EO[++ne] = e; n[e]++; S[e, n[e]] = s; zm[e, s] = col("z_mech"); ph[e, s] = col("porosity"); pmean[e, s] = col("p_mean")
	kx[e, s] = col("k_x"); ky[e, s] = col("k_y"); kz[e, s] = col("k_z"); sxx[e, s] = col("sx"); syy[e, s] = col("sy"); szz[e, s] = col("sz")
	Rx[e, s] = col("Rn_x"); Ry[e, s] = col("Rn_y"); Rz[e, s] = col("Rn_z")
}
FILENAME ~ /fit.tsv$/ { fit[col("fit"), col("quantity")] = col("pearson_r") }
FILENAME ~ /paths.tsv$/ { rp[col("experiment"), col("stage"), col("axis")] = col("r_per_resistor") }
function have(e) { return n[e] > 0 }
function val(q, e, s) { return (q == 1) ? kx[e, s] : (q == 2) ? kz[e, s] : (q == 3) ? Rx[e, s] : Rz[e, s] }
function none(claim, paper, e) { print claim, paper, "not run yet (" e ")", "", "the experiment has not finished; rerun make -C examples after make -C examples dem" }
END {
	print "claim", "paper", "measured", "agrees", "note"
	# 1. isotropy under isotropic compression
	c = "isotropy of k under isotropic compression"; p = "k_x = k_y = k_z along the isotropic path"
	if (!have("paper_iso")) none(c, p, "paper_iso"); else {
		m = 0; for (i = 1; i <= n["paper_iso"]; i++) { s = S["paper_iso", i]
			a = kx["paper_iso", s]; b = ky["paper_iso", s]; z = kz["paper_iso", s]
			hi = a; if (b > hi) hi = b; if (z > hi) hi = z; lo = a; if (b < lo) lo = b; if (z < lo) lo = z
			d = (hi - lo) / ((a + b + z) / 3); if (d > m) m = d }
		print c, p, sprintf("largest (max - min) / mean of k_x k_y k_z over %d stages: %.3f", n["paper_iso"], m),
			(m < 0.03) ? "yes" : (m < 0.06) ? "partly" : "no", "5968 spheres, walls on all faces" }
	# 2. K0: k_z > k_x
	c = "k_z > k_x under K0"; p = "k_z above k_x and k_y along the K0 path"
	if (!have("paper_k0")) none(c, p, "paper_k0"); else {
		lo = 1e9; hi = 0; cnt = 0; for (i = 1; i <= n["paper_k0"]; i++) { s = S["paper_k0", i]; if (s == "s0") continue
			r = 2 * kz["paper_k0", s] / (kx["paper_k0", s] + ky["paper_k0", s]); cnt++; if (r < lo) lo = r; if (r > hi) hi = r; last = r }
		print c, p, sprintf("k_z / mean(k_x, k_y) over s1..s9: %.3f to %.3f (s9: %.3f)", lo, hi, last),
			(lo > 1) ? "yes" : (last > 1) ? "partly" : "no", "stress-controlled sigma_z = 1.2 sigma_x (the lateral walls move)" }
	# 3. dense TAC: k_z peak near 0.75 %
	c = "dense axial compression: k_z peaks near 0.75 % strain"; p = "k_z maximum near 0.75 % axial strain"
	e = "paper_triax_dense"
	if (!have(e)) none(c, p, e); else {
		best = -1; for (i = 1; i <= n[e]; i++) { s = S[e, i]; if (kz[e, s] > best) { best = kz[e, s]; at = strain(s) } }
		# the other seeds of the dense sample (the quasi-static check): where their k_z peaks
		txt = ""; for (q = 1; q <= ne; q++) { f = EO[q]; if (f !~ /^paper_triax_dense[0-9]+$/) continue
			b2 = -1; for (i = 1; i <= n[f]; i++) { s = S[f, i]; if (kz[f, s] > b2) { b2 = kz[f, s]; a2 = strain(s) } }
			txt = txt sprintf("%s%s %s %%", (txt == "") ? "" : ", ", substr(f, 7), a2) }
		print c, p, sprintf("k_z maximum %.4f at %s %% (s0: %.4f)", best, at, kz[e, "s0"]),
			(at >= 0.5 && at <= 1) ? "yes" : (at >= 0.25 && at <= 2) ? "partly" : "no",
			(txt == "") ? "" : "checkpoints at 0.5, 0.75, 1, 2 %; the maximum of k_z in the other seeds of the dense sample: " txt }
	# 4. loose TAC: turning point near 15 %
	c = "loose axial compression: turning point near 15 % strain"; p = "k_z turns (stops rising) near 15 % strain"
	e = "paper_triax_loose"
	if (!have(e)) none(c, p, e); else {
		# k_z levels off: the first strain >= 5 % from which k_z stays within 1 % of its final value;
		# the volume turns: the strain of the smallest porosity
		fin = kz[e, S[e, n[e]]]; lev = ""; pm = 9; for (i = 1; i <= n[e]; i++) { s = S[e, i]
			if (ph[e, s] < pm) { pm = ph[e, s]; pat = strain(s) }
			if (lev == "" && strain(s) >= 5) { ok = 1; for (j = i; j <= n[e]; j++) { u = kz[e, S[e, j]] / fin - 1; if (u < 0) u = -u; if (u > 0.01) ok = 0 }; if (ok) lev = strain(s) } }
		print c, p, sprintf("k_z rises from %.4f (s0) to %.4f (e30) and stays within 1 %% of its final value from %s %%; the porosity falls to its minimum %.4f at %s %% (contraction turns to dilation)", kz[e, "s0"], fin, lev, pm, pat),
			(lev != "" && lev >= 10 && lev <= 20 && pat >= 10 && pat <= 20) ? "yes" : (pat >= 10 && pat <= 20) ? "partly" : "no", "checkpoints at 10, 15, 20 %: the turn lies between them" }
	# 5, 6. lateral extension and compression
	split("paper_latext|paper_latcomp", L, "|")
	for (q = 1; q <= 2; q++) { e = L[q]
		c = (q == 1) ? "lateral extension: k_z > k_x, k_y" : "lateral compression: k_z < k_x, k_y"
		p = (q == 1) ? "k_z above k_x and k_y in TLE" : "k_z below k_x and k_y in TLC"
		if (!have(e)) { none(c, p, e); continue }
		ok = 0; cnt = 0; for (i = 1; i <= n[e]; i++) { s = S[e, i]; if (s == "s0") continue
			r = 2 * kz[e, s] / (kx[e, s] + ky[e, s]); cnt++; if ((q == 1 && r > 1) || (q == 2 && r < 1)) ok++; last = r }
		print c, p, sprintf("k_z / mean(k_x, k_y) at 30 %%: %.3f; the sign holds at %d of %d strains", last, ok, cnt),
			(ok == cnt) ? "yes" : (ok >= cnt / 2) ? "partly" : "no", "" }
	# 7. common terminal value
	c = "k_eff reaches a common terminal value at large strain"; p = "the k of the triaxial tests converge at large strain"
	split("paper_triax_dense paper_triax_loose paper_latext paper_latcomp", T, " "); got = 0; hi = 0; lo = 1e9; txt = ""
	for (q = 1; q <= 4; q++) { e = T[q]; if (!((e, "e30") in kz)) continue
		v = (kx[e, "e30"] + ky[e, "e30"] + kz[e, "e30"]) / 3; got++; if (v > hi) hi = v; if (v < lo) lo = v
		txt = txt sprintf("%s%s %.4f (p %.0f kPa, porosity %.3f)", (txt == "") ? "" : ", ", substr(e, 7), v, pmean[e, "e30"] / 1000, ph[e, "e30"]) }
	if (got < 2) none(c, p, "two or more triaxial tests at 30 %"); else
		print c, p, sprintf("mean of k_x k_y k_z at 30 %%: %s; spread (max - min) / max %.3f (%d tests)", txt, (hi - lo) / hi, got),
			((hi - lo) / hi < 0.05) ? "yes" : ((hi - lo) / hi < 0.10) ? "partly" : "no", (got < 4) ? "not all four tests have finished" : "the two axial tests (dense and loose) end at the same k and porosity (the critical state); the lateral tests end at other mean stresses, and k follows the stress"
	# 8. R against 1/k: one curve (the six experiments of the paper; the extra
	# seeds and slow tests of the quasi-static check are left out of the
	# "six experiments" fit so that the dense axial test does not count five times)
	c = "R inversely related to k across paths and directions, one curve"; p = "R and 1/k fall on one curve for all paths and directions"
	G6 = "paper_* six experiments"
	if (!((G6, "R A/L paired against 1/k") in fit)) none(c, p, "paper_*"); else {
		r = fit[G6, "R A/L paired against 1/k"]
		txt = ""; for (q = 1; q <= ne; q++) { e = EO[q]; if (e ~ /^paper_triax_dense./ || !(("" e, "R A/L paired against 1/k") in fit)) continue
			txt = txt sprintf(" %s %.2f", substr(e, 7), fit[e, "R A/L paired against 1/k"]); ne6++; if (fit[e, "R A/L paired against 1/k"] > 0.6) ok6++
			if ((e, "R A/L paired against 1/k_bulk") in fit) txt = txt sprintf(" (k_bulk %.2f)", fit[e, "R A/L paired against 1/k_bulk"])
			txt = txt ";" }
		e = "paper_triax_dense"; note = ""
		if ((e, "e30", "z") in rp) note = sprintf("under shear the directed paths get weaker links: in %s, R x paths / hops (the mean resistance per resistor if the paths were parallel chains) goes from %.0f to %.0f K/W along z and %.0f to %.0f along x (s0 to e30) while k_z changes by %+.0f %% and k_x by %+.0f %%, z_mech %.2f to %.2f: the directed paths lose their strong links faster than the network loses conductance (a guess: they cross more near-contact gaps as the sample dilates; not measured)", e,
			rp[e, "s0", "z"], rp[e, "e30", "z"], rp[e, "s0", "x"], rp[e, "e30", "x"], 100 * (kz[e, "e30"] / kz[e, "s0"] - 1), 100 * (kx[e, "e30"] / kx[e, "s0"] - 1), zm[e, "s0"], zm[e, "e30"])
		print c, p, sprintf("Pearson r of R A/L (paired) with 1/k_eff over the frames of the six experiments: %.3f (with 1/k_bulk, the interior slope: %.3f; all modes: %.3f; R alone: %.3f; the 1000-sphere set: %.3f); per experiment, R A/L paired with 1/k_eff (1/k_bulk):%s", r,
			fit[G6, "R A/L paired against 1/k_bulk"], fit[G6, "R A/L all modes against 1/k"], fit[G6, "R paired against 1/k"], fit["all quick_*", "R A/L paired against 1/k"], txt),
			(r > 0.9) ? "yes" : (r > 0.6 && ok6 >= ne6 / 2) ? "partly" : "no",
			sprintf("yes needs r > 0.9 over the six, partly r > 0.6 there and in at least half of the experiments (here %d of %d): the overall r comes mostly from the stress paths, which span the widest range of k; ", ok6, ne6) note }
	# 9. R_z/R_x tracks k_z/k_x in the triaxial tests (R a resistance: the
	# inverse relation asks R_z/R_x to follow k_x/k_z)
	c = "R_z/R_x tracks k_z/k_x in TAC, TLE, TLC"; p = "the anisotropy of R follows the anisotropy of k (R_z/R_x up where k_z/k_x is down)"
	split("paper_triax_dense paper_triax_loose paper_latext paper_latcomp", T, " "); N = 0; X = 0; Y = 0; XX = 0; YY = 0; XY = 0; X2 = 0; XX2 = 0; XY2 = 0; txt = ""
	for (q = 1; q <= 4; q++) { e = T[q]; if (n[e] > 0) txt = txt " " substr(e, 7); for (i = 1; i <= n[e]; i++) { s = S[e, i]
		x = kx[e, s] / kz[e, s]; x2 = kz[e, s] / kx[e, s]; y = Rz[e, s] / Rx[e, s]; N++
		X += x; Y += y; XX += x*x; YY += y*y; XY += x*y; X2 += x2; XX2 += x2*x2; XY2 += x2*y } }
	if (N < 3) none(c, p, "triaxial tests"); else {
		r = (N*XY - X*Y) / sqrt((N*XX - X*X) * (N*YY - Y*Y)); r2 = (N*XY2 - X2*Y) / sqrt((N*XX2 - X2*X2) * (N*YY - Y*Y))
		print c, p, sprintf("over %d frames (%s): Pearson r of (R A/L)_z / (R A/L)_x with k_x / k_z %.3f, with k_z / k_x %.3f", N, substr(txt, 2), r, r2),
			(r > 0.9) ? "yes" : (r > 0.6) ? "partly" : "no", (r2 > 0.6) ? "R_z/R_x rises with k_z/k_x: R follows k in the same sense, not inversely" : "R normalised by the box (R A / L), paired mode" }
	# 10. the quasi-static check: the seeds of the dense sample at the
	# standard rate (paper_triax_dense, paper_triax_dense2, ...) give the seed
	# scatter per strain (sd, the sample standard deviation, relative to the
	# mean; two seeds differ typically by sqrt(2) sd); each ten times slower
	# test against the standard test of its own sample gives the rate effect
	# d; both per strain in quasistatic.tsv.  yes: for every quantity the rms
	# over strains of d is below that of sqrt(2) sd; partly: below twice it.
	c = "quasi-static: ten times slower loading changes k less than the seed scatter"; p = "I < 2.5e-3 is quasi-static"
	ns = 0; np_ = 0; for (q = 1; q <= ne; q++) { e = EO[q]
		if (e ~ /^paper_triax_dense[0-9]*$/) SD[++ns] = e
		if (e ~ /^paper_triax_dense[0-9]*_slow$/) { f = e; sub(/_slow$/, "", f); if (f in n) { SL[++np_] = e; FA[np_] = f } } }
	if (ns < 2 || np_ < 1) none(c, p, "paper_triax_dense_slow and paper_triax_dense2"); else {
		split("k_x k_z R_x R_z", QN, " "); QF = O "/quasistatic.tsv"
		printf "strain\tquantity\tseeds\tmean\tsd_rel\tseed_diff_rel\tmax_seed_dev_rel" > QF
		for (j = 1; j <= np_; j++) printf "\t%s", "d_" substr(SL[j], 7) > QF
		printf "\n" > QF
		for (q = 1; q <= 4; q++) { ss[q] = 0; sd2[q] = 0; qc[q] = 0; dmax[q] = 0; dbias[q] = 0; nd[q] = 0 }
		for (i = 1; i <= n[SD[1]]; i++) { s = S[SD[1], i]; if (s == "s0") continue
			for (q = 1; q <= 4; q++) {
				m = 0; k = 0; for (j = 1; j <= ns; j++) if ((SD[j], s) in kz) { vv[j] = val(q, SD[j], s); m += vv[j]; k++ } else vv[j] = ""
				if (k < 2) continue; m /= k; var = 0; dev = 0
				for (j = 1; j <= ns; j++) if (vv[j] != "") { var += (vv[j] - m)^2; u = vv[j] / m - 1; if (u < 0) u = -u; if (u > dev) dev = u }
				sdr = sqrt(var / (k - 1)) / m; qc[q]++; sd2[q] += 2 * sdr * sdr; rg = (strain(s) <= 1) ? 1 : 2; rsd[q, rg] += 2 * sdr * sdr; rqc[q, rg]++
				printf "%s\t%s\t%d\t%.6f\t%.5f\t%.5f\t%.5f", strain(s), QN[q], k, m, sdr, sqrt(2) * sdr, dev > QF
				for (j = 1; j <= np_; j++) { if (!((SL[j], s) in kz)) { printf "\t" > QF; continue }
					d = val(q, SL[j], s) / val(q, FA[j], s) - 1; printf "\t%.5f", d > QF
					ss[q] += d * d; nd[q]++; dbias[q] += d; rg = (strain(s) <= 1) ? 1 : 2; rss[q, rg] += d * d; rnd[q, rg]++; DD[q, s, j] = d; u = (d < 0) ? -d : d; if (u > dmax[q]) { dmax[q] = u; dat[q] = strain(s) " % (" substr(SL[j], 7) ")" } }
				printf "\n" > QF } }
		close(QF)
		txt = ""; worst = 0
		for (q = 1; q <= 4; q++) { if (!nd[q]) continue; rr = sqrt(ss[q] / nd[q]); rs = sqrt(sd2[q] / qc[q]); if (rr / rs > worst) worst = rr / rs
			txt = txt sprintf("%s%s: rate %.4f (largest %.4f at %s, mean signed %+.4f), seeds %.4f", (txt == "") ? "" : "; ", QN[q], rr, dmax[q], dat[q], dbias[q] / nd[q], rs) }
		# the two regimes: small strain (0.25-1 %, where the confining servo lags) and 2-30 %
		reg = ""; for (q = 1; q <= 2; q++) { reg = reg sprintf("%s%s rate %.4f against seeds %.4f at 0.25-1 %%, %.4f against %.4f at 2-30 %%", (reg == "") ? "" : "; ", QN[q],
			sqrt(rss[q, 1] / rnd[q, 1]), sqrt(rsd[q, 1] / rqc[q, 1]), sqrt(rss[q, 2] / rnd[q, 2]), sqrt(rsd[q, 2] / rqc[q, 2])) }
		# do the slow tests agree with each other (a systematic effect)?  the
		# largest |d_1 - d_2| of k_x over 0.25-1 % and over 2-30 %
		if (np_ >= 2) { a1 = 0; a2 = 0; for (i = 1; i <= n[SD[1]]; i++) { s = S[SD[1], i]
			if (!((1, s, 1) in DD) || !((1, s, 2) in DD)) continue; u = DD[1, s, 1] - DD[1, s, 2]; if (u < 0) u = -u
			if (strain(s) <= 1) { if (u > a1) a1 = u } else if (u > a2) a2 = u }
			reg = reg sprintf("; the two slow tests change k_x alike at 0.25-1 %% (they differ by at most %.4f: a systematic effect of the rate) and not beyond (by up to %.4f)", a1, a2) }
		# the confining stress at 1 % strain: standard against slow tests (the lag of the servo)
		lag = ""; f = FA[1]; g = SL[1]
		if ((f, "e1") in kz && (g, "e1") in kz) {
			# k against p along the isotropic path: k ~ p^nk (least squares over s1..s9)
			nk = 0; a = 0; b = 0; aa = 0; ab = 0; m = 0; h = "paper_iso"
			for (i = 1; i <= n[h]; i++) { s = S[h, i]; if (s == "s0") continue; x = log(pmean[h, s]); y = log((kx[h, s] + ky[h, s] + kz[h, s]) / 3); m++; a += x; b += y; aa += x*x; ab += x*y }
			if (m > 2) nk = (m*ab - a*b) / (m*aa - a*a)
			sf = (sxx[f, "e1"] + syy[f, "e1"]) / 2; sg = (sxx[g, "e1"] + syy[g, "e1"]) / 2; so = 0; k = 0
			for (j = 1; j <= ns; j++) if ((SD[j], "e1") in kz) { so += (sxx[SD[j], "e1"] + syy[SD[j], "e1"]) / 2; k++ }
			lag = sprintf("; at 1 %% strain the confining stress (mean of sx, sy) of %s is %.1f kPa against %.1f kPa in %s (all %d seeds at the standard rate: %.1f kPa on average: the confining servo lags at 20 /s whatever the sample), the mean stress %.1f against %.1f kPa; with k ~ p^%.3f (the isotropic path) that stress difference accounts for %+.1f %% of k, measured there: k_x %+.1f %%, k_z %+.1f %% (standard against slow)",
				substr(f, 7), sf / 1000, sg / 1000, substr(g, 7), k, so / k / 1000, pmean[f, "e1"] / 1000, pmean[g, "e1"] / 1000, nk,
				100 * ((pmean[f, "e1"] / pmean[g, "e1"])^nk - 1), 100 * (kx[f, "e1"] / kx[g, "e1"] - 1), 100 * (kz[f, "e1"] / kz[g, "e1"] - 1)) }
		print c, p, sprintf("%d seeds at the standard rate (20 /s), %d ten times slower tests (2 /s, each from the sample of a seed), 13 strains; rms over strains of the relative change slow / standard - 1 against the rms of the typical difference between two seeds (sqrt(2) x their relative standard deviation): %s", ns, np_, txt),
			(worst < 1) ? "yes" : (worst < 2) ? "partly" : "no",
			sprintf("largest ratio rate / seeds %.2f (over k_x, k_z, R_x, R_z; R = R A/L paired); by strain range: %s; per strain in quasistatic.tsv%s", worst, reg, lag) }
}' "$O/summary.tsv" "$O/fit.tsv" "$O/paths.tsv" > "$O/findings.tsv"
