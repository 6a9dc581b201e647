#!/usr/bin/env python3
"""Writes the small glTF example models of examples/gltf/, which the tests also load (run from anywhere).

cube.gltf         a unit cube, 24 vertices with flat normals, indexed (UNSIGNED_SHORT), one material
cube_shared.glb   the same cube with 8 shared vertices and no normals (glim computes them), binary
icosphere.gltf    an icosphere (2 subdivisions, radius 1) without normals, UNSIGNED_INT indices
hierarchy.gltf    a node hierarchy: a root with TRS, two children (one by matrix), a grandchild,
                  reusing the cube mesh, with three materials
strip_fan.gltf    non-indexed TRIANGLE_STRIP and TRIANGLE_FAN primitives, interleaved (byteStride 24)
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Builder:
    def __init__(self):
        self.buf = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "glim examples/gltf/make_models.py"},
                    "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                    "scenes": [{"nodes": []}], "scene": 0, "materials": []}

    def view(self, data, stride=None):
        while len(self.buf) % 4:
            self.buf.append(0)
        v = {"buffer": 0, "byteOffset": len(self.buf), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.buf += data
        self.doc["bufferViews"].append(v)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, view, ctype, count, typ, offset=0, minmax=None):
        a = {"bufferView": view, "componentType": ctype, "count": count, "type": typ}
        if offset:
            a["byteOffset"] = offset
        if minmax:
            a["min"], a["max"] = minmax
        self.doc["accessors"].append(a)
        return len(self.doc["accessors"]) - 1

    def vec3(self, values):
        data = b"".join(struct.pack("<3f", *v) for v in values)
        lo = [min(v[i] for v in values) for i in range(3)]
        hi = [max(v[i] for v in values) for i in range(3)]
        return self.accessor(self.view(data), 5126, len(values), "VEC3", minmax=(lo, hi))

    def indices(self, idx, ctype):
        fmt = {5121: "B", 5123: "H", 5125: "I"}[ctype]
        return self.accessor(self.view(struct.pack("<%d%s" % (len(idx), fmt), *idx)), ctype, len(idx), "SCALAR")

    def material(self, name, base, metallic, roughness, emissive=(0, 0, 0)):
        self.doc["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": list(base), "metallicFactor": metallic, "roughnessFactor": roughness},
            "emissiveFactor": list(emissive)})
        return len(self.doc["materials"]) - 1

    def mesh(self, name, primitives):
        self.doc["meshes"].append({"name": name, "primitives": primitives})
        return len(self.doc["meshes"]) - 1

    def node(self, **kw):
        self.doc["nodes"].append(kw)
        return len(self.doc["nodes"]) - 1

    def finish(self):
        self.doc["buffers"] = [{"byteLength": len(self.buf)}]
        if not self.doc["materials"]:
            del self.doc["materials"]

    def write_gltf(self, name):
        self.finish()
        self.doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
            base64.b64encode(bytes(self.buf)).decode()
        with open(os.path.join(HERE, name), "w") as f:
            json.dump(self.doc, f, indent=1)
            f.write("\n")

    def write_glb(self, name):
        self.finish()
        js = json.dumps(self.doc).encode()
        js += b" " * (-len(js) % 4)
        bin_ = bytes(self.buf) + b"\0" * (-len(self.buf) % 4)
        out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(bin_))
        out += struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(bin_), b"BIN\0") + bin_
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(out)


FACES = [  # (normal, u, v): corners n - u - v, n + u - v, n + u + v, n - u + v (counter-clockwise seen from n)
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
]


def cube_flat():
    pos, nor, idx = [], [], []
    for n, u, v in FACES:
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append(tuple(0.5 * (n[i] + su * u[i] + sv * v[i]) for i in range(3)))
            nor.append(n)
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nor, idx


def cube_shared():
    corners = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    pos, _, idx = cube_flat()
    return corners, [corners.index(pos[i]) for i in idx]


def icosphere(levels):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache, out = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][i] + verts[b][i]) / 2 for i in range(3)]
                r = math.sqrt(sum(c * c for c in m))
                verts.append(tuple(c / r for c in m))
                cache[key] = len(verts) - 1
            return cache[key]
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return verts, [i for f in faces for i in f]


def main():
    pos, nor, idx = cube_flat()
    b = Builder()
    m = b.material("red plastic", (0.8, 0.1, 0.1, 1), 0.0, 0.4)
    b.mesh("cube", [{"attributes": {"POSITION": b.vec3(pos), "NORMAL": b.vec3(nor)},
                     "indices": b.indices(idx, 5123), "material": m}])
    b.doc["scenes"][0]["nodes"].append(b.node(name="cube", mesh=0))
    b.write_gltf("cube.gltf")

    corners, sidx = cube_shared()
    b = Builder()
    b.mesh("cube_shared", [{"attributes": {"POSITION": b.vec3(corners)}, "indices": b.indices(sidx, 5121)}])
    b.doc["scenes"][0]["nodes"].append(b.node(name="cube", mesh=0))
    b.write_glb("cube_shared.glb")

    verts, fidx = icosphere(2)
    b = Builder()
    b.mesh("icosphere", [{"attributes": {"POSITION": b.vec3(verts)}, "indices": b.indices(fidx, 5125)}])
    b.doc["scenes"][0]["nodes"].append(b.node(name="icosphere", mesh=0))
    b.write_gltf("icosphere.gltf")

    b = Builder()
    body = b.material("body", (0.2, 0.4, 0.9, 1), 0.0, 0.5)
    gold = b.material("gold", (1.0, 0.77, 0.34, 1), 1.0, 0.3)
    glow = b.material("glow", (0.1, 0.1, 0.1, 1), 0.0, 1.0, (0.9, 0.6, 0.1))
    p, n_, i = b.vec3(pos), b.vec3(nor), b.indices(idx, 5123)
    for mat, name in ((body, "body"), (gold, "arm"), (glow, "lamp")):
        b.mesh(name, [{"attributes": {"POSITION": p, "NORMAL": n_}, "indices": i, "material": mat}])
    lamp = b.node(name="lamp", mesh=2, translation=[0, 0.6, 0], scale=[1.3, 0.25, 1.3])
    # A matrix node (column-major): scale (0.3, 1.5, 0.3) then translate (-0.8, 0.5, 0).
    left = b.node(name="left arm", mesh=1, matrix=[0.3, 0, 0, 0, 0, 1.5, 0, 0, 0, 0, 0.3, 0, -0.8, 0.5, 0, 1])
    # glTF quaternions are (x, y, z, w) = (sin(a/2) axis, cos(a/2)) for a rotation by a.
    s = math.sin(math.radians(7.5))
    c = math.cos(math.radians(7.5))
    right = b.node(name="right arm", mesh=1, translation=[0.8, 0.5, 0], rotation=[0, 0, s, c],
                   scale=[0.3, 1.5, 0.3], children=[lamp])
    root = b.node(name="robot", mesh=0, translation=[0, -0.3, 0], rotation=[0, math.sin(math.radians(-7.5)), 0,
                  math.cos(math.radians(-7.5))], children=[left, right])
    b.doc["scenes"][0]["nodes"].append(root)
    b.write_gltf("hierarchy.gltf")

    # A strip (a zig-zag band) and a fan (a hexagon), interleaved position + normal, non-indexed.
    strip = []
    for k in range(6):
        x = -1 + 0.4 * k
        strip += [(x, -0.4, 0.0), (x, -1.0, 0.0)]
    fan = [(0.0, 0.6, 0.0)] + [(0.5 * math.cos(a), 0.6 + 0.5 * math.sin(a), 0.0)
                               for a in (math.radians(60 * k) for k in range(7))]
    b = Builder()
    inter = b"".join(struct.pack("<6f", *v, 0, 0, 1) for v in strip + fan)
    view = b.view(inter, stride=24)
    ns = len(strip)
    bounds = lambda vs: ([min(v[i] for v in vs) for i in range(3)], [max(v[i] for v in vs) for i in range(3)])
    sp = b.accessor(view, 5126, ns, "VEC3", 0, bounds(strip))
    sn = b.accessor(view, 5126, ns, "VEC3", 12)
    fp = b.accessor(view, 5126, len(fan), "VEC3", 24 * ns, bounds(fan))
    fn = b.accessor(view, 5126, len(fan), "VEC3", 24 * ns + 12)
    b.mesh("strip_fan", [{"attributes": {"POSITION": sp, "NORMAL": sn}, "mode": 5},
                         {"attributes": {"POSITION": fp, "NORMAL": fn}, "mode": 6}])
    b.doc["scenes"][0]["nodes"].append(b.node(name="strip_fan", mesh=0))
    b.write_gltf("strip_fan.gltf")


if __name__ == "__main__":
    main()
