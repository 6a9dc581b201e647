#!/usr/bin/env python3
"""Writes the small glTF files of tests/gltf/ that gltf_load_test reads: one
per loading case (extensions, quantization, morph targets, dropped content,
glTF 1.0, bad integers and buffers). Python 3, standard library only."""

import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


def write(name, doc):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


# One float triangle: positions (36 bytes), normals (36), indices (6 + 2 padding).
POS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
NOR = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
IDX = struct.pack("<4H", 0, 1, 2, 0)
TRI = POS + NOR + IDX


def triangle(**extra):
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(TRI), "uri": data_uri(TRI)}],
    }
    doc.update(extra)
    return doc


write("requires_draco.gltf", triangle(extensionsUsed=["KHR_draco_mesh_compression"],
                                      extensionsRequired=["KHR_draco_mesh_compression"]))
write("uses_unsupported.gltf", triangle(extensionsUsed=["KHR_texture_transform", "KHR_materials_clearcoat"]))

# KHR_mesh_quantization: primitive 0 has normalized UNSIGNED_SHORT positions
# (stride 8) and normalized BYTE normals (stride 4); primitive 1 has plain
# SHORT positions. The node scales the unit grid back, as quantizers do.
QPOS = struct.pack("<4H4H4H", 0, 0, 0, 0, 65535, 0, 0, 0, 0, 32768, 65535, 0)
QNOR = struct.pack("<4b4b4b", 0, 0, 127, 0, 0, 0, -128, 0, 127, 0, 0, 0)
SPOS = struct.pack("<4h4h4h", -3, 0, 0, 0, 7, 0, 0, 0, 0, -32768, 2, 0)
QBUF = QPOS + QNOR + SPOS
quantized = {
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_mesh_quantization"],
    "extensionsRequired": ["KHR_mesh_quantization"],
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "scale": [2, 2, 2]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}},
                               {"attributes": {"POSITION": 2}}]}],
    "accessors": [
        {"bufferView": 0, "componentType": 5123, "normalized": True, "count": 3, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5120, "normalized": True, "count": 3, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5122, "count": 3, "type": "VEC3"},
    ],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 24, "byteStride": 8},
        {"buffer": 0, "byteOffset": 24, "byteLength": 12, "byteStride": 4},
        {"buffer": 0, "byteOffset": 36, "byteLength": 24, "byteStride": 8},
    ],
    "buffers": [{"byteLength": len(QBUF), "uri": data_uri(QBUF)}],
}
write("quantized.gltf", quantized)
unlisted = dict(quantized)
del unlisted["extensionsUsed"], unlisted["extensionsRequired"]
write("quantized_unlisted.gltf", unlisted)

