#!/usr/bin/python3
"""Hostile VTK files for tests/pending/t_vtkread.sh, made from the hand-built
good ones (make_hand.py).  Each name says what is wrong; EXPECT (written
beside them as bad/EXPECT) gives the message fragment gh-read must print.

  /usr/bin/python3 tests/data/vtk/make_bad.py
"""
import base64
import os
import re
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
H = os.path.join(HERE, "hand")
B = os.path.join(HERE, "bad")
os.makedirs(B, exist_ok=True)
for f in os.listdir(B):
    os.remove(os.path.join(B, f))
expect = []


def rd(name):
    return open(os.path.join(H, name), "rb").read()


def put(name, data, want):
    open(os.path.join(B, name), "wb").write(data)
    expect.append("%s\t%s" % (name, want))


la = rd("legacy_ascii_208911.vtk")
lb = rd("legacy_binary_208911.vtk")
va = rd("vtp_ascii_208911.vtp")
vb = rd("vtp_binary_208911.vtp")
vz = rd("vtp_binary_zlib_208911.vtp")
ur = rd("vtu_appended_raw_208911.vtu")
vab = rd("vtp_appended_b64_208911.vtp")

put("empty.vtk", b"", "not a VTK file")
put("not_vtk.vtk", b"hello world\n1 2 3\n", "not a VTK file")
put("truncated_ascii.vtk", la[:la.index(b"POINTS") + 300], "truncated")
i = lb.index(b"POINTS")
put("truncated_binary.vtk", lb[:i + 200], "truncated")
put("truncated_header.vtk", b"# vtk DataFile Version 5.1\nx\n", "truncated")
put("third_line.vtk", la.replace(b"ASCII", b"TEXT", 1), "ASCII or BINARY")
put("point_data_count.vtk", la.replace(b"POINT_DATA 30", b"POINT_DATA 31"),
    "POINT_DATA 31 but 30 points")
put("short_array.vtk", re.sub(rb"radius 1 30 double", b"radius 1 29 double", la),
    "array 'radius' has 29 tuples for 30 points")
put("points_type.vtk", la.replace(b"POINTS 30 double", b"POINTS 30 quad"),
    "unknown data type 'quad'")
put("huge_count.vtk", la.replace(b"POINTS 30 double", b"POINTS 99999999999 double"),
    "truncated")
put("huge_count_binary.vtk", lb.replace(b"POINTS 30 double", b"POINTS 99999999999 double"),
    "truncated")
put("bad_offsets.vtk", la.replace(b"VERTICES 31 30", b"VERTICES 31 29"),
    "offsets do not match")
put("bad_number.vtk", la.replace(b"0.0003025", b"0.000x025", 1), "not a finite number")
# a negative radius and a duplicate id, in text
j = la.index(b"radius 1 30 double\n") + len(b"radius 1 30 double\n")
put("negative_radius.vtk", la[:j] + b"-" + la[j:], "radius must be positive")
k = la.index(b"id 1 30 int\n") + len(b"id 1 30 int\n")
first = la[k:].split()[0]
second = la[k:].split()[1]
put("duplicate_id.vtk", la[:k] + la[k:].replace(second, first, 1), "duplicate particle id")
# NaN in binary points
p = lb.index(b"POINTS 30 double\n") + len(b"POINTS 30 double\n")
put("nan_point.vtk", lb[:p] + struct.pack(">d", float("nan")) + lb[p + 8:],
    "not a finite number")
put("unknown_keyword.vtk", la.replace(b"POINT_DATA 30", b"BOGUS 30\nPOINT_DATA 30"),
    "unexpected keyword 'BOGUS'")
put("dataset.vtk", la.replace(b"DATASET POLYDATA", b"DATASET STRUCTURED_POINTS"),
    "not particles")
put("both_radius_diameter.vtk",
    la.replace(b"FIELD FieldData 4", b"FIELD FieldData 5").replace(
        b"radius 1 30 double", b"diameter 1 1 double\n1\nradius 1 30 double") if False else
    la.replace(b"FIELD FieldData 4", b"FIELD FieldData 5") +
    b"diameter 1 30 double\n" + b" ".join([b"0.0006"] * 30) + b"\n",
    "both radius and diameter")
# XML
put("truncated_tag.vtp", va[:va.index(b'Name="radius"') + 5], "truncated")
put("truncated_xml.vtp", va[:va.index(b"<Points>") + 40], "truncated")
put("short_array.vtp", re.sub(rb'(Name="radius" format="ascii"[^>]*>\s*)(\S+\s)', rb"\1", va),
    "array 'radius': 29 values, 30 expected")
