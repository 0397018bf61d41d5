"""gh-resist against an independent Python calculation of gh-physics(7), and
the scenes: only the effects they call for."""
import os

from common import ok, close, run, frames, tsv, REAL, TMP, finish
import ref

fr = frames("gh-read %s | gh-neighbors | gh-resist" % REAL)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
worst = [0, 0, 0, 0]
for k in range(len(e["i"])):
    ri, rj = p["r"][e["i"][k]], p["r"][e["j"][k]]
    want = ref.resistance(ri, rj, e["d"][k], e["h"][k])
    got = (e["R_pi"][k], e["R_m"][k], e["R_pj"][k])
    for c in range(3):
        worst[c] = max(worst[c], abs(got[c] - want[c]) / want[c])
    worst[3] = max(worst[3], abs(e["R"][k] - sum(want)) / sum(want))
ok("real sample: R = gh-physics(7) to 1e-12 (worst rel %.2g, %d edges)" % (worst[3], len(e["i"])),
   max(worst) < 1e-12, worst)
ok("paper scene: effects contact,gas", fr["meta"]["effects"] == "contact,gas", fr["meta"]["effects"])
ok("history names every stage", fr["meta"]["history"].count(";") == 2 and
   "gh-resist effects=contact,gas" in fr["meta"]["history"], fr["meta"]["history"])

# vacuum: contacts only, R_m = 1 / (2 k_s rc)
fr = frames("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist --set gas=vacuum" % REAL)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
worst = max(abs(e["R_m"][k] - ref.resistance(p["r"][e["i"][k]], p["r"][e["j"][k]], e["d"][k],
                                             e["h"][k], vacuum=True)[1]) / e["R_m"][k]
            for k in range(len(e["i"])))
ok("vacuum: R_m = 1/(2 k_s r_c) to 1e-12 (worst %.2g)" % worst, worst < 1e-12)
ok("vacuum: effects contact only, no near-contacts",
   fr["meta"]["effects"] == "contact" and set(e["kind"]) == {1}, fr["meta"]["effects"])
# near-contacts from a gas pipeline are dropped under a vacuum scene
fr = frames("gh-read %s | gh-neighbors | gh-resist --set gas=vacuum" % REAL)[0]
ok("vacuum gh-resist drops near-contacts it cannot carry", set(fr["tables"]["edges"]["kind"]) == {1}
   and "dropped=9982" in fr["meta"]["resist"], fr["meta"]["resist"])

# softened modulus: rc_eff = rc (E_sim / E_real)^(1/3)
fr = frames("gh-read %s | gh-neighbors --contacts-only | gh-resist --set young.sim=1e7 "
            "--set young.real=8e9" % REAL)[0]
e = fr["tables"]["edges"]
# (1e7 / 8e9)^(1/3) = 1 / (800^(1/3)) = 1 / 9.283
worst = max(abs(e["rc_eff"][k] - e["rc"][k] * (1e7 / 8e9) ** (1 / 3)) / e["rc_eff"][k]
            for k in range(len(e["i"])))
ok("softened modulus scales rc by (E_sim/E_real)^(1/3)", worst < 1e-14, worst)
# Hertz: rc = sqrt(-h r*)
fr = frames("gh-read %s | gh-neighbors --contacts-only | gh-resist --set contact.radius=hertz" % REAL)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
worst = 0
for k in range(len(e["i"])):
    ri, rj = p["r"][e["i"][k]], p["r"][e["j"][k]]
    worst = max(worst, abs(e["rc_eff"][k] - (-e["h"][k] * ri * rj / (ri + rj)) ** 0.5) / e["rc_eff"][k])
ok("Hertz contact radius sqrt(-h r*)", worst < 1e-15, worst)

# a scene test per effect
def effects(args):
    _, err = run("gh-read %s | gh-neighbors %s | gh-resist -v %s > /dev/null" % (REAL, args, args))
    return err.split("effects ")[1].split(" ")[0]


ok("1 atm air at 293 K: no rarefaction, no radiation", effects("") == "contact,gas", effects(""))
ok("helium at 100 Pa: rarefaction", effects("--set gas=helium --set gas.pressure=100")
   == "contact,gas,rarefaction")
# at 1200 K the mean free path of air is 0.27 um: rarefaction is on too
ok("air at 1200 K: radiation", effects("--set temperature=1200") == "contact,gas,rarefaction,radiation")
ok("vacuum at 1200 K: radiation only across gaps", effects("--set gas=vacuum --set temperature=1200")
   == "contact,radiation")
ok("effects forced off", effects("--set temperature=1200 --set effects=-radiation,-rarefaction") == "contact,gas")
# rarefaction lowers the gap conductance: R_m of near-contacts grows
a = frames("gh-read %s | gh-neighbors | gh-resist --set gas=helium" % REAL)[0]["tables"]["edges"]
b = frames("gh-read %s | gh-neighbors | gh-resist --set gas=helium --set gas.pressure=100" % REAL)[0]["tables"]["edges"]
ok("rarefaction raises every R_m", all(y > x for x, y in zip(a["R_m"], b["R_m"])))

