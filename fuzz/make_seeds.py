#!/usr/bin/env python3
"""Seed corpora for the fuzz targets: small, valid files of every format
and encoding the readers take (the bundled scan is far too big to mutate
usefully), the project's small test files of those formats (tests/hostile,
data/models), plus the project's own graphs and scenes.

Among them, because each reaches code no other seed does: binary_compressed
PCD (LZF with literal runs only, and with back references of both lengths),
binary big-endian PLY with double coordinates, PLY with faces (ascii, both
binary orders), binary and ASCII STL (a binary one whose header begins with
"solid").

usage: make_seeds.py SOURCE_DIR OUT_DIR   (writes OUT_DIR/<target>/...)"""
import glob
import os
import shutil
import struct
import sys

POINTS = [(1.25, -3.5, 0.001), (-0.002, 2.75, 0.007), (100.5, -0.125, 3.0), (0.0, 0.0, 1.0)]
NORMALS = [(0, 0, 1), (0, 1, 0), (1, 0, 0), (0.6, 0.8, 0)]
# A tetrahedron: every face has an area.
VERTICES = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def pcd_header(fields, sizes, types, n, data):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            f"FIELDS {' '.join(fields)}\nSIZE {' '.join(map(str, sizes))}\nTYPE {' '.join(types)}\n"
            f"COUNT {' '.join('1' for _ in fields)}\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
            f"POINTS {n}\nDATA {data}\n").encode()


