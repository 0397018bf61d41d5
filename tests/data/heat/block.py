"""Cut the LIGGGHTS heat reference packing out of the real sample.

Reads tests/data/iso_N6000_s3_iso1500kPa.dump.gz (6000 spheres, isotropic
1500 kPa, LIGGGHTS 3.8.0), keeps the spheres whose centres lie in the cube of
side SIDE about the centre of the sample's centres, and writes, in the
current directory:
  heat.data   LIGGGHTS data file (atom_style granular: id type diameter
              density x y z), coordinates copied digit for digit from the dump
  groups.in   `group hot id ...` and `group cold id ...`: the held particles,
              chosen by the rules of gh-transient --hold (upper surface z + r
              above ZHOT: hot; lower surface z - r below ZCOLD: cold)
  params.txt  key = value: everything the tests need to rebuild the run
Usage: python3 block.py SAMPLE.dump.gz
"""
import gzip
import sys

SIDE = 4.0e-3          # m, cube side (about 6 diameters: 305 spheres)
K = 3.0                # W/(m K)   thermalConductivity (the scene's solid.k)
RHO = 2500.0           # kg/m^3    density (glass)
CP = 800.0             # J/(kg K)  thermalCapacity
T0 = 293.0             # K, initial temperature of every particle
THOT = 393.0           # K, the top layer
TCOLD = 293.0          # K, the bottom layer
SKIN = 1.0             # hold the layer within SKIN mean radii of each face


def main():
    path = sys.argv[1]
    with gzip.open(path, "rt") as f:
        lines = f.read().splitlines()
    cols = lines[8].split()[2:]
    ci = {c: q for q, c in enumerate(cols)}
    rows = [ln.split() for ln in lines[9:9 + int(lines[3])]]
    xyz = [[float(rw[ci[c]]) for c in ("x", "y", "z")] for rw in rows]
    lo = [min(p[a] for p in xyz) for a in range(3)]
    hi = [max(p[a] for p in xyz) for a in range(3)]
    cen = [(lo[a] + hi[a]) / 2 for a in range(3)]
    keep = [q for q, p in enumerate(xyz)
            if all(abs(p[a] - cen[a]) < SIDE / 2 for a in range(3))]
    keep.sort(key=lambda q: int(rows[q][ci["id"]]))
    sel = [rows[q] for q in keep]
    r = [float(rw[ci["radius"]]) for rw in sel]
    z = [float(rw[ci["z"]]) for rw in sel]
    rmean = sum(r) / len(r)
    top = max(zz + rr for zz, rr in zip(z, r))
    bot = min(zz - rr for zz, rr in zip(z, r))
    # round the hold planes to 1e-6 m so that a command line gives them exactly
    zhot = round(top - SKIN * rmean, 6)
    zcold = round(bot + SKIN * rmean, 6)
    margin = min(min(abs(zz + rr - zhot), abs(zz - rr - zcold))
                 for zz, rr in zip(z, r))
    if margin < 1e-8:
        sys.exit("block.py: a surface lies within 1e-8 m of a hold plane")
    hot = [int(rw[ci["id"]]) for rw, zz, rr in zip(sel, z, r) if zz + rr > zhot]
    cold = [int(rw[ci["id"]]) for rw, zz, rr in zip(sel, z, r)
            if zz - rr < zcold and int(rw[ci["id"]]) not in hot]
    # the box of the data file: the block's tight box plus one diameter
    m = 2 * max(r)
    box = []
    for a, c in enumerate(("x", "y", "z")):
        v = [float(rw[ci[c]]) for rw in sel]
        box.append((min(v) - m, max(v) + m))
    with open("heat.data", "w") as f:
        f.write("LIGGGHTS data file: %d spheres cut from %s (block.py)\n\n"
                % (len(sel), path.split("/")[-1]))
        f.write("%d atoms\n1 atom types\n\n" % len(sel))
        for (a, b), c in zip(box, "xyz"):
            f.write("%.17g %.17g %slo %shi\n" % (a, b, c, c))
        f.write("\nAtoms\n\n")
        for rw in sel:
            # diameter = 2 r exactly in binary; coordinates as printed in the dump
            f.write("%s 1 %.17g %.17g %s %s %s\n"
                    % (rw[ci["id"]], 2 * float(rw[ci["radius"]]), RHO,
                       rw[ci["x"]], rw[ci["y"]], rw[ci["z"]]))
    with open("groups.in", "w") as f:
        f.write("group hot id %s\n" % " ".join(map(str, hot)))
        f.write("group cold id %s\n" % " ".join(map(str, cold)))
    with open("params.txt", "w") as f:
        f.write("# the LIGGGHTS heat reference run (block.py)\n")
        f.write("n = %d\nk = %.17g\nrho = %.17g\ncp = %.17g\n" % (len(sel), K, RHO, CP))
        f.write("t0 = %.17g\nthot = %.17g\ntcold = %.17g\n" % (T0, THOT, TCOLD))
        f.write("hold.hot = z>%.6f:%g\nhold.cold = z<%.6f:%g\n"
                % (zhot, THOT, zcold, TCOLD))
        f.write("n.hot = %d\nn.cold = %d\n" % (len(hot), len(cold)))
        f.write("centre = %.17g %.17g %.17g\nside = %.17g\n" % (cen[0], cen[1], cen[2], SIDE))
    print("block.py: %d spheres, %d hot (z + r > %.6f), %d cold (z - r < %.6f)"
          % (len(sel), len(hot), zhot, len(cold), zcold))


if __name__ == "__main__":
    main()
