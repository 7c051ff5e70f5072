#!/usr/bin/env python3
"""Writes the shipped SIL scenes (config/scenes/*.yaml) from a few furniture builders.

The YAML files are what the simulator reads (and what a person edits for a one-off
scene); this script is how the shipped ones were made, so that a chair is the same
chair in every room. Run it from anywhere: `python3 config/scenes/make_scenes.py`.
Deterministic: the rubble uses a fixed seed.

Object frame O: origin on the floor at the object's centre, x forward (the side a
person would face / sit from), z up. Part poses are in O.
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def f(x):
    s = f"{x:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return "[" + ", ".join(f(x) for x in v) + "]"


def box(p, size, rpy=(0, 0, 0)):
    return {"shape": "box", "position_m": p, "size_m": size, "rpy_deg": rpy}


def cyl(p, r, length, rpy=(0, 0, 0)):
    return {"shape": "cylinder", "position_m": p, "radius_m": r, "length_m": length, "rpy_deg": rpy}


def sph(p, r):
    return {"shape": "sphere", "position_m": p, "radius_m": r}


def cap(p, r, length, rpy=(0, 0, 0)):
    return {"shape": "capsule", "position_m": p, "radius_m": r, "length_m": length, "rpy_deg": rpy}


def part_yaml(pt):
    keys = ["shape", "position_m", "rpy_deg", "size_m", "radius_m", "length_m"]
    out = []
    for k in keys:
        if k not in pt:
            continue
        v = pt[k]
        if k == "rpy_deg" and all(abs(a) < 1e-9 for a in v):
            continue
        out.append(f"{k}: {v if isinstance(v, str) else (vec(v) if isinstance(v, (list, tuple)) else f(v))}")
    return "{" + ", ".join(out) + "}"


# ---------------------------------------------------------------- furniture builders
def person(height=1.75, arms_down=True):
    """Standing person facing +x: legs, hips, torso, shoulders, arms, neck, head."""
    s = height / 1.75
    leg_len = 0.78 * s
    parts = [
        cap((0, 0.1 * s, 0.07 * s + leg_len / 2), 0.07 * s, leg_len),  # legs
        cap((0, -0.1 * s, 0.07 * s + leg_len / 2), 0.07 * s, leg_len),
        box((0, 0, 0.93 * s), (0.22 * s, 0.36 * s, 0.16 * s)),          # hips
        cap((0, 0, 1.22 * s), 0.16 * s, 0.3 * s),                      # torso
        cap((0, 0, 1.43 * s), 0.07 * s, 0.3 * s, (90, 0, 0)),          # shoulders
        cyl((0, 0, 1.56 * s), 0.05 * s, 0.1 * s),                      # neck
        sph((0.01 * s, 0, 1.66 * s), 0.11 * s),                        # head
        sph((0.09 * s, 0, 1.64 * s), 0.025 * s),                       # nose
    ]
    if arms_down:
        parts += [cap((0, 0.25 * s, 1.12 * s), 0.05 * s, 0.55 * s, (-6, 0, 0)),
                  cap((0, -0.25 * s, 1.12 * s), 0.05 * s, 0.55 * s, (6, 0, 0))]
    else:  # waving: one arm up
        parts += [cap((0, 0.25 * s, 1.12 * s), 0.05 * s, 0.55 * s, (-6, 0, 0)),
                  cap((0, -0.3 * s, 1.72 * s), 0.05 * s, 0.5 * s, (20, 0, 0))]
    return parts


def chair(seat_h=0.46, w=0.44):
    """Chair facing +x: four legs, seat, two back posts and a back rest."""
    leg = 0.035
    parts = []
    for x in (-1, 1):
        for y in (-1, 1):
            parts.append(box((x * (w / 2 - leg), y * (w / 2 - leg), seat_h / 2), (leg, leg, seat_h)))
    parts.append(box((0, 0, seat_h + 0.02), (w, w, 0.04)))
    for y in (-1, 1):
        parts.append(box((-(w / 2 - leg), y * (w / 2 - leg), seat_h + 0.25), (leg, leg, 0.46)))
    parts.append(box((-(w / 2 - leg), 0, seat_h + 0.38), (0.03, w, 0.2)))
    return parts


def table(l=1.6, w=0.9, h=0.75, top=0.04):
    parts = [box((0, 0, h - top / 2), (l, w, top))]
    for x in (-1, 1):
        for y in (-1, 1):
            parts.append(box((x * (l / 2 - 0.06), y * (w / 2 - 0.06), (h - top) / 2), (0.06, 0.06, h - top)))
    return parts


def couch(l=2.0, d=0.9):
    """Couch facing +x: base, seat cushions, back rest, two arm rests."""
    parts = [box((0, 0, 0.2), (d, l, 0.3)),
             box((0.05, l / 4 - 0.05, 0.41), (d - 0.2, l / 2 - 0.25, 0.12)),
             box((0.05, -(l / 4 - 0.05), 0.41), (d - 0.2, l / 2 - 0.25, 0.12)),
             box((-(d / 2 - 0.1), 0, 0.6), (0.2, l, 0.8)),
             box((0, l / 2 - 0.1, 0.45), (d, 0.2, 0.5)),
             box((0, -(l / 2 - 0.1), 0.45), (d, 0.2, 0.5))]
    for y in (-1, 1):
        parts.append(cyl((0.3, y * (l / 2 - 0.1), 0.025), 0.03, 0.05))
    return parts


def refrigerator(w=0.75, d=0.7, h=1.85):
    """Fridge with its door toward +x: body, freezer door line, two handles."""
    return [box((0, 0, h / 2 + 0.02), (d, w, h - 0.04)),
            box((d / 2 + 0.01, 0, 1.3), (0.02, w - 0.02, 0.01)),  # door gap line
            cyl((d / 2 + 0.04, w / 2 - 0.08, 1.55), 0.015, 0.35),
            cyl((d / 2 + 0.04, w / 2 - 0.08, 0.95), 0.015, 0.5),
            box((0, 0, 0.01), (d - 0.05, w - 0.05, 0.02))]


def sink(w=0.6, d=0.45, rim_h=0.92):
    """A basin set into a counter top (the top is at rim_h) and a faucet behind it."""
    wall = 0.025
    depth = 0.2
    z0 = rim_h - depth
    return [box((0, 0, z0 + wall / 2), (d, w, wall)),
            box((d / 2 - wall / 2, 0, z0 + depth / 2), (wall, w, depth)),
            box((-(d / 2 - wall / 2), 0, z0 + depth / 2), (wall, w, depth)),
            box((0, w / 2 - wall / 2, z0 + depth / 2), (d, wall, depth)),
            box((0, -(w / 2 - wall / 2), z0 + depth / 2), (d, wall, depth)),
            cyl((-(d / 2 + 0.05), 0, rim_h + 0.15), 0.02, 0.3),
            cap((-(d / 2 + 0.05) + 0.09, 0, rim_h + 0.3), 0.018, 0.18, (0, 90, 0)),
            cyl((-(d / 2 + 0.05), 0.12, rim_h + 0.04), 0.025, 0.08)]


def counter(l, d=0.6, h=0.9, hole=None):
    """Kitchen base units along y (front toward +x) with a top; `hole` = (y0, y1) leaves a gap for a sink."""
    parts = []
    if hole is None:
        parts.append(box((0, 0, h + 0.02), (d, l, 0.04)))
    else:
        y0, y1 = hole
        if y0 > -l / 2:
            parts.append(box((0, (-l / 2 + y0) / 2, h + 0.02), (d, y0 + l / 2, 0.04)))
        if y1 < l / 2:
            parts.append(box((0, (y1 + l / 2) / 2, h + 0.02), (d, l / 2 - y1, 0.04)))
    n = max(1, int(round(l / 0.6)))
    for i in range(n):
        yc = -l / 2 + (i + 0.5) * l / n
        parts.append(box((-0.02, yc, 0.1 + (h - 0.1) / 2), (d - 0.04, l / n - 0.01, h - 0.1)))
        parts.append(box((d / 2 - 0.03, yc, h - 0.15), (0.02, 0.12, 0.02)))  # handle
    parts.append(box((-0.05, 0, 0.05), (d - 0.15, l, 0.1)))  # plinth
    return parts


def wall_cabinets(l, z=1.5, d=0.35, h=0.7):
    return [box((0, 0, z + h / 2), (d, l, h))] + [
        box((d / 2 + 0.01, -l / 2 + (i + 0.5) * l / max(1, int(l / 0.6)), z + 0.1), (0.02, 0.1, 0.02))
        for i in range(max(1, int(l / 0.6)))]


def oven(w=0.6, h=0.9):
    return [box((0, 0, h / 2), (0.6, w, h)), box((0.31, 0, 0.5), (0.02, w - 0.1, 0.4)),
            cyl((0.33, 0, 0.75), 0.012, w - 0.15, (90, 0, 0))]


def microwave():
    return [box((0, 0, 0.15), (0.35, 0.5, 0.3)), box((0.18, -0.05, 0.15), (0.01, 0.3, 0.2))]


def potted_plant(h=0.9):
    return [cyl((0, 0, 0.15), 0.15, 0.3), cyl((0, 0, 0.3 + (h - 0.6) / 2), 0.02, h - 0.6),
            sph((0, 0, h - 0.2), 0.28), sph((0.12, 0.1, h - 0.35), 0.18)]


def tv_stand():
    return [box((0, 0, 0.25), (0.4, 1.4, 0.5))]


def tv():
    return [box((0, 0, 0.85), (0.06, 1.2, 0.7)), box((0, 0, 0.52), (0.05, 0.08, 0.06)),
            box((0, 0, 0.505), (0.2, 0.35, 0.01))]


def workbench(l=1.8, d=0.7, h=0.9):
    parts = [box((0, 0, h - 0.03), (d, l, 0.06)), box((0, 0, 0.2), (d - 0.1, l - 0.1, 0.03))]
    for x in (-1, 1):
        for y in (-1, 1):
            parts.append(box((x * (d / 2 - 0.05), y * (l / 2 - 0.05), (h - 0.06) / 2), (0.06, 0.06, h - 0.06)))
    # a vice and a toolbox on top
    parts += [box((0.2, l / 2 - 0.3, h + 0.08), (0.15, 0.2, 0.1)),
              box((0, -0.3, h + 0.12), (0.3, 0.5, 0.18)), cyl((0, -0.3, h + 0.26), 0.015, 0.3, (90, 0, 0))]
    return parts


def gas_cylinders(n=3):
    parts = []
    for i in range(n):
        y = (i - (n - 1) / 2) * 0.3
        parts += [cyl((0, y, 0.65), 0.12, 1.3), sph((0, y, 1.3), 0.12), cyl((0, y, 1.45), 0.03, 0.12)]
    return parts


def drill_press():
    return [box((0, 0, 0.03), (0.5, 0.4, 0.06)), cyl((-0.15, 0, 0.85), 0.05, 1.6),
            box((0.0, 0, 1.55), (0.5, 0.25, 0.3)), box((0.05, 0, 0.8), (0.3, 0.3, 0.04)),
            cyl((0.15, 0, 1.3), 0.02, 0.2)]


def shelf(l=2.0, d=0.5, h=2.0, levels=4, rng=None, boxes=True):
    """Open steel shelving along y with cartons on the levels."""
    parts = []
    for x in (-1, 1):
        for y in (-1, 1):
            parts.append(box((x * (d / 2 - 0.02), y * (l / 2 - 0.02), h / 2), (0.04, 0.04, h)))
    for k in range(levels):
        z = 0.1 + k * (h - 0.15) / (levels - 1)
        parts.append(box((0, 0, z), (d, l, 0.03)))
        if boxes and rng is not None and k < levels - 1:
            y = -l / 2 + 0.1
            while y < l / 2 - 0.4:
                w = rng.uniform(0.25, 0.5)
                bh = rng.uniform(0.2, 0.4)
                parts.append(box((rng.uniform(-0.05, 0.05), y + w / 2, z + 0.015 + bh / 2), (d - 0.12, w, bh)))
                y += w + rng.uniform(0.05, 0.25)
    return parts


def bed(l=2.0, w=1.4):
    return [box((0, 0, 0.2), (l, w, 0.4)), box((0, 0, 0.5), (l - 0.05, w - 0.05, 0.2)),
            box((-l / 2 - 0.03, 0, 0.55), (0.06, w, 1.1)), box((-l / 2 + 0.3, 0, 0.65), (0.35, w - 0.4, 0.12))]


def toilet():
    return [box((-0.25, 0, 0.6), (0.2, 0.45, 0.45)), cyl((0.0, 0, 0.2), 0.14, 0.4),
            cyl((0.05, 0, 0.41), 0.2, 0.04)]


def bathroom_sink():
    """Pedestal wash basin: column, basin shell, faucet."""
    return [cyl((0, 0, 0.38), 0.08, 0.76)] + [
        {**pt, "position_m": (pt["position_m"][0], pt["position_m"][1], pt["position_m"][2])}
        for pt in sink(w=0.55, d=0.42, rim_h=0.85)]


def beam(length, section=0.2):
    return [box((0, 0, 0), (length, section, section * 1.5))]


def z_half_extent(size, rpy):
    """Half height of a box of edge lengths `size` turned by R = Rz(yaw)·Ry(pitch)·Rx(roll)."""
    r, p = math.radians(rpy[0]), math.radians(rpy[1])
    # Third row of Rz·Ry·Rx: (-sin p, cos p sin r, cos p cos r); yaw does not change heights.
    row = (-math.sin(p), math.cos(p) * math.sin(r), math.cos(p) * math.cos(r))
    return sum(abs(a) * s / 2 for a, s in zip(row, size))


def rubble(rng, n, spread):
    """Broken blocks lying on the floor, each resting on its lowest point (slightly sunk)."""
    parts = []
    for _ in range(n):
        s = (rng.uniform(0.1, 0.45), rng.uniform(0.1, 0.4), rng.uniform(0.06, 0.25))
        rpy = (rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(0, 180))
        parts.append(box((rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                          z_half_extent(s, rpy) - 0.02), s, rpy))
    return parts


def door_wall(axis, at, lo, hi, height, doors, t=0.12):
    """A partition wall along `axis` ('x' or 'y') at coordinate `at`, from lo to hi, with
    door openings (centre, width) and a lintel above each door (2.05 m)."""
    parts = []
    cuts = sorted(doors)
    edges = [lo]
    for c, w in cuts:
        edges += [c - w / 2, c + w / 2]
    edges.append(hi)
    for i in range(0, len(edges), 2):
        a, b = edges[i], edges[i + 1]
        if b - a > 1e-3:
            m = (a + b) / 2
            p = (m, at, height / 2) if axis == "x" else (at, m, height / 2)
            s = (b - a, t, height) if axis == "x" else (t, b - a, height)
            parts.append(box(p, s))
    for c, w in cuts:
        lh = height - 2.05
        if lh > 0.01:
            p = (c, at, 2.05 + lh / 2) if axis == "x" else (at, c, 2.05 + lh / 2)
            s = (w, t, lh) if axis == "x" else (t, w, lh)
            parts.append(box(p, s))
    return parts


# ---------------------------------------------------------------- scene assembly
class Scene:
    def __init__(self, name, description, size, start, start_yaw):
        self.name, self.description, self.size = name, description, size
        self.start, self.start_yaw = start, start_yaw
        self.objects, self.targets = [], []
        self.next_id = 1

    def add(self, name, cls, pos, yaw, parts, rpy=None):
        iid = 0
        if cls != "background":
            iid = self.next_id
            self.next_id += 1
        self.objects.append((name, cls, iid, pos, rpy if rpy is not None else (0, 0, yaw), parts))
        return iid

    def target(self, iid, position, margin):
        cls = next(o[1] for o in self.objects if o[2] == iid)
        self.targets.append((cls, iid, position, margin))

    def write(self, filename=None):
        lines = [f"# SIL scene '{self.name}' (written by make_scenes.py; see sim_hil/README.md).",
                 f"# {self.description}",
                 f"name: {self.name}",
                 f"description: \"{self.description}\"",
                 f"room: {{size_m: {vec(self.size)}, wall_thickness_m: 0.1, ceiling: true}}",
                 f"start: {{position_m: {vec(self.start)}, yaw_deg: {f(self.start_yaw)}}}",
                 "objects:"]
        for name, cls, iid, pos, rpy, parts in self.objects:
            lines.append(f"  - name: {name}")
            lines.append(f"    class: {cls}" if " " not in cls else f"    class: \"{cls}\"")
            lines.append(f"    instance_id: {iid}")
            lines.append(f"    position_m: {vec(pos)}")
            if any(abs(a) > 1e-9 for a in rpy):
                lines.append(f"    rpy_deg: {vec(rpy)}")
            lines.append("    parts:")
            for pt in parts:
                lines.append(f"      - {part_yaml(pt)}")
        lines.append("# Privileged ground truth: the harness's metrics read it, the onboard side never does.")
        lines.append("targets:")
        for cls, iid, p, margin in self.targets:
            c = cls if " " not in cls else f"\"{cls}\""
            lines.append(f"  - {{class: {c}, instance_id: {iid}, position_m: {vec(p)}, roi_margin_m: {f(margin)}}}")
        with open(os.path.join(HERE, (filename or self.name) + ".yaml"), "w") as out:
            out.write("\n".join(lines) + "\n")


def collapsed_room():
    rng = random.Random(7)
    s = Scene("collapsed_room",
              "Paper 4.1: 10 x 10 x 2.5 m collapsed room, furniture, industrial tools, fallen beams and rubble; "
              "a standing person among the obstacles, out of view from the start pose.",
              (10, 10, 2.5), (1.5, 1.5, 1.2), 225)
    p = s.add("person_1", "person", (7.3, 7.4, 0), 200, person())
    # obstacles around the person
    s.add("fallen_beam_1", "background", (6.2, 6.6, 0.7), 0, beam(3.2), rpy=(0, 18, 60))
    s.add("fallen_beam_2", "background", (8.3, 6.0, 0.35), 0, beam(2.6, 0.18), rpy=(8, -6, 100))
    s.add("fallen_beam_3", "background", (4.5, 8.4, 0.95), 0, beam(3.6, 0.22), rpy=(0, 22, -15))
    s.add("rubble_1", "background", (6.4, 8.2, 0), 0, rubble(rng, 14, 0.8))
    s.add("rubble_2", "background", (8.6, 8.6, 0), 0, rubble(rng, 10, 0.6))
    s.add("rubble_3", "background", (3.2, 4.2, 0), 0, rubble(rng, 12, 0.9))
    s.add("rubble_4", "background", (7.0, 3.0, 0), 0, rubble(rng, 8, 0.6))
    s.add("workbench_1", "background", (9.35, 4.5, 0), 180, workbench())
    s.add("gas_cylinders_1", "background", (9.5, 8.8, 0), 90, gas_cylinders(3))
    s.add("drill_press_1", "background", (5.6, 9.55, 0), -90, drill_press())
    s.add("shelf_1", "background", (0.3, 6.0, 0), 0, shelf(2.4, 0.5, 2.0, 4, rng))
    s.add("shelf_2", "background", (5.2, 5.0, 0.07), 90, shelf(1.8, 0.5, 1.9, 4, rng), rpy=(0, 12, 90))  # tipped over
    s.add("couch_1", "couch", (2.0, 8.6, 0), -60, couch())
    s.add("table_1", "dining table", (3.5, 6.6, 0.06), 25, table(1.4, 0.8), rpy=(9, 0, 25))
    s.add("chair_1", "chair", (2.6, 5.4, 0), 150, chair())
    s.add("chair_2", "chair", (4.3, 2.5, 0.22), 0, chair(), rpy=(85, 0, 40))  # lying on its side
    s.add("chair_3", "chair", (8.0, 2.0, 0), 200, chair())
    s.add("bed_1", "bed", (8.4, 0.9, 0), 180, bed())
    s.add("tv_1", "tv", (1.6, 0.35, 0), 90, tv_stand() + tv())
    s.add("potted_plant_1", "potted plant", (0.5, 9.4, 0), 0, potted_plant())
    s.target(p, (7.3, 7.4, 0.9), 0.8)
    s.write()


def kitchen_dining(s):
    # Kitchen along the north wall (y = 10), x in [0.3, 6].
    s.add("counter_north_1", "background", (1.8, 9.7, 0), -90, counter(3.0, hole=(0.2, 0.8)))
    sk = s.add("sink_1", "sink", (2.3, 9.7, 0), -90, sink())
    s.add("oven_1", "oven", (3.6, 9.7, 0), -90, oven())
    s.add("counter_north_2", "background", (4.65, 9.7, 0), -90, counter(1.5))
    s.add("wall_cabinets_north", "background", (3.0, 9.825, 0), -90, wall_cabinets(4.6))
    s.add("microwave_1", "microwave", (1.2, 9.75, 0.94), -90, microwave())
    fr = s.add("refrigerator_1", "refrigerator", (6.0, 9.6, 0), -90, refrigerator())
    s.add("counter_west", "background", (0.3, 7.0, 0), 0, counter(3.4))
    s.add("kitchen_island", "background", (3.4, 7.2, 0), 0, counter(2.0, d=0.9) + [box((0, 0, 0.96), (1.0, 2.1, 0.04))])
    for i, y in enumerate((6.8, 7.6)):
        s.add(f"stool_{i + 1}", "chair", (4.2, y, 0), 180, chair(0.65, 0.36))
    # Dining table with six chairs in the middle.
    s.add("dining_table_1", "dining table", (8.5, 5.0, 0), 0, table(2.0, 1.0))
    n = 0
    for dx in (-0.55, 0.0, 0.55):
        for side in (-1, 1):
            n += 1
            s.add(f"chair_{n}", "chair", (8.5 + dx * 1.1, 5.0 + side * 0.75, 0), -90 * side, chair())
    s.add("potted_plant_1", "potted plant", (10.8, 9.4, 0), 0, potted_plant(1.2))
    # Living area in the east: couch facing a tv, a low table.
    s.add("couch_1", "couch", (14.6, 3.6, 0), 180, couch(2.2))
    s.add("couch_2", "couch", (12.6, 1.2, 0), 90, couch(1.8))
    s.add("tv_1", "tv", (10.7, 3.6, 0), 0, tv_stand() + tv())
    s.add("coffee_table", "background", (12.9, 3.6, 0), 0, table(1.0, 0.6, 0.45))
    s.add("shelf_1", "background", (15.7, 7.0, 0), 180, shelf(1.6, 0.4, 2.2, 5, random.Random(3)))
    pe = s.add("person_1", "person", (15.35, 9.35, 0), -135, person(1.8))
    return sk, fr, pe


def kitchen_scenes():
    desc = ("Paper 4.1: 16 x 10 x 3.5 m kitchen and dining room: kitchen units, refrigerator, sink, "
            "dining table and chairs, couch; a standing person in the north-east corner.")
    s = Scene("kitchen_dining", desc, (16, 10, 3.5), (2.0, 2.0, 1.3), 200)
    sk, fr, pe = kitchen_dining(s)
    s.target(pe, (15.35, 9.35, 0.95), 0.8)
    s.write()
    m = Scene("kitchen_dining_multi",
              "Paper 4.1: the kitchen and dining room with two targets: the refrigerator, then the sink.",
              (16, 10, 3.5), (12.0, 6.5, 1.3), -30)
    sk, fr, pe = kitchen_dining(m)
    m.target(fr, (6.0, 9.6, 0.95), 0.8)
    m.target(sk, (2.3, 9.7, 0.8), 0.8)
    m.write()


def warehouse_aisles():
    """Harder: a larger hall, rows of shelving that occlude each other, three people (only
    one is the target) and a mannequin-sized teddy bear as a decoy of a similar shape."""
    rng = random.Random(11)
    s = Scene("warehouse_aisles",
              "Own, harder: 24 x 16 x 4 m warehouse, six rows of loaded shelving; three people (target: the one "
              "behind the fifth row), a large teddy bear decoy, pallets and a forklift-like block.",
              (24, 16, 4), (1.5, 1.5, 1.5), 0)
    for r in range(6):
        x = 4.0 + r * 3.0
        for k, y0 in enumerate((2.5, 9.2)):
            s.add(f"shelf_{r + 1}_{k + 1}", "background", (x, y0 + 2.4, 0), 0, shelf(4.8, 0.9, 3.0, 5, rng))
    tgt = s.add("person_1", "person", (17.5, 13.0, 0), 180, person(1.7))
    s.add("person_2", "person", (2.5, 12.0, 0), -45, person(1.8, arms_down=False))
    s.add("person_3", "person", (21.0, 3.0, 0), 90, person(1.65))
    s.add("teddy_bear_1", "teddy bear", (11.6, 8.0, 0), 0,
          [sph((0, 0, 0.35), 0.3), sph((0, 0, 0.85), 0.22), sph((0, 0.15, 1.03), 0.07), sph((0, -0.15, 1.03), 0.07),
           cap((0.15, 0.28, 0.5), 0.08, 0.3, (0, 40, 0)), cap((0.15, -0.28, 0.5), 0.08, 0.3, (0, 40, 0))])
    for i in range(5):
        s.add(f"pallet_{i + 1}", "background", (22.5, 6.0 + i * 1.4, 0), 0,
              [box((0, 0, 0.07), (1.2, 1.0, 0.14))] + ([box((0, 0, 0.5), (1.0, 0.9, 0.7))] if i % 2 == 0 else []))
    s.add("forklift_1", "background", (8.5, 8.2, 0), 90,
          [box((0, 0, 0.6), (1.4, 2.2, 1.0)), box((0.8, 0, 1.3), (0.08, 0.9, 2.4)),
           box((1.2, 0, 0.1), (0.8, 0.9, 0.05))] +
          [cyl((sx * 0.55, sy * 0.75, 0.3), 0.3, 0.25, (90, 0, 0)) for sx in (-1, 1) for sy in (-1, 1)])
    s.target(tgt, (17.5, 13.0, 0.85), 1.0)
    s.write()


def apartment_rooms():
    """Harder: an apartment of four rooms joined by doors; two sinks (kitchenette and
    bathroom, the target is the bathroom's) with a toilet beside it as a decoy, and a
    person lying on a bed behind a door."""
    s = Scene("apartment_rooms",
              "Own, harder: 14 x 12 x 2.7 m apartment, four rooms behind doorways; targets: the bathroom sink "
              "(a second sink in the kitchenette, a toilet beside it), then the person in the bedroom.",
              (14, 12, 2.7), (2.0, 2.0, 1.2), 90)
    s.add("wall_inner_ns", "background", (0, 0, 0), 0, door_wall("y", 7.0, 0.0, 12.0, 2.7, [(3.0, 1.0), (9.0, 1.0)]))
    s.add("wall_inner_ew_w", "background", (0, 0, 0), 0, door_wall("x", 6.0, 0.0, 7.0, 2.7, [(5.0, 1.0)]))
    s.add("wall_inner_ew_e", "background", (0, 0, 0), 0, door_wall("x", 7.5, 7.0, 14.0, 2.7, [(9.5, 0.9)]))
    # South-west: living room with kitchenette.
    s.add("counter_kitchenette", "background", (0.3, 3.5, 0), 0, counter(2.4, hole=(-0.3, 0.3)))
    s.add("sink_1", "sink", (0.3, 3.5, 0), 0, sink())
    s.add("refrigerator_1", "refrigerator", (0.45, 1.0, 0), 0, refrigerator())
    s.add("couch_1", "couch", (4.5, 5.2, 0), -90, couch())
    s.add("dining_table_1", "dining table", (4.2, 2.2, 0), 90, table(1.2, 0.8))
    for i, (x, y, yaw) in enumerate(((3.5, 1.8, 0), (3.5, 2.6, 0), (4.9, 1.8, 180), (4.9, 2.6, 180))):
        s.add(f"chair_{i + 1}", "chair", (x, y, 0), yaw, chair())
    # North-west: bedroom with the person lying on the bed.
    s.add("bed_1", "bed", (2.0, 10.3, 0), 0, bed())
    s.add("wardrobe", "background", (5.0, 11.65, 0), 0, [box((0, 0, 1.0), (1.8, 0.6, 2.0))])
    pe = s.add("person_1", "person", (2.85, 10.3, 0.78), 0, person(1.7), rpy=(0, -90, 0))
    # South-east: bathroom, target sink beside the toilet, a bathtub.
    bs = s.add("sink_2", "sink", (13.7, 4.0, 0), 180, bathroom_sink())
    s.add("toilet_1", "toilet", (13.6, 5.2, 0), 180, toilet())
    s.add("bathtub", "background", (10.0, 0.5, 0), 0, [box((0, 0, 0.3), (1.8, 0.8, 0.6))])
    # North-east: office, chairs and shelves that hide the back of the room.
    s.add("desk", "dining table", (10.5, 11.4, 0), 0, table(1.6, 0.8))
    s.add("office_chair", "chair", (10.5, 10.6, 0), 90, chair())
    s.add("shelf_1", "background", (8.2, 9.5, 0), 0, shelf(2.5, 0.4, 2.2, 5, random.Random(5)))
    s.add("potted_plant_1", "potted plant", (13.4, 8.0, 0), 0, potted_plant(1.3))
    s.target(bs, (13.7, 4.0, 0.8), 0.7)
    s.target(pe, (2.0, 10.3, 0.8), 0.8)
    s.write()


def corridor_offices():
    """Own (issue 19): a 22 m corridor, 1.5 m wide, with five offices on each side behind
    doors narrower than a metre (0.8 m to the north except the target's, 0.9 m to the
    south); the person lies on the floor of the fourth north office, half behind a desk."""
    s = Scene("corridor_offices",
              "Own: 22 x 8 x 2.7 m office floor, a 22 m long corridor 1.5 m wide with five offices on each side "
              "behind 0.8-0.9 m doors; target: a person lying on the floor of the fourth office to the north.",
              (22, 8, 2.7), (1.0, 4.25, 1.2), 0)
    xs = [2.2 + 4.4 * k for k in range(5)]
    s.add("wall_corridor_south", "background", (0, 0, 0), 0, door_wall("x", 3.5, 0.0, 22.0, 2.7, [(x, 0.9) for x in xs]))
    s.add("wall_corridor_north", "background", (0, 0, 0), 0,
          door_wall("x", 5.0, 0.0, 22.0, 2.7, [(x, 0.9 if k == 3 else 0.8) for k, x in enumerate(xs)]))
    for k in range(1, 5):
        s.add(f"wall_offices_south_{k}", "background", (0, 0, 0), 0, door_wall("y", 4.4 * k, 0.0, 3.5, 2.7, []))
        s.add(f"wall_offices_north_{k}", "background", (0, 0, 0), 0, door_wall("y", 4.4 * k, 5.0, 8.0, 2.7, []))
    rng = random.Random(13)
    for k, x in enumerate(xs):
        # South office: a desk against the south wall, its chair, a shelf on the west wall.
        s.add(f"desk_s{k + 1}", "dining table", (x + 0.6, 0.75, 0), 0, table(1.6, 0.8))
        s.add(f"chair_s{k + 1}", "chair", (x + 0.6, 1.45, 0), -90 + rng.uniform(-30, 30), chair())
        s.add(f"shelf_s{k + 1}", "background", (x - 1.9, 1.6, 0), 0, shelf(2.0, 0.4, 2.0, 4, rng))
        # North office: a desk against the north wall, its chair, a cabinet in the east corner.
        s.add(f"desk_n{k + 1}", "dining table", (x - 0.3, 7.25, 0), 0, table(1.6, 0.8))
        if k != 3:
            s.add(f"chair_n{k + 1}", "chair", (x - 0.3, 6.55, 0), 90 + rng.uniform(-30, 30), chair())
        s.add(f"cabinet_n{k + 1}", "background", (x + 1.75, 7.55, 0), 0, [box((0, 0, 0.65), (0.8, 0.8, 1.3))])
    # The target: lying on the floor beside its desk, the chair knocked over.
    # On its back (pitch -90: the body's up axis along the floor), head toward the east-south-east.
    pe = s.add("person_1", "person", (xs[3] - 0.8, 6.4, 0.16), 0, person(1.75), rpy=(0, -90, 160))
    s.add("chair_n4", "chair", (xs[3] - 1.8, 6.6, 0.22), 0, chair(), rpy=(85, 0, 20))
    s.add("potted_plant_1", "potted plant", (11.0, 3.8, 0), 0, potted_plant(1.1))
    s.add("potted_plant_2", "potted plant", (21.6, 4.7, 0), 0, potted_plant(1.3))
    s.target(pe, (xs[3], 6.1, 0.2), 0.8)
    s.write()


def small_rooms():
    """Own (issue 19): six rooms of 4 x 4.5 m joined by 0.8-0.9 m doors so that the way from
    the start to the refrigerator runs through four of them (the rooms beside the start lead
    nowhere); a sink on the way as another class."""
    s = Scene("small_rooms",
              "Own: 12 x 9 x 2.6 m, six rooms of 4 x 4.5 m joined by 0.8-0.9 m doors; the way to the target "
              "refrigerator in the south-east room runs west, north, east and south through four rooms.",
              (12, 9, 2.6), (2.0, 2.0, 1.2), 0)
    s.add("wall_x4", "background", (0, 0, 0), 0, door_wall("y", 4.0, 0.0, 9.0, 2.6, [(2.25, 0.85), (6.75, 0.9)]))
    s.add("wall_x8", "background", (0, 0, 0), 0, door_wall("y", 8.0, 0.0, 9.0, 2.6, [(6.75, 0.8)]))
    s.add("wall_y45", "background", (0, 0, 0), 0, door_wall("x", 4.5, 0.0, 12.0, 2.6, [(2.0, 0.9), (10.0, 0.85)]))
    rng = random.Random(17)
    # South-west (start): living room.
    s.add("couch_1", "couch", (0.6, 2.6, 0), 0, couch(1.8))
    s.add("tv_1", "tv", (3.6, 2.6, 0), 180, tv_stand() + tv())
    # South-middle: a bedroom reached from the start, a dead end.
    s.add("bed_1", "bed", (6.0, 1.2, 0), 90, bed())
    s.add("wardrobe_1", "background", (7.55, 3.4, 0), 0, [box((0, 0, 1.0), (0.6, 1.6, 2.0))])
    # North-west: a kitchenette with a sink (another class).
    s.add("counter_nw", "background", (0.3, 6.75, 0), 0, counter(2.4, hole=(-0.3, 0.3)))
    s.add("sink_1", "sink", (0.3, 6.75, 0), 0, sink())
    s.add("dining_table_1", "dining table", (2.6, 6.6, 0), 90, table(1.2, 0.8))
    for i, (x, y, yaw) in enumerate(((2.2, 6.0, 90), (3.0, 7.2, -90))):
        s.add(f"chair_{i + 1}", "chair", (x, y, 0), yaw, chair())
    # North-middle: storage.
    s.add("shelf_1", "background", (6.0, 8.7, 0), 90, shelf(3.0, 0.4, 2.2, 5, rng))
    s.add("shelf_2", "background", (5.0, 5.2, 0), 90, shelf(1.6, 0.4, 1.6, 3, rng))
    # North-east: an office.
    s.add("desk_1", "dining table", (10.5, 8.2, 0), 0, table(1.6, 0.8))
    s.add("office_chair", "chair", (10.5, 7.5, 0), 90, chair())
    s.add("potted_plant_1", "potted plant", (11.6, 5.0, 0), 0, potted_plant(1.2))
    # South-east: the target refrigerator in the far corner beside a counter.
    fr = s.add("refrigerator_1", "refrigerator", (11.6, 0.5, 0), 180, refrigerator())
    s.add("counter_se", "background", (11.7, 2.2, 0), 180, counter(1.8))
    s.add("table_se", "dining table", (9.2, 2.0, 0), 0, table(1.0, 0.7))
    s.target(fr, (11.6, 0.5, 0.95), 0.8)
    s.write()


SCENES = {"collapsed_room": collapsed_room, "kitchen": kitchen_scenes, "warehouse_aisles": warehouse_aisles,
          "apartment_rooms": apartment_rooms, "corridor_offices": corridor_offices, "small_rooms": small_rooms}

if __name__ == "__main__":
    # `make_scenes.py [name ...]`: those scenes only (the kitchen and dining files were edited by
    # hand after they were written, see their comments; writing them again drops those edits).
    import sys
    for name in sys.argv[1:] or SCENES:
        SCENES[name]()