def lzf_literals(raw):
    # LZF made of literal runs only (control byte n-1 < 32, then n bytes).
    out = bytearray()
    for at in range(0, len(raw), 32):
        chunk = raw[at:at + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def lzf_pack(raw):
    # Greedy LZF with back references (as plugins/io/lzf.hpp's lzf_pack):
    # the latest earlier position with the same three bytes within 8192,
    # extended up to 264 bytes; literal runs of at most 32 between.
    out, latest, literal_start, ip = bytearray(), {}, 0, 0

    def flush(end):
        nonlocal literal_start
        while literal_start < end:
            n = min(32, end - literal_start)
            out.append(n - 1)
            out.extend(raw[literal_start:literal_start + n])
            literal_start += n
    while ip + 2 < len(raw):
        key = raw[ip:ip + 3]
        candidate = latest.get(key)
        latest[key] = ip
        if candidate is None or ip - candidate > 8192:
            ip += 1
            continue
        most = min(len(raw) - ip, 264)
        length = 3
        while length < most and raw[candidate + length] == raw[ip + length]:
            length += 1
        flush(ip)
        distance, code = ip - candidate - 1, length - 2
        if code < 7:
            out.append((code << 5) | (distance >> 8))
        else:
            out += bytes([(7 << 5) | (distance >> 8), code - 7])
        out.append(distance & 0xff)
        for k in range(1, length):
            if ip + k + 2 < len(raw):
                latest[raw[ip + k:ip + k + 3]] = ip + k
        ip += length
        literal_start = ip
    flush(len(raw))
    return bytes(out)


def pcd_files():
    xyz = ["x", "y", "z"]
    rows = [p + n for p, n in zip(POINTS, NORMALS)]
    names = xyz + ["normal_x", "normal_y", "normal_z"]
    yield "ascii.pcd", pcd_header(xyz, [4] * 3, "FFF", 4, "ascii") + b"".join(
        ("%r %r %r\n" % p).encode() for p in POINTS)
    yield "ascii_normals.pcd", pcd_header(names, [4] * 6, "FFFFFF", 4, "ascii") + b"".join(
        (" ".join(map(repr, r)) + "\n").encode() for r in rows)
    yield "binary.pcd", pcd_header(xyz, [4] * 3, "FFF", 4, "binary") + b"".join(struct.pack("<3f", *p) for p in POINTS)
    yield "binary_double.pcd", pcd_header(xyz + ["intensity"], [8, 8, 8, 2], "FFFU", 4, "binary") + b"".join(
        struct.pack("<3dH", *p, 7) for p in POINTS)
    raw = b"".join(struct.pack("<%df" % len(POINTS), *[r[k] for r in rows]) for k in range(6))
    packed = lzf_literals(raw)
    yield "compressed.pcd", pcd_header(names, [4] * 6, "FFFFFF", 4, "binary_compressed") + struct.pack(
        "<II", len(packed), len(raw)) + packed
    # A grid of 64 points, field after field: repeated exponent bytes and
    # runs of equal values give short and long (length byte) back references.
    grid = [(0.25 * (i % 8), 0.25 * (i // 8), 1.5) for i in range(64)]
    raw = b"".join(struct.pack("<64f", *[p[k] for p in grid]) for k in range(3))
    packed = lzf_pack(raw)
    assert any(c >= 0xe0 for c in packed) and len(packed) < len(raw)
    yield "compressed_grid.pcd", pcd_header(xyz, [4] * 3, "FFF", 64, "binary_compressed") + struct.pack(
        "<II", len(packed), len(raw)) + packed
    # Mixed types (double coordinates, an 8-bit and a counted field) in
    # one compressed body.
    fields, sizes, types = ["x", "y", "z", "label", "rgb"], [8, 8, 8, 1, 4], "FFFUF"
    header = pcd_header(fields, sizes, types, 4, "binary_compressed").replace(b"COUNT 1 1 1 1 1", b"COUNT 1 1 1 1 2")
    raw = b"".join(struct.pack("<4d", *[p[k] for p in POINTS]) for k in range(3)) + bytes([3, 3, 3, 3]) + struct.pack("<8f", *[0.5] * 8)
    packed = lzf_pack(raw)
    yield "compressed_mixed.pcd", header + struct.pack("<II", len(packed), len(raw)) + packed
    # Organised (WIDTH x HEIGHT), integer coordinates, ascii with nan.
    yield "organised.pcd", pcd_header(xyz, [2] * 3, "III", 4, "binary").replace(b"WIDTH 4\nHEIGHT 1", b"WIDTH 2\nHEIGHT 2") + b"".join(
        struct.pack("<3h", int(p[0]), int(p[1]), int(p[2])) for p in POINTS)
    yield "ascii_nan.pcd", pcd_header(xyz, [4] * 3, "FFF", 3, "ascii") + b"1 2 3\nnan nan nan\n4 5 inf\n"


def ply_header(fmt, vertex_props, n, faces=0, face_list="list uchar int vertex_indices"):
    text = f"ply\nformat {fmt} 1.0\ncomment seed\nelement vertex {n}\n"
    text += "".join(f"property {t} {name}\n" for t, name in vertex_props)
    if faces:
        text += f"element face {faces}\nproperty {face_list}\n"
    return (text + "end_header\n").encode()


def ply_files():
    floats = [("float", "x"), ("float", "y"), ("float", "z")]
    doubles = [("double", "x"), ("double", "y"), ("double", "z")]
    normals = floats + [("float", "nx"), ("float", "ny"), ("float", "nz")]
    yield "ascii.ply", ply_header("ascii", floats, 4) + b"".join(("%r %r %r\n" % p).encode() for p in POINTS)
    yield "ascii_mesh.ply", ply_header("ascii", floats, 4, len(FACES)) + b"".join(
        ("%r %r %r\n" % v).encode() for v in VERTICES) + b"".join(("3 %d %d %d\n" % f).encode() for f in FACES)
    yield "little.ply", ply_header("binary_little_endian", normals, 4) + b"".join(
        struct.pack("<6f", *p, *n) for p, n in zip(POINTS, NORMALS))
    yield "big_double.ply", ply_header("binary_big_endian", doubles, 4) + b"".join(struct.pack(">3d", *p) for p in POINTS)
    colour = floats + [("uchar", "red"), ("uchar", "green"), ("uchar", "blue")]
    yield "colour_mesh.ply", ply_header("binary_little_endian", colour, 4, len(FACES)) + b"".join(
        struct.pack("<3f3B", *v, 1, 2, 3) for v in VERTICES) + b"".join(struct.pack("<B3i", 3, *f) for f in FACES)
    # Binary big endian, double coordinates, with faces (uint corners named
    # vertex_index) and a face property after the list.
    yield "big_double_mesh.ply", ply_header("binary_big_endian", doubles, 4, len(FACES),
                                            "list uchar uint vertex_index\nproperty uchar flags") + b"".join(
        struct.pack(">3d", *v) for v in VERTICES) + b"".join(struct.pack(">B3IB", 3, *f, 0) for f in FACES)
    # Little endian, int16 coordinates and a list in the vertex element, a
    # quad face (fanned into two triangles), an element before the vertices.
    shorts = [("short", "x"), ("short", "y"), ("short", "z"), ("list uchar float", "extra")]
    text = "ply\nformat binary_little_endian 1.0\nelement camera 1\nproperty list uchar double view\n"
    text += "element vertex 4\n" + "".join(f"property {t} {n}\n" for t, n in shorts)
    text += "element face 1\nproperty list int int vertex_indices\nend_header\n"
    quad = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)]
    yield "int_quad.ply", text.encode() + struct.pack("<B2d", 2, 0.5, 1.5) + b"".join(
        struct.pack("<3hBf", *v, 1, 0.25) for v in quad) + struct.pack("<5i", 4, 0, 1, 2, 3)
    # ASCII with normals (nx ny nz), CRLF line ends.
    text = ply_header("ascii", normals, 4).replace(b"\n", b"\r\n") + b"".join(
        ("%r %r %r %r %r %r\r\n" % (p + n)).encode() for p, n in zip(POINTS, NORMALS))
    yield "ascii_normals_crlf.ply", text


def normal(face):
    a, b, c = (VERTICES[i] for i in face)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_files():
    text = "solid seed\n"
    for f in FACES:
        text += "  facet normal %g %g %g\n    outer loop\n" % normal(f)
        text += "".join("      vertex %g %g %g\n" % VERTICES[i] for i in f)
        text += "    endloop\n  endfacet\n"
    yield "ascii.stl", (text + "endsolid seed\n").encode()
    body = b"".join(struct.pack("<12fH", *normal(f), *[c for i in f for c in VERTICES[i]], 0) for f in FACES)
    yield "binary.stl", b"seed".ljust(80, b" ") + struct.pack("<I", len(FACES)) + body
    # Binary, but its header begins with "solid" as many exporters write:
    # the size tells it apart.
    yield "binary_solid.stl", b"solid exported binary".ljust(80, b" ") + struct.pack("<I", len(FACES)) + body
    # ASCII: upper-case keywords, tabs, CRLF, two solids.
    text = ""
    for name, faces in (("first", FACES[:2]), ("second", FACES[2:])):
        text += "SOLID %s\r\n" % name
        for f in faces:
            text += "\tFACET NORMAL %g %g %g\r\n\t\tOUTER LOOP\r\n" % normal(f)
            text += "".join("\t\t\tVERTEX %.6e %.6e %.6e\r\n" % VERTICES[i] for i in f)
            text += "\t\tENDLOOP\r\n\tENDFACET\r\n"
        text += "ENDSOLID %s\r\n" % name
    yield "ascii_two_solids.stl", text.encode()


def obj_files():
    v = "".join("v %g %g %g\n" % p for p in VERTICES)
    yield "plain.obj", (v + "".join("f %d %d %d\n" % tuple(i + 1 for i in f) for f in FACES)).encode()
    vn = "".join("vn %g %g %g\n" % normal(f) for f in FACES)
    faces = "".join("f %d//%d %d//%d %d//%d\n" % (f[0] + 1, k + 1, f[1] + 1, k + 1, f[2] + 1, k + 1) for k, f in enumerate(FACES))
    yield "normals.obj", ("# seed\no tetra\n" + v + vn + "g faces\n" + faces).encode()
    yield "quad.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
    # Texture and normal indices, negative (relative) indices, comments.
    yield "relative.obj", (b"# relative\nmtllib none.mtl\nv 0 0 0\nv 1 0 0 1.0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                           b"vn 0 0 1\nusemtl none\nf -3/1/1 -2/2/1 -1/3/1 # a face\ns off\nv 0 0 1\nf 1/1 2/2 -1/3\n")


# Graphs built only from the testing plugin's types, which the graph
# target validates against (the ladder graphs' types are not loaded there).
TESTING_GRAPHS = {
    "two_pass.yaml": """graph: two_pass
passes: 2
params: {start: 1, scene: {default: "${graph_dir}/a.pcd", doc: a path}}
nodes:
  - {id: acc, type: testing.accumulate, params: {start: "${start}", step: 2}}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs: {score: acc.out}
""",
    "sink.yaml": """params:
  n: {default: 100}
  list: [1, 2, 3]
nodes:
  - id: cloud
    type: testing.synthetic_cloud
    params: {count: "${n}"}
  - {id: sink, type: testing.cloud_sink}
edges:
  - cloud.out -> sink.in
""",
}


def main():
    source, out = sys.argv[1], sys.argv[2]
    def put(target, name, data):
        os.makedirs(os.path.join(out, target), exist_ok=True)
        with open(os.path.join(out, target, name), "wb") as f:
            f.write(data)
    for generator, target in ((pcd_files, "fuzz_pcd"), (ply_files, "fuzz_ply"), (stl_files, "fuzz_stl"), (obj_files, "fuzz_obj")):
        for name, data in generator():
            put(target, name, data)
    # The project's own small files of these formats (the fuzzers' -max_len
    # is 65536), hostile ones included.
    for path in sorted(glob.glob(os.path.join(source, "tests/hostile/*")) + glob.glob(os.path.join(source, "data/models/*"))):
        extension = os.path.splitext(path)[1].lower()
        if extension in (".pcd", ".ply", ".stl", ".obj") and os.path.getsize(path) <= 65536:
            with open(path, "rb") as f:
                put("fuzz_" + extension[1:], os.path.basename(os.path.dirname(path)) + "_" + os.path.basename(path), f.read())
    for name, text in TESTING_GRAPHS.items():
        put("fuzz_graph", name, text.encode())
    for path in glob.glob(os.path.join(source, "tests/bad_graphs/*.yaml")) + glob.glob(os.path.join(source, "graphs/*.yaml")):
        os.makedirs(os.path.join(out, "fuzz_graph"), exist_ok=True)
        shutil.copy(path, os.path.join(out, "fuzz_graph", os.path.basename(os.path.dirname(path)) + "_" + os.path.basename(path)))
    for path in glob.glob(os.path.join(source, "scenes/*.yaml")):
        os.makedirs(os.path.join(out, "fuzz_scene"), exist_ok=True)
        shutil.copy(path, os.path.join(out, "fuzz_scene", os.path.basename(path)))


if __name__ == "__main__":
    main()
