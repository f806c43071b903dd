#!/usr/bin/env python3
"""Writes scenes/cornell_box.gltf: the Cornell box, glTF 2.0, one embedded
base64 buffer, Python 3 standard library only.

Geometry is the measured box of the Cornell Program of Computer Graphics
("Cornell Box Data", https://www.graphics.cornell.edu/online/box/data.html),
millimetres converted to metres: x from 0 (green wall) to 0.556 (red wall), y
up from 0 to 0.5488, z from 0 (open front) to 0.5592 (back wall). The two
blocks stand rotated on the floor as measured. The quads are flat (no
normals); each is wound counter-clockwise seen from the inside of the room
(walls) or from outside the block (blocks), so geometric normals face the
viewer. The ceiling light is a quad just below the ceiling with an emissive
material: radiance (17, 12, 4) W/(sr m^2), the value of the pbrt and Mitsuba
Cornell scenes, written as emissiveFactor (1, 12/17, 4/17) times
KHR_materials_emissive_strength 17. It is the box's only light, so renderers
light the box by it (and not by a default light).

The camera is the measured one: at (0.278, 0.273, -0.8) looking along +z
(the node is turned 180 degrees about y, since a glTF camera looks down -z),
focal length 35 mm on a 25 mm film: yfov = 2 atan(12.5 / 35) = 0.686 rad.
The render is square.

Triangle count: 5 room quads + 1 light quad + 5 + 5 block faces = 16 quads,
32 triangles. Usage: tools/make-cornell-box.py [output]
"""
import base64
import json
import math
import os
import struct
import sys

MM = 0.001

# Quads as listed in the Cornell data (mm); winding is fixed below.
ROOM = {
    "floor": [(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)],
    "ceiling": [(556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0)],
    "back": [(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556, 548.8, 559.2)],
    "right": [(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)],
    "left": [(552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2), (556, 548.8, 0)],
}
# 0.1 mm below the ceiling so the two never coincide.
LIGHT = [(343, 548.7, 227), (343, 548.7, 332), (213, 548.7, 332), (213, 548.7, 227)]
SHORT_BLOCK = [
    [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)],
    [(290, 0, 114), (290, 165, 114), (240, 165, 272), (240, 0, 272)],
    [(130, 0, 65), (130, 165, 65), (290, 165, 114), (290, 0, 114)],
    [(82, 0, 225), (82, 165, 225), (130, 165, 65), (130, 0, 65)],
    [(240, 0, 272), (240, 165, 272), (82, 165, 225), (82, 0, 225)],
]
TALL_BLOCK = [
    [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)],
    [(423, 0, 247), (423, 330, 247), (472, 330, 406), (472, 0, 406)],
    [(472, 0, 406), (472, 330, 406), (314, 330, 456), (314, 0, 456)],
    [(314, 0, 456), (314, 330, 456), (265, 330, 296), (265, 0, 296)],
    [(265, 0, 296), (265, 330, 296), (423, 330, 247), (423, 0, 247)],
]