put("long_array.vtp", re.sub(rb'(Name="radius" format="ascii"[^>]*>\s*)(\S+\s)', rb"\1\2\2", va),
    "array 'radius': more than 30 values")
put("no_points.vtp", re.sub(rb"<Points>.*</Points>", b"", va, flags=re.S), "no <Points>")
put("number_of_points.vtp", va.replace(b'NumberOfPoints="30"', b'NumberOfPoints="31"'),
    "30 values, 31 expected")
put("bad_base64.vtp", vb.replace(b"AAAA", b"AA*A", 1), "bad base64")
m = re.search(rb'Name="radius" format="binary"[^>]*>\s*(\S+)', vb)
put("base64_short.vtp", vb[:m.start(1)] + m.group(1)[:-12] + vb[m.end(1):],
    "base64 data ends early")
put("block_size.vtp", vb[:m.start(1)] + base64.b64encode(
    struct.pack("<I", 232) + base64.b64decode(m.group(1))[4:]) + vb[m.end(1):],
    "block of 232 bytes, 240 expected")
# zlib: corrupt the compressed bytes of the radius array (header kept)
m = re.search(rb'Name="radius" format="binary"[^>]*>\s*(\S+)', vz)
raw = base64.b64decode(m.group(1) + b"==")  # header+data jointly or apart
enc = m.group(1)
nb = struct.unpack("<I", base64.b64decode(enc[:8])[:4])[0]
hlen = 4 * (3 + nb)
hdr_chars = (hlen + 2) // 3 * 4
hdr = base64.b64decode(enc[:hdr_chars])[:hlen]
data = bytearray(base64.b64decode(enc[hdr_chars:]))
data[6] ^= 0xff
data[7] ^= 0xff
put("bad_zlib.vtp", vz[:m.start(1)] + enc[:hdr_chars] + base64.b64encode(bytes(data)) +
    vz[m.end(1):], "does not inflate")
h = list(struct.unpack("<%dI" % (3 + nb), hdr))
h[2] = h[2] - 8 if h[2] > 8 else h[1] - 8
put("zlib_header.vtp", vz[:m.start(1)] + base64.b64encode(struct.pack("<%dI" % (3 + nb), *h))
    + enc[hdr_chars:] + vz[m.end(1):], "zlib header gives")
put("compressor.vtp", vz.replace(b"vtkZLibDataCompressor", b"vtkLZ4DataCompressor"),
    "not supported")
put("header_type.vtp", vb.replace(b'header_type="UInt32"', b'header_type="UInt16"'),
    "header_type UInt16 not supported")
# appended
a = ur.index(b"<AppendedData")
put("truncated_appended.vtu", ur[:a + (len(ur) - a) // 2], "truncated")
put("appended_offset.vtu", re.sub(rb'offset="(\d+)"', lambda q: b'offset="%d"' %
                                  (int(q.group(1)) + 10 ** 6), ur, count=1),
    "beyond the appended data")
put("appended_b64_bad.vtp", vab[:vab.index(b"_", vab.index(b"<AppendedData")) + 5] + b"!!!!" +
    vab[vab.index(b"_", vab.index(b"<AppendedData")) + 9:], "bad base64")
put("no_piece.vtp", re.sub(rb"<Piece[^>]*>", b"", va).replace(b"</Piece>", b""),
    "before <Piece>")
put("two_pieces.vtp", va.replace(b"</Piece>", b"</Piece><Piece NumberOfPoints=\"1\"></Piece>"),
    "several <Piece>s")
put("type.vtp", va.replace(b'type="Float64" Name="radius"', b'type="Float128" Name="radius"'),
    "unknown type 'Float128'")
put("not_particles.vtp", va.replace(b'type="PolyData"', b'type="ImageData"'), "not particles")
# a broken companion bounding box
put("badbox_208911.vtk", la, "badbox_boundingBox_208911.vtk: unexpected keyword")
put("badbox_boundingBox_208911.vtk",
    rd("legacy_ascii_boundingBox_208911.vtk").replace(b"Z_COORDINATES", b"W_COORDINATES"),
    "")
expect = [e for e in expect if not e.startswith("badbox_boundingBox")]
open(os.path.join(B, "EXPECT"), "w").write("\n".join(expect) + "\n")
print(len(expect), "bad files")
