#!/usr/bin/env python3
"""Six-piece burrs (the "Chinese cross") as rif .puz voxel files.

Geometry, the classic one: six square sticks of 2 x 2 x 6 cells (voxel resolution: one cell is
half a stick's width, so a stick is 2 x 2 x 6 cells), in three orthogonal pairs crossing at the
centre of a 6 x 6 x 6 grid:

    sticks 1, 2 run along x:  y in [2,4), z in [1,3) (1, lower)  and z in [3,5) (2, upper)
    sticks 3, 4 run along y:  z in [2,4), x in [1,3) (3)         and x in [3,5) (4)
    sticks 5, 6 run along z:  x in [2,4), y in [1,3) (5)         and y in [3,5) (6)

Each stick crosses four others in the central 4 x 4 x 4 region. Of the 16 cells it has there,
4 are its alone and 12 are also claimed by one other stick (8 cells) or by two (4 cells): the
twelve notchable cubes of the burr literature (W. H. Cutler's analysis of the six-piece burr).
A burr is an assignment of every claimed cell to at most one claimant: cutting notches.
A *solid* burr assigns every one of them (all 56 central cells filled, 104 cells in all); a
holey burr leaves some empty, which lets pieces shift and gives levels above one.

Puzzles written (`--puzzle NAME`, or `--all DIR` for every one):

  burr_solid          A solid six-piece burr with an unnotched key: stick 1 keeps all twelve
                      notchable cubes (a plain 2 x 2 x 6 stick). Exactly one key (stick 1, which
                      slides along x), interlocking with that key, level 1: the key slides out,
                      then the other five come apart.
  burr_solid_hooked   The same burr with a hook cell added at each end of the key: (0,1,2)
                      and (5,1,2), just outside the frame, facing the ends of sticks 3 and 4.
                      Adding cells only adds blocking, so the only split that could happen
                      before (the key along +-x) is the only candidate, and the hooks stop it
                      (+x: the hook at x = 0 runs into stick 3's cell (1,1,2); -x: the hook at
                      x = 5 into stick 4's (4,1,2)). No key at all: locked solid, and no move of
                      any group is possible, so it is deadlocked in its first configuration.
  burr_holey          A holey six-piece burr (found by the search below; 8 of the 32 shared
                      cells empty, 96 cells) whose key must move one cell, then other pieces and
                      groups shift, before anything can leave: level 6 (the first five moves are
                      forced, the sixth is the first that can take something out). Exactly one
                      key (stick 1, +x only), interlocking with it.

The notch assignments were found with `--search` (a seeded, deterministic hill climb over
assignments of the shared cells that maximises the level, started from a random solid burr with
stick 1 unnotched, keeping only burrs whose pieces are each one connected lump and that
tools/reference/puz_check.py finds to have exactly one key, to be interlocking with it and to
come apart; `--iterations 0` gives the starting solid burr) and are frozen in the tables below, so
the files never change. They are constructions in the classic burr family, not copies of a catalogued
design.

Usage: make_burr.py [--puzzle NAME] [-o OUT.puz] | --all DIR | --search SEED [--iterations N]
"""

import argparse
import os
import random
import sys
import time

N = 6  # grid edge, also the stick length

# stick: (axis it runs along, {other axis: [lo, hi)})
STICKS = {
    1: (0, {1: (2, 4), 2: (1, 3)}),
    2: (0, {1: (2, 4), 2: (3, 5)}),
    3: (1, {2: (2, 4), 0: (1, 3)}),
    4: (1, {2: (2, 4), 0: (3, 5)}),
    5: (2, {0: (2, 4), 1: (1, 3)}),
    6: (2, {0: (2, 4), 1: (3, 5)}),
}


def stick_cells(name):
    _, ranges = STICKS[name]
    out = []
    for x in range(N):
        for y in range(N):
            for z in range(N):
                c = (x, y, z)
                if all(lo <= c[a] < hi for a, (lo, hi) in ranges.items()):
                    out.append(c)
    return out


def claims():
    """cell -> the sticks (in order) whose uncut shape contains it."""
    out = {}
    for name in STICKS:
        for c in stick_cells(name):
            out.setdefault(c, []).append(name)
    return out


def shared_cells():
    return sorted(c for c, who in claims().items() if len(who) > 1)


def grid_of(owner):
    """cell -> stick for the whole burr, from an assignment of the shared cells (a shared cell
    missing from `owner` is left empty; cells claimed by one stick only are always kept)."""
    grid = {}
    for c, who in claims().items():
        if len(who) == 1:
            grid[c] = who[0]
        elif c in owner:
            assert owner[c] in who, (c, owner[c])
            grid[c] = owner[c]
    return grid


