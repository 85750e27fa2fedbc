#!/usr/bin/env python3
"""Writes the benchmark scenes of shared/bench-scenes.md into bench/: the sphere grids
(spheres_10k/100k/1m.json and their _aa variants), textured.json and transparent.json (whose
ground plane and seeded random placement tessera's generators cannot express directly).
Deterministic: rerunning it rewrites the same files, byte for byte.
With --stacks S it writes one sphere grid of S stacks (4 S (S - 1) triangles in all) to -o instead:
the growth sweep's scenes (bench/sweep.sh). With --points N or --lines N a point cloud or a field of
random segments (bench/lines_points.sh)."""
import argparse, json, math, os, random

HERE = os.path.dirname(os.path.abspath(__file__))


def ground(x0, x1, z0, z1, n, uv_scale):
    """A plane at y = 0 from x0..x1, z0..z1, n x n quads, facing +Y, uv = world (x, z) * uv_scale."""
    pos, uv, tris = [], [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x = x0 + (x1 - x0) * i / n
            z = z0 + (z1 - z0) * j / n
            pos.append([round(x, 4), 0, round(z, 4)])
            uv.append([round(x * uv_scale, 4), round(z * uv_scale, 4)])
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 1, a + n + 2
            # counter-clockwise seen from above (+Y)
            tris += [[a, c, b], [b, c, d]]
    return {"positions": pos, "normals": [[0, 1, 0]] * len(pos), "texcoords": uv, "triangles": tris}


def camera(eye, target):
    return {"look_at": {"eye": eye, "target": target, "up": [0, 1, 0], "fovy": 45, "near": 0.5, "far": 500}}



def spheres(stacks, antialias=False, width=1920, height=1080):
    """The 16 x 9 grid of overlapping UV spheres: S stacks, 2S slices, 144 spheres of
    2 * 2S * (S - 1) triangles each."""
    mats, objects = [], []
    for r in range(9):
        for c in range(16):
            name = f"sphere_{r}_{c}"
            mats.append({"name": name, "ka": 1, "kd": 1, "ks": 0.8, "n": 40,
                         "od": [round(0.3 + 0.7 * c / 15, 6), round(0.3 + 0.6 * r / 8, 6),
                                round(0.9 - 0.6 * c / 15, 6)],
                         "os": [1, 1, 1]})
            objects.append({"name": name,
                            "mesh": {"generator": "sphere", "radius": 0.62, "stacks": stacks,
                                     "slices": 2 * stacks},
                            "material": name,
                            "transforms": [{"translate": [c - 7.5, r - 4, 0.3 if (r + c) % 2 else -0.3]}]})
    options = {"shading": "gouraud", "cull": "back", "depth_func": "less", "clip": "clip", "chunk_size": 32}
    if antialias:
        options["antialias"] = "abuffer8"
    return {
        "viewport": {"width": width, "height": height, "background": [0.05, 0.05, 0.08]},
        "camera": camera([0, 0, 11.11], [0, 0, 0]),
        "lights": [{"type": "ambient", "colour": [0.15, 0.15, 0.18]},
                   {"type": "point", "position": [-3, 4, 6], "ambient": [0.1, 0.1, 0.1], "colour": [1.0, 0.95, 0.9],
                    "specular": [1, 1, 1], "attenuation": [1, 0.02, 0.002]}],
        "materials": mats,
        "objects": objects,
        "options": options,
    }

def point_cloud(n, size=2, width=1920, height=1080):
    """n points on a seeded random shell of radius 4 around the origin, each its own colour,
    squares of `size` pixels, unlit: the lines-and-points bench's point cloud."""
    rng = random.Random(11)
    pos, col = [], []
    for _ in range(n):
        z = rng.uniform(-1, 1)
        t = rng.uniform(0, 2 * math.pi)
        r = 4 * (0.9 + 0.1 * rng.random())
        q = math.sqrt(1 - z * z)
        pos.append([round(r * q * math.cos(t), 4), round(r * z, 4), round(r * q * math.sin(t), 4)])
        col.append([round(0.5 + 0.5 * q * math.cos(t), 3), round(0.5 + 0.5 * z, 3), round(0.5 + 0.5 * q * math.sin(t), 3)])
    return {
        "viewport": {"width": width, "height": height, "background": [0.02, 0.02, 0.03]},
        "camera": camera([0, 0, 11.11], [0, 0, 0]),
        "lights": [],
        "materials": [{"name": "cloud", "ka": 1, "kd": 0, "ks": 0, "od": [1, 1, 1], "point_size": size}],
        "objects": [{"name": "cloud", "mesh": {"positions": pos, "colours": col, "points": list(range(n))},
                     "material": "cloud"}],
        "options": {"cull": "none"},
    }


def line_field(n, width_px=1, width=1920, height=1080):
    """n seeded random segments of every slope, 0.05 to 1.5 units long, in a 12 x 7 x 4 box, each
    its own colour, `width_px` pixels wide, unlit: the lines-and-points bench's lines."""
    rng = random.Random(12)
    pos, col, lines = [], [], []
    for i in range(n):
        x, y, z = rng.uniform(-6, 6), rng.uniform(-3.5, 3.5), rng.uniform(-2, 2)
        t, u, l = rng.uniform(0, 2 * math.pi), rng.uniform(-1, 1), rng.uniform(0.05, 1.5)
        q = math.sqrt(1 - u * u)
        pos += [[round(x, 4), round(y, 4), round(z, 4)],
                [round(x + l * q * math.cos(t), 4), round(y + l * u, 4), round(z + l * q * math.sin(t), 4)]]
        c = [round(rng.random(), 3) for _ in range(3)]
        col += [c, c]
        lines.append([2 * i, 2 * i + 1])
    return {
        "viewport": {"width": width, "height": height, "background": [0.02, 0.02, 0.03]},
        "camera": camera([0, 0, 11.11], [0, 0, 0]),
        "lights": [],
        "materials": [{"name": "ink", "ka": 1, "kd": 0, "ks": 0, "od": [1, 1, 1], "line_width": width_px}],
        "objects": [{"name": "lines", "mesh": {"positions": pos, "colours": col, "lines": lines},
                     "material": "ink"}],
        "options": {"cull": "none"},
    }


def textured():
    rnd = random.Random(1)
    objects = [{"name": "ground", "mesh": ground(-150, 150, -300, 20, 64, 0.25), "material": "ground"}]
    for k in range(20):
        s = rnd.uniform(0.7, 1.6)
        x, z = rnd.uniform(-8, 8), rnd.uniform(-14, 2)
        objects.append({"name": f"cube{k}", "mesh": {"generator": "cube", "subdivisions": 1},
                        "material": "ground",
                        "transforms": [{"scale": s}, {"rotate_y": round(rnd.uniform(0, 90), 2)},
                                       {"translate": [round(x, 3), round(s, 3), round(z, 3)]}]})
    return {
        "viewport": {"width": 1920, "height": 1080, "background": [0.55, 0.65, 0.8]},
        "camera": camera([0, 4, 10], [0, 0, -6]),
        "lights": [{"type": "ambient", "colour": [0.2, 0.2, 0.2]},
                   {"type": "point", "position": [4, 12, 6], "colour": [0.9, 0.9, 0.85],
                    "attenuation": [1, 0.004, 0.00002]}],
        # bench-scenes.md asks for a 64-texel checker modulated by noise; tessera's procedural
        # checker is 8x8 squares (128 texels at 1024) without noise: same size, same filtering work.
        "textures": [{"name": "checker", "procedural": "checker", "size": 1024, "filter": "trilinear",
                      "wrap": "repeat", "mode": "blend"}],
        "materials": [{"name": "ground", "od": [1, 1, 1], "texture": "checker"}],
        "objects": objects,
        "options": {"cull": "back"},
    }


def transparent():
    rnd = random.Random(2)
    mats = [{"name": "grey", "od": [0.5, 0.5, 0.5]}]
    objects = [{"name": "ground", "mesh": {"generator": "plane", "nx": 1, "ny": 1}, "material": "grey",
                "transforms": [{"rotate_x": -90}, {"scale": [12, 1, 12]}, {"translate": [0, -4.8, 0]}]}]
    for r in range(9):
        for c in range(16):
            name = f"sphere_{r}_{c}"
            mats.append({"name": name, "ks": 0.8, "n": 40,
                         "od": [round(0.3 + 0.7 * c / 15, 4), round(0.3 + 0.6 * r / 8, 4), round(0.9 - 0.6 * c / 15, 4)]})
            objects.append({"name": name, "mesh": {"generator": "sphere", "radius": 0.62, "stacks": 8, "slices": 16},
                            "material": name,
                            "transforms": [{"translate": [c - 7.5, r - 4, 0.3 if (r + c) % 2 else -0.3]}]})
    panes = []
    for k in range(10):
        w = rnd.uniform(4, 9)
        colour = [round(rnd.uniform(0.2, 1), 3) for _ in range(3)]
        mats.append({"name": f"pane{k}", "od": colour, "alpha": 0.5})
        panes.append({"name": f"pane{k}", "mesh": {"generator": "plane", "nx": 1, "ny": 1}, "material": f"pane{k}",
                      "transforms": [{"scale": [w / 2, w / 2 * rnd.uniform(0.5, 1), 1]},
                                     {"rotate_z": round(rnd.uniform(0, 90), 2)},
                                     {"translate": [round(rnd.uniform(-6, 6), 3), round(rnd.uniform(-3, 3), 3),
                                                    round(rnd.uniform(1, 5), 3)]}]})
    for k in range(10):
        radius = rnd.uniform(0.75, 2)
        colour = [round(rnd.uniform(0.2, 1), 3) for _ in range(3)]
        mats.append({"name": f"glass{k}", "od": colour, "ks": 0.5, "n": 30, "alpha": 0.5})
        panes.append({"name": f"glass{k}", "mesh": {"generator": "sphere", "radius": round(radius, 3), "stacks": 16},
                      "material": f"glass{k}",
                      "transforms": [{"translate": [round(rnd.uniform(-6, 6), 3), round(rnd.uniform(-3, 3), 3),
                                                    round(rnd.uniform(0.5, 4), 3)]}]})
    rnd.shuffle(panes)  # "given in no particular order"
    return {
        "viewport": {"width": 1920, "height": 1080, "background": [0.05, 0.05, 0.08]},
        "camera": camera([0, 0, 11.11], [0, 0, 0]),
        "lights": [{"type": "ambient", "colour": [0.15, 0.15, 0.18]},
                   {"type": "point", "position": [-3, 4, 6], "ambient": [0.1, 0.1, 0.1], "colour": [1.0, 0.95, 0.9],
                    "specular": [1, 1, 1], "attenuation": [1, 0.02, 0.002]}],
        "materials": mats,
        "objects": objects + panes,
        # Transparent surfaces are seen from both sides: no culling.
        "options": {"cull": "none"},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stacks", type=int, help="write one sphere grid of S stacks to -o")
    ap.add_argument("--antialias", action="store_true", help="with --stacks: abuffer8")
    ap.add_argument("--width", type=int, default=1920)
    ap.add_argument("--height", type=int, default=1080)
    ap.add_argument("--points", type=int, help="write a point cloud of N points to -o")
    ap.add_argument("--lines", type=int, help="write N random segments to -o")
    ap.add_argument("--size", type=float, default=None, help="with --points / --lines: pixels")
    ap.add_argument("-o", "--output", help="with --stacks, --points or --lines: the scene file")
    a = ap.parse_args()
    if a.points is not None or a.lines is not None:
        if not a.output:
            ap.error("--points and --lines need -o")
        scene = (point_cloud(a.points, a.size or 2, a.width, a.height) if a.points is not None
                 else line_field(a.lines, a.size or 1, a.width, a.height))
        with open(a.output, "w") as f:
            json.dump(scene, f, separators=(",", ":"))
        return
    if a.stacks is not None:
        if not a.output:
            ap.error("--stacks needs -o")
        with open(a.output, "w") as f:
            json.dump(spheres(a.stacks, a.antialias, a.width, a.height), f, indent=1)
        return
    # S = 5, 14, 42: totals near 10k, 100k and 1M triangles (bench-scenes.md).
    for label, stacks in [("10k", 5), ("100k", 14), ("1m", 42)]:
        for suffix, aa in [("", False), ("_aa", True)]:
            with open(os.path.join(HERE, f"spheres_{label}{suffix}.json"), "w") as f:
                json.dump(spheres(stacks, aa), f, indent=1)
    for name, scene in [("textured", textured()), ("transparent", transparent())]:
        with open(os.path.join(HERE, name + ".json"), "w") as f:
            json.dump(scene, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
