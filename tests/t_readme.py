"""Every command block of README.md runs as written, and prints what the
README says, so that the README cannot drift from the tools.

The README's commands are its ```sh blocks; a ```text block right after one
(blank lines between at most) is what it prints: each of its non-blank lines
must come out, in that order (other lines may come between), `...` standing
for any text within a line.  Each block runs under bash -e -o pipefail, after
the README's one PATH line (the only `export PATH=` line in it), in the top
folder of the tree as the README says: a scratch folder holding links to
everything in the tree (build/ to the tools under test), so that the files
the commands write (net.gh, k.tsv) stay out of the tree.  `make test` in
the set-up block is what runs this, and is left out.  python3 is Debian's
/usr/bin/python3 (the README's machine), the first one on PATH here may be
another interpreter.  An indented (unfenced) block that starts with a
command is refused: it would escape this test.
"""
import os
import re
import subprocess
import sys

from common import ok, finish, skip, TMP

top = os.environ.get("top") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
readme = os.path.join(top, "README.md")
text = open(readme).read()
lines = text.split("\n")

# ---- the blocks --------------------------------------------------------------
blocks = []          # (line number, language, text)
i = 0
while i < len(lines):
    m = re.match(r"^```(\w*)\s*$", lines[i])
    if m:
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        blocks.append((i + 1, m.group(1), "\n".join(lines[i + 1:j]), j))
        i = j + 1
    else:
        i += 1

commands = []        # (line, script, expected lines)
for k, (ln, lang, body, end) in enumerate(blocks):
    if lang != "sh":
        continue
    want = []
    if k + 1 < len(blocks) and blocks[k + 1][1] == "text" and \
            all(not x.strip() for x in lines[end + 1:blocks[k + 1][0] - 1]):
        want = [x for x in blocks[k + 1][2].split("\n") if x.strip()]
    commands.append((ln, body, want))

ok("README.md has command blocks", len(commands) >= 5, "%d ```sh blocks" % len(commands))

# commands outside a fence would not be run here
cmdword = re.compile(r"^    (\$ |gh-|make |python3 |sh |seq |sort |PYTHONPATH=|export )")
infence = False
loose = []
for n, x in enumerate(lines, 1):
    if x.startswith("```"):
        infence = not infence
    elif not infence and cmdword.match(x) and (n == 1 or not lines[n - 2].strip() or cmdword.match(lines[n - 2])):
        loose.append(n)
ok("every command of the README is in a ```sh block", not loose,
   "indented commands at README.md lines %s" % loose)

pathlines = [x for x in lines if x.startswith("export PATH=")]
ok("README.md states one PATH line", len(pathlines) == 1, "%d lines starting export PATH=" % len(pathlines))
pathline = pathlines[0] if pathlines else ""

# ---- where they run ------------------------------------------------------------
work = os.path.join(TMP, "readme")
os.makedirs(work, exist_ok=True)
tools = os.path.dirname(subprocess.run("command -v gh-read", shell=True, stdout=subprocess.PIPE)
                        .stdout.decode().strip())
for name in os.listdir(top):
    if name != ".git" and not os.path.lexists(os.path.join(work, name)):
        os.symlink(os.path.join(top, name), os.path.join(work, name))
if os.path.realpath(os.path.join(work, "build")) != os.path.realpath(tools):
    os.remove(os.path.join(work, "build")) if os.path.lexists(os.path.join(work, "build")) else None
    os.symlink(tools, os.path.join(work, "build"))
env = dict(os.environ)
if os.path.exists("/usr/bin/python3"):
    pybin = os.path.join(TMP, "readme-bin")
    os.makedirs(pybin, exist_ok=True)
    if not os.path.lexists(os.path.join(pybin, "python3")):
        os.symlink("/usr/bin/python3", os.path.join(pybin, "python3"))
    env["PATH"] = pybin + ":" + env["PATH"]
env.pop("PYTHONPATH", None)
env.pop("MAKEFLAGS", None)
env.pop("MAKELEVEL", None)


def matches(want, got):
    """the lines of want, in order, among the lines of got"""
    pos = 0
    for w in want:
        pat = re.compile("^" + ".*".join(re.escape(p) for p in w.rstrip().split("...")) + "$")
        while pos < len(got) and not pat.match(got[pos].rstrip()):
            pos += 1
        if pos == len(got):
            return w
        pos += 1
    return None


sanitized = os.path.basename(os.path.normpath(tools)) == "build-san"
for ln, body, want in commands:
    script = "\n".join(x for x in body.split("\n") if not re.match(r"^make test\b", x))
    name = "README.md:%d: %s" % (ln, body.split("\n")[0][:60])
    if sanitized and re.search(r"PYTHONPATH=python\b|pip install", script):
        # libgranheat.so built with ASan cannot load into an uninstrumented
        # python3 (the ASan runtime must come first); make test runs these
        skip(name, "the in-process Python blocks are not run under the sanitizers (make test runs them)")
        continue
    p = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", pathline + "\n" + script],
                       cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=600)
    out = p.stdout.decode(errors="replace")
    got = out.split("\n")
    if p.returncode != 0:
        ok(name + " runs", False, "expected exit 0, got exit %d: %s" % (p.returncode, out[-400:]))
        continue
    miss = matches(want, got)
    ok(name + (" prints what the README shows" if want else " runs"), miss is None,
       "expected the line %r (README.md, the block after line %d), got: %s" % (miss, ln, out[-600:]))

finish()