def owner_from_table(table):
    """A frozen table: for each stick, the shared cells it keeps."""
    owner = {}
    for name, cells in table.items():
        for c in cells:
            assert c not in owner, c
            owner[c] = name
    return owner


def puz_text(grid, header):
    lines = [("# " + h).rstrip() for h in header]
    lines.append("%d %d %d" % (N, N, N))
    for z in range(N):
        if z:
            lines.append("")
        for y in range(N):
            lines.append(" ".join(str(grid.get((x, y, z), 0)) for x in range(N)))
    return "\n".join(lines) + "\n"


def connected(cells):
    cells = set(cells)
    start = next(iter(cells))
    seen = {start}
    todo = [start]
    while todo:
        x, y, z = todo.pop()
        for n in ((x + 1, y, z), (x - 1, y, z), (x, y + 1, z), (x, y - 1, z), (x, y, z + 1), (x, y, z - 1)):
            if n in cells and n not in seen:
                seen.add(n)
                todo.append(n)
    return len(seen) == len(cells)


# ------------------------------------------------------------------------------------------------
# The frozen burrs: shared cells kept by each stick.

SOLID = {  # --search 1 --iterations 0 (solid, stick 1 unnotched); 104 cells
    1: [(1, 2, 2), (1, 3, 2), (2, 2, 1), (2, 2, 2), (2, 3, 1), (2, 3, 2), (3, 2, 1), (3, 2, 2),
        (3, 3, 1), (3, 3, 2), (4, 2, 2), (4, 3, 2)],
    2: [(2, 2, 4), (2, 3, 4), (3, 2, 3), (3, 2, 4), (3, 3, 3), (3, 3, 4)],
    3: [(1, 2, 3), (1, 3, 3), (2, 3, 3)],
    4: [(3, 1, 3), (4, 2, 3), (4, 3, 3)],
    5: [(2, 1, 2), (2, 1, 3), (2, 2, 3), (3, 1, 2)],
    6: [(2, 4, 2), (2, 4, 3), (3, 4, 2), (3, 4, 3)],
}

HOLEY = {  # --search 2 --iterations 8000 (best at iteration 6330; 8 of 32 shared cells empty)
    1: [(2, 3, 1), (3, 2, 1), (3, 3, 1), (4, 3, 2)],
    2: [(2, 2, 4), (2, 3, 3), (3, 2, 3), (3, 2, 4), (3, 3, 3)],
    3: [(1, 2, 3), (1, 3, 3), (2, 2, 3)],
    4: [(3, 1, 2), (3, 2, 2), (4, 2, 2), (4, 2, 3), (4, 3, 3)],
    5: [(2, 1, 2), (2, 1, 3), (2, 2, 2)],
    6: [(2, 3, 4), (2, 4, 2), (2, 4, 3), (3, 4, 2)],
}
HOLEY_NOTES = [
    "exactly one key (1, which can only slide +x, by one cell); interlocking with key {1};",
    "level 6: the first five moves are forced (key +x 1; 4 +y 1; 6 +x 1; {2,4,6} +y 1;",
    "{2,4,6} +z 1), and only the sixth can take something out (stick 3, {1,5} or {2,4,6});",
    "breadth-first search in moves, rif and puz_check.py agree. Disassembled",
    "(puz_check.py's plan: 12 moves).",
]

HOOKS = [(0, 1, 2), (5, 1, 2)]


def solid_header():
    return [
        "Solid six-piece burr (\"Chinese cross\") with an unnotched key, written by",
        "tools/reference/make_burr.py (see there). Six 2x2x6 sticks in three orthogonal pairs;",
        "voxel resolution: one cell = half a stick's width. 1, 2 run along x; 3, 4 along y;",
        "5, 6 along z. Stick 1 is the plain key stick (all twelve notchable cubes kept).",
        "Verified: exactly one key (1, along +x/-x), interlocking with key {1}, disassembled:",
        "the key slides out first (level 1), then the other five come apart (stick 3 must drop",
        "into the key's room before anything else can leave); 7 moves in all at the fewest.",
    ]


def burr_solid():
    return solid_header(), grid_of(owner_from_table(SOLID))


