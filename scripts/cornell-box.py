#!/usr/bin/env python3
"""Writes the Cornell box example scene from the published data (../shared/data):
  examples/scenes/cornell_box.json          the scene: camera, materials, the light, the objects
  examples/scenes/cornell_box_glass.json    the same box with the classic glass sphere (ior 1.5,
                                            Fresnel) standing where the tall block stands
  examples/scenes/models/cornell_box/*.obj  one model per published surface

The data (cornell_box.csv: the vertices in mm as published; cornell_box_rgb.py: the linear-sRGB
reflectances and light colour derived from the measured spectra, white point E->D65 by Bradford)
is converted, not edited: every published vertex is used as given, each quad drawn as the two
triangles (v0, v1, v2) and (v0, v2, v3) with their own face normals (several published quads are
not planar). Two things a local model needs are added, and said so in docs/global.md:
  - the ceiling's outline contains the light quad, coplanar with it; the ceiling is cut into the
    four rectangles around the light (the same plane, no vertex moved), so neither z-fights;
  - OpenGL has no area light: the light quad (13 650 mm^2, facing -y) is stood in for by a spot
    light at its centre with cutoff 90 and exponent 1 (a small Lambertian emitter's intensity,
    I(theta) = I0 cos(theta)) and inverse-square attenuation whose constant is derived from the
    published emission (below); its radius for soft shadows is that of the disc of equal area.

Radiometry. A small emitter of radiance L and area A lights a Lambertian surface of reflectance
rho at distance d with reflected radiance rho * L * A * cos(theta_l) * cos(theta_r) / (pi d^2).
OpenGL's diffuse term with spot exponent 1 and quadratic attenuation k2 is
rho * D * cos(theta_l) * cos(theta_r) / (k2 d^2). With the light's diffuse D = the light's relative
colour (its largest channel 1) and a display value of EXPOSURE x radiance / L_max, the two agree
for k2 = pi / (EXPOSURE * A). The light quad's emission is EXPOSURE x its relative colour,
unclamped: OpenGL clamps it to white on screen, and radiosity shoots it as the area light (with
the spot light then disabled, or the light counts twice).
The reflectances are linear, so the scene's tone map encodes the picture as sRGB
("tone_map": {"transfer": "srgb"}) for every renderer.
The global ambient term stands in for the interreflected light a local model cannot compute
(issue 27's radiosity computes it); it is the one value here not derived from the data.

Run from the repository root: scripts/cornell-box.py [DATA_DIR [OUT_ROOT]] (defaults
../shared/data and .). The outputs are committed; the ctest cornell_box_script checks that they
are what this script writes.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

EXPOSURE = 50.0  # the floor below the light at about 0.5, the light quad saturated, as photographs show the box
AMBIENT = 0.12
SCENE = "examples/scenes/cornell_box.json"  # under OUT_ROOT
GLASS_SCENE = "examples/scenes/cornell_box_glass.json"
GLASS_RADIUS = 100.0  # mm: the sphere stands on the floor at the tall block's centre
MODELS = "examples/scenes/models/cornell_box"
COLOURS = {"floor": "white", "ceiling": "white", "back_wall": "white", "short_block": "white",
           "tall_block": "white", "left_wall": "red", "right_wall": "green", "light": "light"}


def read_quads(path):
    quads = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["object"], int(row["quad"]))
            quads.setdefault(key, []).append(
                (int(row["vertex"]), [float(row["x_mm"]), float(row["y_mm"]), float(row["z_mm"])]))
    objects = {}
    for (name, quad), vertices in sorted(quads.items()):
        vertices.sort()
        if [v for v, _ in vertices] != [0, 1, 2, 3]:
            sys.exit(f"{path}: {name} quad {quad}: expected vertices 0..3")
        objects.setdefault(name, []).append([p for _, p in vertices])
    return objects


def read_rgb(data_dir):
    out = subprocess.run([sys.executable, os.path.join(data_dir, "cornell_box_rgb.py"), "--csv"],
                         check=True, capture_output=True, text=True).stdout
    rgb = {}
    for row in csv.DictReader(out.splitlines()):
        if row["convention"] == "E->D65 (Bradford)":
            rgb[row["spectrum"]] = [float(row["R"]), float(row["G"]), float(row["B"])]
    return rgb


def cut_ceiling(ceiling, light):
    """The ceiling rectangle (axis-aligned in x and z at one y) less the light's rectangle: four
    quads wound as the published ceiling (counter-clockwise seen from below)."""
    (c,) = ceiling
    y = c[0][1]
    if any(p[1] != y for p in c + light[0]):
        sys.exit("the ceiling and the light are expected in one plane y = const")
    cx0, cx1 = min(p[0] for p in c), max(p[0] for p in c)
    cz0, cz1 = min(p[2] for p in c), max(p[2] for p in c)
    lx0, lx1 = min(p[0] for p in light[0]), max(p[0] for p in light[0])
    lz0, lz1 = min(p[2] for p in light[0]), max(p[2] for p in light[0])

    def rect(x0, x1, z0, z1):  # the published ceiling's order: (x1,z0) (x1,z1) (x0,z1) (x0,z0)
        return [[x1, y, z0], [x1, y, z1], [x0, y, z1], [x0, y, z0]]

    return [rect(cx0, cx1, cz0, lz0), rect(cx0, cx1, lz1, cz1), rect(cx0, lx0, lz0, lz1),
            rect(lx1, cx1, lz0, lz1)]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def write_obj(path, name, quads):
    lines = [f"# Cornell box: {name}, millimetres, as published (see scripts/cornell-box.py)",
             "# generated by scripts/cornell-box.py"]
    positions, normals, faces = [], [], []
    for q in quads:
        base = len(positions)
        positions += q
        for tri in ((0, 1, 2), (0, 2, 3)):
            a, b, c = (q[i] for i in tri)
            n = cross(sub(b, a), sub(c, a))
            length = math.sqrt(sum(x * x for x in n))
            normals.append([x / length for x in n])
            faces.append([(base + i, len(normals) - 1) for i in tri])
    lines += ["v %.1f %.1f %.1f" % tuple(p) for p in positions]
    lines += ["vn %.6f %.6f %.6f" % tuple(n) for n in normals]
    lines += ["f " + " ".join(f"{p + 1}//{n + 1}" for p, n in f) for f in faces]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def round_list(v, digits=6):
    return [round(x, digits) for x in v]


def main():
    if len(sys.argv) > 3:
        sys.exit("usage: scripts/cornell-box.py [DATA_DIR [OUT_ROOT]]")
    data_dir = sys.argv[1] if len(sys.argv) > 1 else "../shared/data"
    root = sys.argv[2] if len(sys.argv) > 2 else "."
    objects = read_quads(os.path.join(data_dir, "cornell_box.csv"))
    rgb = read_rgb(data_dir)
    light = objects["light"][0]
    objects["ceiling"] = cut_ceiling(objects["ceiling"], objects["light"])

    xs, zs = [p[0] for p in light], [p[2] for p in light]
    area = (max(xs) - min(xs)) * (max(zs) - min(zs))
    centre = [sum(xs) / 4, light[0][1], sum(zs) / 4]
    peak = max(rgb["light"])
    relative = [c / peak for c in rgb["light"]]

    models = os.path.join(root, MODELS)
    os.makedirs(models, exist_ok=True)
    order = ["floor", "ceiling", "back_wall", "right_wall", "left_wall", "short_block",
             "tall_block", "light"]
    if sorted(order) != sorted(objects):
        sys.exit(f"unexpected objects in the data: {sorted(objects)}")
    scene_objects = []
    for name in order:
        write_obj(os.path.join(models, name + ".obj"), name, objects[name])
        obj = {"name": name, "model": f"models/cornell_box/{name}.obj", "material": COLOURS[name]}
        if name in ("light", "ceiling"):
            obj["casts_shadows"] = False  # the emitter itself, and the plane the light lies in
        scene_objects.append(obj)

    def lambertian(c):
        return {"ambient": round_list(c) + [1], "diffuse": round_list(c) + [1],
                "specular": [0, 0, 0, 1], "shininess": 0}

    light_material = lambertian([0.78, 0.78, 0.78])
    # The quad's exitance in the picture's units, unclamped: the rasterizer clamps it to white,
    # radiosity (lightlab render --renderer radiosity) shoots it as the area light.
    light_material["emission"] = round_list([EXPOSURE * c for c in relative], 4) + [1]
    scene = {
        "width": 512,
        "height": 512,
        "clear_color": [0, 0, 0, 1],
        "camera": {"eye": [278, 273, -800], "center": [278, 273, 0], "up": [0, 1, 0],
                   "fovy_degrees": round(math.degrees(2 * math.atan(12.5 / 35)), 4),
                   "near": 10, "far": 3000},
        "shading": "phong",
        "raster": {"cull": "back"},
        "light_model": {"ambient": [AMBIENT, AMBIENT, AMBIENT, 1]},
        # Shadow rays (the ray tracer); shadow maps (--set shadows.mode=map) agree with them but
        # for bands at the blocks' feet (docs/shadow-maps.md, PCSS and "Not yet").
        "shadows": {"mode": "ray", "bias": 0.5},
        # The reflectances are linear RGB: the picture is sRGB-encoded (image/hdr.h).
        "tone_map": {"transfer": "srgb"},
        "materials": {"white": lambertian(rgb["white"]), "red": lambertian(rgb["red"]),
                      "green": lambertian(rgb["green"]), "light": light_material},
        "lights": [{
            "position": round_list(centre, 3) + [1],
            "ambient": [0, 0, 0, 1],
            "diffuse": round_list(relative) + [1],
            "specular": [0, 0, 0, 1],
            "spot_direction": [0, -1, 0],
            "spot_cutoff": 90,
            "spot_exponent": 1,
            "constant_attenuation": 0,
            "quadratic_attenuation": float("%.6g" % (math.pi / (EXPOSURE * area))),
            "shadow": {"radius": round(math.sqrt(area / math.pi), 3), "samples": 16},
        }],
        "objects": scene_objects,
    }
    write_scene(os.path.join(root, SCENE), scene)

    # The glass sphere (Jensen's classic caustic): in place of the tall block, on the floor at the
    # centre of the block's footprint; clear glass of index 1.5 whose reflection and refraction
    # Fresnel's term shares (optics, docs/global.md), no diffuse colour, a white highlight for
    # the local model.
    tall = [p for q in objects["tall_block"] for p in q]
    floor_y = max(p[1] for q in objects["floor"] for p in q)
    cx = (min(p[0] for p in tall) + max(p[0] for p in tall)) / 2
    cz = (min(p[2] for p in tall) + max(p[2] for p in tall)) / 2
    glass = dict(scene)
    glass["materials"] = dict(scene["materials"])
    glass["materials"]["glass"] = {"ambient": [0, 0, 0, 1], "diffuse": [0, 0, 0, 1],
                                   "specular": [1, 1, 1, 1], "shininess": 100}
    glass["objects"] = [o for o in scene_objects if o["name"] != "tall_block"] + [{
        "name": "glass_sphere", "shape": "uvSphere",
        "params": {"radius": GLASS_RADIUS, "slices": 96, "stacks": 48},
        "transform": {"translate": [round(cx, 3), round(floor_y + GLASS_RADIUS, 3), round(cz, 3)]},
        "material": "glass",
        "optics": {"reflectance": [1, 1, 1], "transmittance": [1, 1, 1], "ior": 1.5,
                   "fresnel": True},
    }]
    write_scene(os.path.join(root, GLASS_SCENE), glass)


def write_scene(path, scene):
    text = json.dumps(scene, indent=2, ensure_ascii=False)
    # Lists of numbers on one line, as the other example scenes write them.
    text = re.sub(r"\[\s+([-0-9.e,\s]+?)\s+\]",
                  lambda m: "[" + ", ".join(m.group(1).split()).replace(",,", ",") + "]", text)
    with open(path, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
