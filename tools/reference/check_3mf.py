#!/usr/bin/env python3
"""Reads rif's fabrication/parts.3mf without rif or lib3mf (the 3MF core spec: a zip with an OPC
part 3D/3dmodel.model holding <object>s with meshes and a <build> of <item>s) and checks it
against the run's result.json:
  - one object per common part, named after it;
  - as many items of each part as one design places it at most (the pieces to make);
  - every item lies on the bed (lowest point at z = 0), inside its plate (its part number names
    the plate; plates lie side by side along x, bed + gap apart), and apart from the others;
  - every mesh is closed: each edge is used once in each direction.
Usage: check_3mf.py [--bed W D] [--spacing S] [--gap G] OUT...
Prints one line per check and "N passed, N failed"; exits 1 on any failure."""

import argparse
import collections
import json
import os
import re
import sys
import xml.etree.ElementTree as ET
import zipfile

CORE = "{http://schemas.microsoft.com/3dmanufacturing/core/2015/02}"

passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
    print(("ok   " if ok else "FAIL ") + what)


def transform(text):
    m = [float(v) for v in text.split()] if text else [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]
    return lambda p: tuple(p[0] * m[c] + p[1] * m[3 + c] + p[2] * m[6 + c] + m[9 + c] for c in range(3))


def check_out(out, args):
    result = json.load(open(os.path.join(out, "result.json")))
    name = os.path.basename(os.path.normpath(out))
    with zipfile.ZipFile(os.path.join(out, "fabrication", "parts.3mf")) as z:
        check("[Content_Types].xml" in z.namelist() and "_rels/.rels" in z.namelist(), f"{name}: an OPC package")
        rels = z.read("_rels/.rels").decode()
        target = re.search(r'Target="/?([^"]+)"', rels).group(1)
        model = ET.fromstring(z.read(target))
    check(model.get("unit") == "millimeter", f"{name}: millimetres")
    objects = {}
    for o in model.iter(CORE + "object"):
        vertices = [(float(v.get("x")), float(v.get("y")), float(v.get("z"))) for v in o.iter(CORE + "vertex")]
        triangles = [(int(t.get("v1")), int(t.get("v2")), int(t.get("v3"))) for t in o.iter(CORE + "triangle")]
        objects[o.get("id")] = (o.get("name"), vertices, triangles)
    parts = [p["id"] for p in result["parts"]]
    check(sorted(n for n, _, _ in objects.values()) == sorted(parts), f"{name}: one object per common part ({len(objects)})")
    closed = []
    for n, vertices, triangles in objects.values():
        edges = collections.Counter()
        for a, b, c in triangles:
            edges.update([(a, b), (b, c), (c, a)])
        if any(count != 1 or edges[(b, a)] != 1 for (a, b), count in edges.items()):
            closed.append(n)
    check(not closed, f"{name}: every mesh is closed" + (f" (open: {', '.join(closed)})" if closed else ""))
    need = collections.Counter()
    for d in result["designs"]:
        for part, count in collections.Counter(p["part"] for p in d["placements"]).items():
            need[part] = max(need[part], count)
    items = []
    for i in model.iter(CORE + "item"):
        n, vertices, _ = objects[i.get("objectid")]
        t = transform(i.get("transform"))
        placed = [t(v) for v in vertices]
        lo = [min(p[a] for p in placed) for a in range(3)]
        hi = [max(p[a] for p in placed) for a in range(3)]
        items.append((n, i.get("partnumber") or "", lo, hi))
    count = collections.Counter(n for n, _, _, _ in items)
    check(all(count[p] == need[p] for p in parts), f"{name}: pieces as the designs need them ({dict(count)})")
    w, d = args.bed
    bad = []
    for n, number, lo, hi in items:
        m = re.search(r"plate (\d+)", number)
        if not m:
            bad.append(f"{n}: no plate in '{number}'")
            continue
        x0 = (int(m.group(1)) - 1) * (w + args.gap)
        if abs(lo[2]) > 1e-3:
            bad.append(f"{number}: lowest point at z = {lo[2]}")
        if lo[0] < x0 + args.spacing - 1e-3 or hi[0] > x0 + w - args.spacing + 1e-3 or lo[1] < args.spacing - 1e-3 or hi[1] > d - args.spacing + 1e-3:
            bad.append(f"{number}: off its plate ({lo[0]:.1f}..{hi[0]:.1f} x {lo[1]:.1f}..{hi[1]:.1f})")
    for a in range(len(items)):
        for b in range(a + 1, len(items)):
            (_, na, la, ha), (_, nb, lb, hb) = items[a], items[b]
            if la[0] < hb[0] - 1e-3 and lb[0] < ha[0] - 1e-3 and la[1] < hb[1] - 1e-3 and lb[1] < ha[1] - 1e-3:
                bad.append(f"{na} and {nb} overlap")
    check(not bad, f"{name}: {len(items)} pieces flat on their plates, apart" + (": " + "; ".join(bad[:5]) if bad else ""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bed", nargs=2, type=float, default=[256, 256])
    parser.add_argument("--spacing", type=float, default=5)
    parser.add_argument("--gap", type=float, default=30)
    parser.add_argument("outs", nargs="+")
    args = parser.parse_args()
    for out in args.outs:
        try:
            check_out(out, args)
        except Exception as e:  # a file that cannot be read is a failure of the check, named
            check(False, f"{out}: {e}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