# Morph targets: target 0 moves every position by (0, 0, 1) and turns the
# normals to +x; target 1 moves them by (2, 0, 0). Mesh weights [0.5, 0.25];
# node 1 has its own weights [1, 0].
T0P = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
T0N = struct.pack("<9f", 1, 0, -1, 1, 0, -1, 1, 0, -1)
T1P = struct.pack("<9f", 2, 0, 0, 2, 0, 0, 2, 0, 0)
MBUF = TRI + T0P + T0N + T1P
morph = triangle()
morph["nodes"] = [{"mesh": 0}, {"mesh": 0, "weights": [1, 0], "translation": [5, 0, 0]}]
morph["scenes"] = [{"nodes": [0, 1]}]
morph["meshes"][0]["weights"] = [0.5, 0.25]
morph["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 3, "NORMAL": 4}, {"POSITION": 5}]
morph["accessors"] += [{"bufferView": v, "componentType": 5126, "count": 3, "type": "VEC3"} for v in (3, 4, 5)]
morph["bufferViews"] += [{"buffer": 0, "byteOffset": 80 + 36 * k, "byteLength": 36} for k in range(3)]
morph["buffers"] = [{"byteLength": len(MBUF), "uri": data_uri(MBUF)}]
write("morph.gltf", morph)

# Dropped content: COLOR_0 on two primitives and a skinned node.
COL = struct.pack("<12f", 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1)
IBM = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
DBUF = TRI + COL + IBM
dropped = triangle()
prim = {"attributes": {"POSITION": 0, "NORMAL": 1, "COLOR_0": 3}, "indices": 2}
dropped["meshes"] = [{"primitives": [prim, dict(prim)]}]
dropped["nodes"] = [{"mesh": 0, "skin": 0}, {"children": [0]}, {}]
dropped["scenes"] = [{"nodes": [1]}]
dropped["skins"] = [{"joints": [2], "inverseBindMatrices": 4}]
dropped["accessors"] += [{"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"},
                         {"bufferView": 4, "componentType": 5126, "count": 1, "type": "MAT4"}]
dropped["bufferViews"] += [{"buffer": 0, "byteOffset": 80, "byteLength": 48},
                           {"buffer": 0, "byteOffset": 128, "byteLength": 64}]
dropped["buffers"] = [{"byteLength": len(DBUF), "uri": data_uri(DBUF)}]
write("dropped_content.gltf", dropped)

# EXT_mesh_gpu_instancing: three instances by TRANSLATION and SCALE.
ITR = struct.pack("<9f", 0, 0, 0, 10, 0, 0, 0, 10, 0)
ISC = struct.pack("<9f", 1, 1, 1, 2, 2, 2, 1, 1, 3)
IBUF = TRI + ITR + ISC
inst = triangle(extensionsUsed=["EXT_mesh_gpu_instancing"])
inst["nodes"] = [{"mesh": 0, "translation": [0, 0, -1],
                  "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 3, "SCALE": 4}}}}]
inst["accessors"] += [{"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC3"}]
inst["bufferViews"] += [{"buffer": 0, "byteOffset": 80, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 116, "byteLength": 36}]
inst["buffers"] = [{"byteLength": len(IBUF), "uri": data_uri(IBUF)}]
write("gpu_instancing.gltf", inst)

unlit = triangle(extensionsUsed=["KHR_materials_unlit"])
unlit["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 0.5]},
                       "extensions": {"KHR_materials_unlit": {}}}]
unlit["meshes"][0]["primitives"][0]["material"] = 0
write("unlit.gltf", unlit)

# glTF 1.0: objects keyed by id, asset.version "1.0"; one without an asset;
# and a binary glTF 1.0 (header version 1, then the JSON as its content).
gltf1 = {
    "asset": {"version": "1.0"},
    "scene": "defaultScene",
    "scenes": {"defaultScene": {"nodes": ["node_1"]}},
    "nodes": {"node_1": {"meshes": ["mesh_1"]}},
    "meshes": {"mesh_1": {"primitives": []}},
}
write("gltf1.gltf", gltf1)
gltf1_noasset = dict(gltf1)
del gltf1_noasset["asset"]
write("gltf1_no_asset.gltf", gltf1_noasset)
content = json.dumps(gltf1).encode()
content += b" " * (-len(content) % 4)
with open(os.path.join(HERE, "gltf1.glb"), "wb") as f:
    f.write(b"glTF" + struct.pack("<IIII", 1, 20 + len(content), len(content), 0) + content)

# accessors[3].byteOffset is -12 (tinygltf would read it as 0).
neg = triangle()
neg["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 3
neg["accessors"].append({"bufferView": 1, "byteOffset": -12, "componentType": 5126, "count": 3, "type": "VEC3"})
write("negative_offset.gltf", neg)

# Buffers naming a directory (this one) and /dev/zero (from any depth, since
# ".." at the root is the root).
write("buffer_directory.gltf", triangle(buffers=[{"byteLength": 80, "uri": "."}]))
write("buffer_dev_zero.gltf", triangle(buffers=[{"byteLength": 80, "uri": "../" * 32 + "dev/zero"}]))

empty = triangle()
empty["scenes"] = [{"nodes": []}]
write("empty_scene.gltf", empty)

# KHR_lights_punctual: a directional light turned to shine down -Y, a point
# light at (0, 2, 0) and a spot light at (1, 0, 3) shining down -Z, each placed
# by a node; the triangle is drawn by node 0.
lights = triangle(extensionsUsed=["KHR_lights_punctual"])
lights["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 2},
    {"type": "point", "color": [0, 1, 0], "intensity": 3, "range": 10},
    {"type": "spot", "intensity": 1, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
]}}
lights["nodes"] = [
    {"mesh": 0},
    {"rotation": [-0.7071067811865476, 0, 0, 0.7071067811865476],
     "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"translation": [1, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 2}}},
]
lights["scenes"] = [{"nodes": [0, 1, 2, 3]}]
write("lights.gltf", lights)