# Linear reflectances commonly used for the Cornell box (pbrt/Mitsuba scenes).
MATERIALS = [
    {"name": "White", "pbrMetallicRoughness": {
        "baseColorFactor": [0.725, 0.71, 0.68, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}},
    {"name": "Red", "pbrMetallicRoughness": {
        "baseColorFactor": [0.63, 0.065, 0.05, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}},
    {"name": "Green", "pbrMetallicRoughness": {
        "baseColorFactor": [0.14, 0.45, 0.091, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}},
    {"name": "Light", "emissiveFactor": [1.0, 0.7059, 0.2353],
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 17.0}},
     "pbrMetallicRoughness": {
        "baseColorFactor": [0.78, 0.78, 0.78, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}},
]
WHITE, RED, GREEN, LIGHT_MAT = range(4)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def centre(points):
    return tuple(sum(c) / len(points) for c in zip(*points))


def facing(quad, direction):
    """The quad, reversed if needed so its normal (counter-clockwise
    winding) has a positive component along `direction`."""
    n = cross(sub(quad[1], quad[0]), sub(quad[2], quad[0]))
    return list(quad) if dot(n, direction) > 0 else list(reversed(quad))


ROOM_CENTRE = (278.0, 274.4, 279.6)


def room_quad(quad):
    return facing(quad, sub(ROOM_CENTRE, centre(quad)))  # towards the inside


def block_quads(faces):
    c = centre([p for f in faces for p in f])
    return [facing(f, sub(centre(f), c)) for f in faces]  # away from the block


class Writer:
    """Accumulates positions and u16 indices into one buffer."""

    def __init__(self):
        self.positions = bytearray()
        self.indices = bytearray()
        self.accessors = []  # (kind, byte offset, count, min, max)

    def primitive(self, quads, material):
        first_vertex = len(self.positions) // 12
        index_offset = len(self.indices)
        points = [tuple(c * MM for c in p) for q in quads for p in q]
        for p in points:
            self.positions += struct.pack("<3f", *p)
        for q in range(len(quads)):
            b = 4 * q
            self.indices += struct.pack("<6H", b, b + 1, b + 2, b, b + 2, b + 3)
        lo = [min(p[i] for p in points) for i in range(3)]
        hi = [max(p[i] for p in points) for i in range(3)]
        # POSITION min/max are required (glTF 2.0 §3.6.2); values rounded to float32.
        f32 = lambda v: struct.unpack("<f", struct.pack("<f", v))[0]
        self.accessors.append(("pos", first_vertex * 12, len(points), [f32(v) for v in lo], [f32(v) for v in hi]))
        self.accessors.append(("idx", index_offset, 6 * len(quads), None, None))
        n = len(self.accessors)
        return {"attributes": {"POSITION": n - 2}, "indices": n - 1, "material": material}

    def gltf_parts(self):
        while len(self.positions) % 4:
            self.positions += b"\0"
        data = bytes(self.positions) + bytes(self.indices)
        views = [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(self.positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(self.positions), "byteLength": len(self.indices), "target": 34963},
        ]
        accessors = []
        for kind, offset, count, lo, hi in self.accessors:
            if kind == "pos":
                accessors.append({"bufferView": 0, "byteOffset": offset, "componentType": 5126,
                                  "count": count, "type": "VEC3", "min": lo, "max": hi})
            else:
                accessors.append({"bufferView": 1, "byteOffset": offset, "componentType": 5123,
                                  "count": count, "type": "SCALAR"})
        uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode("ascii")
        return [{"byteLength": len(data), "uri": uri}], views, accessors


def build():
    w = Writer()
    room = [
        w.primitive([room_quad(ROOM[k]) for k in ("floor", "ceiling", "back")], WHITE),
        w.primitive([room_quad(ROOM["left"])], RED),
        w.primitive([room_quad(ROOM["right"])], GREEN),
    ]
    light = w.primitive([facing(LIGHT, (0, -1, 0))], LIGHT_MAT)  # faces down
    short = w.primitive(block_quads(SHORT_BLOCK), WHITE)
    tall = w.primitive(block_quads(TALL_BLOCK), WHITE)
    buffers, views, accessors = w.gltf_parts()
    yfov = 2.0 * math.atan(12.5 / 35.0)
    return {
        "asset": {"version": "2.0", "generator": "vkrt tools/make-cornell-box.py"},
        "extensionsUsed": ["KHR_materials_emissive_strength"],
        "scene": 0,
        "scenes": [{"name": "Cornell box", "nodes": [0, 1, 2, 3, 4]}],
        "nodes": [
            {"name": "Room", "mesh": 0},
            {"name": "Light", "mesh": 1},
            {"name": "ShortBlock", "mesh": 2},
            {"name": "TallBlock", "mesh": 3},
            {"name": "Camera", "camera": 0, "translation": [0.278, 0.273, -0.8],
             "rotation": [0.0, 1.0, 0.0, 0.0]},
        ],
        "meshes": [
            {"name": "Room", "primitives": room},
            {"name": "Light", "primitives": [light]},
            {"name": "ShortBlock", "primitives": [short]},
            {"name": "TallBlock", "primitives": [tall]},
        ],
        "cameras": [{"name": "Camera", "type": "perspective", "perspective": {
            "yfov": round(yfov, 6), "aspectRatio": 1.0, "znear": 0.01, "zfar": 10.0}}],
        "materials": MATERIALS,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": buffers,
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "scenes", "cornell_box.gltf")
    with open(out, "w", encoding="ascii") as f:
        json.dump(build(), f, indent=1)
        f.write("\n")
    print(f"wrote {os.path.normpath(out)}")


if __name__ == "__main__":
    main()