# a scene file, with an error naming its line
path = os.path.join(TMP, "s.scene")
open(path, "w").write("# helium bed\nsolid.k = 2.5\ngas = helium\ngas.pressure = 5e4\n")
fr = frames("gh-read %s | gh-neighbors | gh-resist -s %s" % (REAL, path))[0]
ok("scene file read", "solid.k=2.5 gas=helium" in fr["meta"]["scene"], fr["meta"]["scene"])
open(path, "w").write("solid.k = 2.5\nsolid.conductivity = 3\n")
out, err = run("gh-resist -s %s < /dev/null" % path, check=False)
ok("scene file error names file and line", err.strip() == "gh-resist: %s:2: unknown scene key "
   "'solid.conductivity'" % path, err)

# the scene travels: given to gh-neighbors, it is the scene of gh-resist
# (the old build computed air resistances on a contacts-only network here)
one = frames("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist" % REAL)[0]
both = frames("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist --set gas=vacuum" % REAL)[0]
ok("scene given to gh-neighbors travels to gh-resist (vacuum R)",
   one["tables"]["edges"]["R"] == both["tables"]["edges"]["R"] and "gas=vacuum" in one["meta"]["scene"],
   one["meta"].get("scene"), want="the R of the vacuum scene")
# a contact's vacuum resistance by hand: R_m = 1/(2 k_s r_c)
e = one["tables"]["edges"]
k = next(q for q, h in enumerate(e["h"]) if h < 0)
close("travelled vacuum scene: R_m = 1/(2 k_s rc)", e["R_m"][k], 1 / (2 * 3 * e["rc_eff"][k]), 1e-14)
out, err = run("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist --set gas=air > /dev/null" % REAL)
ok("--set over the stream's scene is said on stderr",
   "override the scene the stream carries: gas vacuum -> air" in err and "contacts only" in err, err,
   want="a note naming gas vacuum -> air and the missing near-contacts")
out, err = run("gh-read %s | gh-neighbors | gh-resist --set gas=helium > /dev/null" % REAL)
ok("no note when the stream carries no scene", err == "", err, want="nothing on stderr")

# the FEM study's variants (bench/fem): particle.model=none (R_p = 0) and
# particle.chi (R_p's own chi; R_m keeps chi)
base = frames("gh-read %s | gh-neighbors | gh-resist" % REAL)[0]["tables"]["edges"]
fr = frames("gh-read %s | gh-neighbors | gh-resist --set particle.model=none" % REAL)[0]
e = fr["tables"]["edges"]
ok("particle.model=none: R_pi = R_pj = 0, R = R_m, R_m as the paper's",
   set(e["R_pi"]) == {0} and set(e["R_pj"]) == {0} and e["R"] == e["R_m"] and e["R_m"] == base["R_m"])
ok("particle.model=none is recorded in the scene", fr["meta"]["scene"].endswith(" particle.model=none"),
   fr["meta"]["scene"])
fr = frames("gh-read %s | gh-neighbors | gh-resist --set particle.chi=0.71" % REAL)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
worst = 0
for k in range(len(e["i"])):
    ri, rj = p["r"][e["i"][k]], p["r"][e["j"][k]]
    rij = 2 * ri * rj / (ri + rj)
    worst = max(worst, abs(e["R_pi"][k] - ri / (3.141592653589793 * 3 * (0.71 * rij) ** 2)) / e["R_pi"][k])
ok("particle.chi=0.71: R_p = r / (pi k_s (0.71 r_ij)^2) (worst rel %.2g), R_m unchanged" % worst,
   worst < 1e-14 and e["R_m"] == base["R_m"], worst)
ok("particle.chi is recorded", fr["meta"]["scene"].endswith(" particle.chi=0.70999999999999996"), fr["meta"]["scene"])
# the SC vacuum cell of bench/fem by hand: r_c/r = 0.1, rp0: R = 1/(2 k_s r_c), k = 1/(R a)
a = 2 * (1 - 0.01) ** 0.5
text = "".join("%r %r %r 1\n" % (i * a, j * a, q * a) for i in range(4) for j in range(4) for q in range(4))
rows, _ = tsv("gh-read -f xyzr | gh-neighbors --set gas=vacuum | gh-resist --set particle.model=none "
              "--set effects=-radiation | gh-solve -x --length centres", text)
# plates on a 4^3 block, L between the end planes' centres: k = n^2 a / (R s^2), s = 3 a + 2 r
# (the infinite lattice's 1/(R a) = 0.30151 is bench/results/fem.tsv's rp0 value)
close("SC vacuum r_c/r = 0.1, particle.model=none: k = 16 a / (R s^2), R = 1/(2 k_s r_c), by hand",
      rows[0]["k_eff"], 16 * a * (2 * 3 * 0.1) / (3 * a + 2) ** 2, 1e-12)
out, err = run("gh-resist --set particle.model=fem < /dev/null", check=False)
ok("particle.model=fem: usage error naming the models", "particle.model: batchelor or none, not 'fem'" in err, err)
out, err = run("gh-read %s | gh-neighbors | gh-resist --set network=liggghts --set particle.model=none"
               % REAL, check=False)
ok("network=liggghts refuses particle.model", out == b"" and "particle.model and particle.chi do not apply" in err, err)
finish()
