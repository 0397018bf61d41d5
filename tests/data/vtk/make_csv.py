#!/usr/bin/python3
"""CSV files mirroring hand/ref.dump, and hostile ones (csv/bad/, EXPECT).

  python3 tests/data/vtk/make_csv.py

pandas_208911.csv: as pandas' DataFrame.to_csv writes it (an unnamed index
column, repr floats); edem_208911.csv: semicolons, quoted headers
"Position X" ..., decimal commas, CRLF; yade_208911.csv: '#' comment lines,
x,y,z,r.  All give the frame of gh-read hand/ref.dump but for domain (a CSV
has none), source and history."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "csv")
BAD = os.path.join(OUT, "bad")
os.makedirs(BAD, exist_ok=True)
lines = open(os.path.join(HERE, "hand", "ref.dump")).read().split("\n")
rows = [l.split() for l in lines[9:] if l.strip()]
cols = lines[8].split()[2:]     # id type x y z radius vx vy vz

with open(os.path.join(OUT, "pandas_208911.csv"), "w") as f:
    f.write("," + ",".join(cols) + "\n")
    for k, r in enumerate(rows):
        f.write("%d,%s,%s,%s\n" % (k, r[0], r[1], ",".join(repr(float(v)) for v in r[2:])))
head = ['"ID"', '"Type"', '"Position X"', '"Position Y"', '"Position Z"', '"Radius"',
        '"vx"', '"vy"', '"vz"']
with open(os.path.join(OUT, "edem_208911.csv"), "w", newline="") as f:
    f.write(";".join(head) + "\r\n")
    for r in rows:
        f.write(";".join([r[0], r[1]] + [repr(float(v)).replace(".", ",") for v in r[2:]])
                + "\r\n")
with open(os.path.join(OUT, "yade_208911.csv"), "w") as f:
    f.write("# exported from Yade\n# units: m\nid,type,x,y,z,r,vx,vy,vz\n")
    for r in rows:
        f.write(",".join(r) + "\n")

good = open(os.path.join(OUT, "pandas_208911.csv")).read().split("\n")
expect = []


def put(name, text, want):
    open(os.path.join(BAD, name), "w").write(text)
    expect.append("%s\t%s" % (name, want))


put("empty.csv", "", "no header line")
put("header_only.csv", good[0] + "\n", "no particles")
put("no_separator.csv", "x y z r\n1 2 3 4\n", "header line without")
put("missing_field.csv", "\n".join(good[:5] + [good[5].rsplit(",", 1)[0]] + good[6:]),
    "bad/missing_field.csv:6: expected 10 fields, found 9")
put("extra_field.csv", "\n".join(good[:3] + [good[3] + ",1"] + good[4:]),
    "bad/extra_field.csv:4: expected 10 fields, found more than 10")
put("not_a_number.csv", "\n".join(good[:7] + [good[7].replace(",", ",abc", 1).replace(
    ",abc", ",", 1).rsplit(",", 1)[0] + ",abc"] + good[8:]),
    "bad/not_a_number.csv:8: column 'vz': not a finite number: 'abc'")
put("empty_field.csv", "\n".join(good[:2] + [good[2].rsplit(",", 1)[0] + ","] + good[3:]),
    "bad/empty_field.csv:3: column 'vz': empty field")
put("nan.csv", "\n".join(good[:2] + [good[2].rsplit(",", 1)[0] + ",nan"] + good[3:]),
    "bad/nan.csv:3: column 'vz': not a finite number")
put("unclosed_quote.csv", '"id,type,x,y,z,r\n1,1,0,0,0,1\n', "a quote does not close")
put("no_x.csv", "id,type,u,y,z,r\n1,1,0,0,0,1\n", "no x coordinate column")
put("no_radius.csv", "id,type,x,y,z\n1,1,0,0,0\n", "no radius or diameter column")
put("negative_radius.csv", "id,x,y,z,r\n1,0,0,0,1\n2,1,1,1,-2\n",
    "bad/negative_radius.csv:3: radius must be positive")
put("duplicate_id.csv", "id,x,y,z,r\n5,0,0,0,1\n5,1,1,1,1\n",
    "bad/duplicate_id.csv:3: duplicate particle id 5")
put("fractional_id.csv", "id,x,y,z,r\n1.5,0,0,0,1\n", "id 1.5 is not an integer")
put("twice.csv", "id,x,y,z,r,X\n1,0,0,0,1,2\n", "column 'x' given twice")
put("unnamed.csv", "id,x,,z,r\n1,0,0,0,1\n", "column 3 has no name")
put("clash.csv", "id,x,y,z,r,diameter\n1,0,0,0,1,2\n", "both radius and diameter")
open(os.path.join(BAD, "EXPECT"), "w").write("\n".join(expect) + "\n")
print(len(expect), "bad CSV files")
