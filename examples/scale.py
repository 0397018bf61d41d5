"""A pipeline stage in Python: every length of the frame (x, y, z, r and
the domain) times FACTOR (default 2), the rest kept, the history noted.

    gh-read dump.gz | PYTHONPATH=lib python3 examples/scale.py 2 | gh-neighbors

Scaling every length keeps the contact set: gh-neighbors finds the same
contacts at twice the distances (README, Python)."""
import sys

import granheat


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help")):
        sys.stderr.write("usage: scale.py [FACTOR] < stream > stream\n")
        sys.exit(2)
    try:
        f = float(sys.argv[1]) if len(sys.argv) == 2 else 2.0
    except ValueError:
        sys.stderr.write("scale.py: FACTOR: not a number: '%s'\n" % sys.argv[1])
        sys.exit(2)
    if not f > 0:
        sys.stderr.write("scale.py: FACTOR must be positive, got %s\n" % sys.argv[1])
        sys.exit(2)
    for fr in granheat.read(sys.stdin.buffer):
        p = fr.tables["particles"]
        for c in ("x", "y", "z", "r"):
            p[c] = p[c] * f
        if "domain" in fr.meta:
            fr.meta["domain"] = " ".join("%.17g" % (float(v) * f) for v in fr.meta["domain"].split())
        fr.add_history("scale.py %.17g" % f)
        granheat.write(fr, sys.stdout.buffer)


if __name__ == "__main__":
    main()