def burr_solid_hooked():
    grid = grid_of(owner_from_table(SOLID))
    for c in HOOKS:
        assert c not in grid
        grid[c] = 1
    header = [
        "Variant of burr_solid.puz (tools/reference/make_burr.py): the key stick 1 gets a hook",
        "cell at each end, (0,1,2) and (5,1,2), facing the ends of sticks 3 and 4. Adding cells",
        "only adds blocking, so the key's slide along x was the only candidate split, and the",
        "hooks stop it both ways (stick 3 holds (1,1,2), stick 4 holds (4,1,2)).",
        "Verified: no key (locked solid; interlocking holds vacuously), deadlocked in 1 state.",
    ]
    return header, grid


def burr_holey():
    header = [
        "Holey six-piece burr of level > 1, written by tools/reference/make_burr.py (see there).",
        "Six 2x2x6 sticks as in burr_solid.puz (1, 2 along x; 3, 4 along y; 5, 6 along z), 8 of",
        "the 32 shared notch cells left empty (96 cells). The only key is stick 1; it can move",
        "but not leave, and further moves of other groups are needed before anything comes out.",
    ] + ["Verified: " + HOLEY_NOTES[0]] + ["  " + line for line in HOLEY_NOTES[1:]]
    return header, grid_of(owner_from_table(HOLEY))


PUZZLES = {
    "burr_solid": burr_solid,
    "burr_solid_hooked": burr_solid_hooked,
    "burr_holey": burr_holey,
}


# ------------------------------------------------------------------------------------------------
# Search

def reference():
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import puz_check  # the independent reference checker
    return puz_check


def evaluate(owner, puz_check, max_states):
    """(level, moves, states, result) for a burr with the required properties, else None."""
    grid = grid_of(owner)
    pieces = {}
    for c, name in grid.items():
        pieces.setdefault(name, []).append(c)
    if len(pieces) != 6 or not all(connected(p) for p in pieces.values()):
        return None
    text = puz_text(grid, [])
    quick = puz_check.check(text, plan=False)
    if len(quick["keys"]) != 1 or not quick["interlocking"]:
        return None
    full = puz_check.check(text, max_states=max_states)
    if full["disassembly"] != "disassembled":
        return None
    return (full["level"], len(full["moves"]), full["states"], full)


def search(seed, iterations, max_states):
    """Seeded and deterministic: the same seed and iteration count give the same burr."""
    puz_check = reference()
    rng = random.Random(seed)
    shared = shared_cells()
    who = claims()
    while True:  # a random solid burr with stick 1 unnotched (so stick 1 is always a key)
        owner = {c: (1 if 1 in who[c] else rng.choice(who[c])) for c in shared}
        current = evaluate(owner, puz_check, max_states)
        if current:
            break
    best = current
    best_owner = dict(owner)
    t0 = time.time()
    for it in range(iterations):
        trial = dict(owner)
        for _ in range(rng.choice((1, 1, 2, 3))):
            c = rng.choice(shared)
            choice = rng.choice(who[c] + [None])
            if choice is None:
                trial.pop(c, None)
            else:
                trial[c] = choice
        result = evaluate(trial, puz_check, max_states)
        if result and result[:2] >= current[:2]:
            owner, current = trial, result
            if result[:2] > best[:2]:
                best, best_owner = result, dict(trial)
                print("iteration %d (%.0fs): level %d, %d moves, %d states"
                      % (it, time.time() - t0, *best[:3]), file=sys.stderr)
    print("# level %d, %d moves, %d states, %d empty shared cells: %s"
          % (best[0], best[1], best[2], len(shared) - len(best_owner), best[3]["moves"]))
    print("{")
    for name in STICKS:
        print("    %d: %r," % (name, sorted(c for c in best_owner if best_owner[c] == name)))
    print("}")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--puzzle", default="burr_solid", choices=sorted(PUZZLES))
    ap.add_argument("-o", "--output", help="the .puz file to write (default: stdout)")
    ap.add_argument("--all", metavar="DIR", help="write every puzzle as DIR/<name>.puz")
    ap.add_argument("--search", type=int, metavar="SEED", help="search for a new notch assignment")
    ap.add_argument("--iterations", type=int, default=3000,
                    help="hill-climb steps (0: the random solid burr the climb starts from)")
    ap.add_argument("--max-states", type=int, default=30000)
    args = ap.parse_args(argv)
    if args.search is not None:
        return search(args.search, args.iterations, args.max_states)
    todo = sorted(PUZZLES) if args.all else [args.puzzle]
    for name in todo:
        header, grid = PUZZLES[name]()
        text = puz_text(grid, header)
        if args.all:
            with open(os.path.join(args.all, name + ".puz"), "w") as f:
                f.write(text)
        elif args.output:
            with open(args.output, "w") as f:
                f.write(text)
        else:
            sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
