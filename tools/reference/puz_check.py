#!/usr/bin/env python3
"""Independent reference checker for .puz voxel assemblies (rif DESIGN.md sections 4 and 5).

Written from the definitions alone, with the Python standard library only; it shares no code with
rif's C++ analysis, so that the two can be compared.

    puz_check.py FILE.puz [FILE.puz ...] [--max-states N] [--no-plan]

prints, for each file in turn, one JSON object on a line of its own:

    {"file": FILE, "parts": n, "keys": ["1", ...], "interlocking": bool,
     "disassembly": "disassembled" | "deadlocked" | "not_found",
     "states": visited, "moves": [{"parts": ["3"], "direction": "+x", "distance": 1 | null}, ...],
     "level": moves up to and including the first removal (0 when nothing is removed)}

and with --fewest-moves also "fewest_moves": the fewest moves in all, removals included, over
every order of separations (null when impossible or past the state bound; slow).

Part names are the file's integers as strings, in increasing numeric order. A file that cannot be
read gives {"file": FILE, "error": "..."} instead (and exit status 2).

Definitions used (DESIGN.md section 4):
  * G(d): a -> b when a cell of b is the d-neighbour of a cell of a.
  * A split (S, rest) can happen along d when no edge of G(d) leaves S, i.e. S can translate one
    cell along d without entering a cell of another part.
  * A key is a part k whose split ({k}, rest) can happen along some d (needs two parts or more).
  * Interlocking with keys K: every split that can happen, along every direction, has one side
    made of keys only. Checked by enumerating all 2^n - 2 splits in all six directions
    (n <= 16; above that the equivalent strong-connectivity criterion is used instead).
  * Disassembly (BurrTools' model): a move translates any group of parts along a principal
    direction by any number of cells, each cell of the way collision free; a group whose path to
    infinity is clear of every other part may leave; the two sides are then taken apart on their
    own. Breadth-first search in moves over relative configurations (the first part of a group
    never moves: moving S along d is the same as moving the rest along -d), bounded by a total
    number of visited configurations (and to 16 parts: every group is tried in every
    configuration, 2^(n-1) of them); the "level" reported is the number of moves up to and
    including the first removal. "deadlocked" means every reachable configuration
    was visited without taking the assembly apart; "not_found" means the bound was hit first.

Exit status: 0 on success, 2 on a malformed file.
"""

import argparse
import json
import sys
from collections import deque

DIRECTIONS = [  # name, axis, sign -- in rif's index order +x -x +y -y +z -z
    ("+x", 0, 1), ("-x", 0, -1), ("+y", 1, 1), ("-y", 1, -1), ("+z", 2, 1), ("-z", 2, -1),
]


def step_of(axis, sign):
    v = [0, 0, 0]
    v[axis] = sign
    return tuple(v)


STEPS = [step_of(a, s) for _, a, s in DIRECTIONS]
OPPOSITE = {"+x": "-x", "-x": "+x", "+y": "-y", "-y": "+y", "+z": "-z", "-z": "+z"}


class PuzError(Exception):
    pass


# ------------------------------------------------------------------------------------------------
# Reading

def parse_puz(text, name="<text>"):
    """Returns (dims, {label: [cells]}) with labels as ints, cells as (x, y, z) tuples."""
    values = []
    for lineno, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].replace(",", " ")
        for word in line.split():
            try:
                values.append(int(word))
            except ValueError:
                raise PuzError("%s:%d: expected an integer, found %r" % (name, lineno, word))
    if len(values) < 3:
        raise PuzError("%s: expected the grid size Nx Ny Nz" % name)
    nx, ny, nz = values[:3]
    if min(nx, ny, nz) <= 0:
        raise PuzError("%s: grid size must be positive" % name)
    cells = values[3:]
    if len(cells) != nx * ny * nz:
        raise PuzError("%s: the %d x %d x %d grid needs %d cells, found %d"
                       % (name, nx, ny, nz, nx * ny * nz, len(cells)))
    parts = {}
    i = 0
    for z in range(nz):
        for y in range(ny):
            for x in range(nx):
                v = cells[i]
                i += 1
                if v < 0:
                    raise PuzError("%s: negative cell value %d" % (name, v))
                if v > 0:
                    parts.setdefault(v, []).append((x, y, z))
    if not parts:
        raise PuzError("%s: the grid holds no part" % name)
    return (nx, ny, nz), parts


# ------------------------------------------------------------------------------------------------
# Keys and interlocking, straight from the voxels

def neighbour_masks(shapes):
    """blocked[d][i]: bitmask of parts j != i having a cell that is the d-neighbour of a cell of i
    (the out-neighbours of i in G(d)), for parts given as lists of cells."""
    owner = {}
    for i, cells in enumerate(shapes):
        for c in cells:
            owner[c] = i
    blocked = []
    for dx, dy, dz in STEPS:
        row = []
        for i, cells in enumerate(shapes):
            m = 0
            for (x, y, z) in cells:
                j = owner.get((x + dx, y + dy, z + dz))
                if j is not None and j != i:
                    m |= 1 << j
            row.append(m)
        blocked.append(row)
    return blocked


def can_happen(blocked_row, s):
    """Whether the split with side s (bitmask) can happen: no G(d) edge leaves s."""
    i = 0
    m = s
    while m:
        if m & 1 and blocked_row[i] & ~s:
            return False
        m >>= 1
        i += 1
    return True


def find_keys(blocked, n):
    if n < 2:
        return 0
    keys = 0
    for k in range(n):
        if any(can_happen(blocked[d], 1 << k) for d in range(6)):
            keys |= 1 << k
    return keys


def interlocking_brute_force(blocked, n, keys):
    full = (1 << n) - 1
    for s in range(1, full):
        rest = full & ~s
        if (s & ~keys) == 0 or (rest & ~keys) == 0:
            continue  # one side is keys only: allowed whatever happens
        for d in range(6):
            if can_happen(blocked[d], s):
                return False
    return True


def interlocking_by_reachability(blocked, n, keys):
    """For large n: in every G(d) each non-key part must reach every other non-key part."""
    nonkeys = [i for i in range(n) if not keys >> i & 1]
    if len(nonkeys) < 2:
        # Every split then has a side without non-keys, i.e. made of keys only.
        return True
    for d in range(6):
        for start in nonkeys:
            seen = {start}
            todo = [start]
            while todo:
                u = todo.pop()
                m = blocked[d][u]
                j = 0
                while m:
                    if m & 1 and j not in seen:
                        seen.add(j)
                        todo.append(j)
                    m >>= 1
                    j += 1
            if any(k not in seen for k in nonkeys):
                return False
    return True


# ------------------------------------------------------------------------------------------------
# Disassembly: breadth-first search over relative configurations

class StateBound(Exception):
    pass


MAX_PLAN_PARTS = 16  # above this the search answers "not_found" without trying


class Planner:
    def __init__(self, shapes, max_states):
        self.shapes = shapes  # list of cell lists, global part index -> cells at offset 0
        self.max_states = max_states
        self.states = 0
        self.memo = {}  # (parts, normalised offsets) -> None (deadlocked) or list of moves

    def count_state(self):
        self.states += 1
        if self.states > self.max_states:
            raise StateBound()

    @staticmethod
    def memo_key(parts, offsets):
        bx, by, bz = offsets[0]
        return (parts, tuple((x - bx, y - by, z - bz) for (x, y, z) in offsets))

    def gaps(self, parts, offsets):
        """gap[d][i][j] for local parts i != j: how many cells i can travel along d before one of
        its cells would enter a cell of j (None: j lies nowhere ahead of i)."""
        m = len(parts)
        placed = []
        for li in range(m):
            ox, oy, oz = offsets[li]
            placed.append([(x + ox, y + oy, z + oz) for (x, y, z) in self.shapes[parts[li]]])
        out = [[[None] * m for _ in range(m)] for _ in range(6)]
        for axis in range(3):
            lines = {}
            for li, cells in enumerate(placed):
                for c in cells:
                    lines.setdefault((c[(axis + 1) % 3], c[(axis + 2) % 3]), []).append((c[axis], li))
            pos, neg = 2 * axis, 2 * axis + 1
            for entries in lines.values():
                entries.sort()
                for u in range(len(entries)):
                    pu, iu = entries[u]
                    for w in range(u + 1, len(entries)):
                        pw, iw = entries[w]
                        if iw == iu:
                            continue
                        g = pw - pu - 1  # iu behind iw along +axis, iw behind iu along -axis
                        if out[pos][iu][iw] is None or g < out[pos][iu][iw]:
                            out[pos][iu][iw] = g
                        if out[neg][iw][iu] is None or g < out[neg][iw][iu]:
                            out[neg][iw][iu] = g
        return out

    def successors(self, parts, state):
        """The moves from a configuration: ("leave", s, d, None, None) for a group s (a bitmask
        of local parts, never holding part 0) with a clear path to infinity along d, and
        ("move", s, d, k, next) for a slide of s by k cells along d, every cell of the way free."""
        m = len(parts)
        full = (1 << m) - 1
        gap = self.gaps(parts, state)
        for d, (dname, _, _) in enumerate(DIRECTIONS):
            g = gap[d]
            ahead = [sum(1 << j for j in range(m) if g[i][j] is not None) for i in range(m)]
            touch = [sum(1 << j for j in range(m) if g[i][j] == 0) for i in range(m)]
            step = STEPS[d]
            for s in range(2, 1 << m, 2):  # groups without local part 0, which stays put
                inside = [i for i in range(1, m) if s >> i & 1]
                if any(touch[i] & ~s for i in inside):
                    continue  # some cell of s would enter a foreign cell at once
                if not any(ahead[i] & ~s for i in inside):
                    yield "leave", s, dname, None, None
                    continue  # sliding it further only moves it away
                travel = min(g[i][j] for i in inside for j in range(m)
                             if (full & ~s) >> j & 1 and g[i][j] is not None)
                for k in range(1, travel + 1):
                    nxt = list(state)
                    for i in inside:
                        x, y, z = nxt[i]
                        nxt[i] = (x + k * step[0], y + k * step[1], z + k * step[2])
                    yield "move", s, dname, k, tuple(nxt)

    def solve(self, parts, offsets):
        """Moves taking the parts apart from `offsets`, or None when proven impossible.
        Breadth-first in moves: a move slides one group any number of cells along one direction,
        so the plan's first removal comes after the fewest moves possible (the puzzle's level)."""
        m = len(parts)
        if m <= 1:
            return []
        mk = self.memo_key(parts, offsets)
        if mk in self.memo:
            return self.memo[mk]
        start = tuple(offsets)
        parent = {start: None}
        queue = deque([start])
        while queue:
            state = queue.popleft()
            self.count_state()
            for kind, s, dname, k, nxt in self.successors(parts, state):
                if kind == "leave":
                    # Split here and take both sides apart on their own.
                    plan = self.separate(parts, state, s, dname)
                    if plan is not None:
                        return self.finish(parts, parent, state, plan, mk)
                elif nxt not in parent:
                    parent[nxt] = (state, s, dname, k)
                    queue.append(nxt)
        self.memo[mk] = None
        return None

    def fewest(self, parts, offsets):
        """The fewest moves (removals included) that take the parts apart, or None: every
        separation in every configuration, each side then taken apart in its fewest moves."""
        m = len(parts)
        if m <= 1:
            return 0
        mk = ("fewest",) + self.memo_key(parts, offsets)
        if mk in self.memo:
            return self.memo[mk]
        start = tuple(offsets)
        depth = {start: 0}
        queue = deque([start])
        best = None
        while queue:
            state = queue.popleft()
            if best is not None and depth[state] + 1 >= best:
                break  # nothing found from here on can do better
            self.count_state()
            for kind, s, dname, k, nxt in self.successors(parts, state):
                if kind == "leave":
                    inside = [i for i in range(m) if s >> i & 1]
                    outside = [i for i in range(m) if not s >> i & 1]
                    a = self.fewest(tuple(parts[i] for i in outside), [state[i] for i in outside])
                    b = None if a is None else self.fewest(tuple(parts[i] for i in inside),
                                                           [state[i] for i in inside])
                    if b is not None and (best is None or depth[state] + 1 + a + b < best):
                        best = depth[state] + 1 + a + b
                elif nxt not in depth:
                    depth[nxt] = depth[state] + 1
                    queue.append(nxt)
        self.memo[mk] = best
        return best

    def finish(self, parts, parent, state, tail, mk):
        moves = []
        while parent[state] is not None:
            prev, s, dname, k = parent[state]
            moves.append(self.named_move(parts, s, dname, k))
            state = prev
        moves.reverse()
        moves.extend(tail)
        self.memo[mk] = moves
        return moves

    def separate(self, parts, state, s, dname):
        inside = [li for li in range(len(parts)) if s >> li & 1]
        outside = [li for li in range(len(parts)) if not s >> li & 1]
        rest_plan = self.solve(tuple(parts[li] for li in outside), [state[li] for li in outside])
        if rest_plan is None:
            return None
        group_plan = self.solve(tuple(parts[li] for li in inside), [state[li] for li in inside])
        if group_plan is None:
            return None
        return [self.named_move(parts, s, dname, None)] + rest_plan + group_plan

    @staticmethod
    def named_move(parts, s, dname, distance):
        """A move of the local group s along dname, named by its smaller side (moving s along d
        is moving the others along -d)."""
        inside = [parts[i] for i in range(len(parts)) if s >> i & 1]
        outside = [parts[i] for i in range(len(parts)) if not s >> i & 1]
        if len(outside) < len(inside):
            inside, dname = outside, OPPOSITE[dname]
        return {"parts": inside, "direction": dname, "distance": distance}


def check(text, name="<text>", max_states=200000, plan=True, fewest=False):
    _, labelled = parse_puz(text, name)
    labels = sorted(labelled)
    shapes = [labelled[k] for k in labels]
    n = len(shapes)
    blocked = neighbour_masks(shapes)
    keys = find_keys(blocked, n)
    if n <= 16:
        verdict = interlocking_brute_force(blocked, n, keys)
    else:
        verdict = interlocking_by_reachability(blocked, n, keys)
    out = {
        "parts": n,
        "keys": [str(labels[i]) for i in range(n) if keys >> i & 1],
        "interlocking": verdict,
    }
    if plan:
        planner = Planner(shapes, max_states)
        try:
            if n > MAX_PLAN_PARTS:
                raise StateBound()  # every group is tried in every configuration: 2^(n-1) of them
            moves = planner.solve(tuple(range(n)), [(0, 0, 0)] * n)
            status = "deadlocked" if moves is None else "disassembled"
        except StateBound:
            moves, status = None, "not_found"
        out["disassembly"] = status
        out["states"] = min(planner.states, max_states)
        out["moves"] = [] if moves is None else [
            {"parts": [str(labels[i]) for i in mv["parts"]], "direction": mv["direction"],
             "distance": mv["distance"]} for mv in moves]
        removals = [i for i, mv in enumerate(out["moves"]) if mv["distance"] is None]
        out["level"] = removals[0] + 1 if removals else 0
    if fewest:
        planner = Planner(shapes, max_states)
        try:
            out["fewest_moves"] = None if n > MAX_PLAN_PARTS else planner.fewest(tuple(range(n)), [(0, 0, 0)] * n)
        except StateBound:
            out["fewest_moves"] = None
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", metavar="FILE")
    ap.add_argument("--max-states", type=int, default=200000,
                    help="give up (not_found) after visiting this many configurations")
    ap.add_argument("--no-plan", action="store_true", help="keys and verdict only")
    ap.add_argument("--fewest-moves", action="store_true",
                    help="also the fewest moves in all (every order of separations: slow)")
    args = ap.parse_args(argv)
    status = 0
    for path in args.files:
        try:
            with open(path) as f:
                text = f.read()
            result = check(text, path, args.max_states, not args.no_plan, args.fewest_moves)
        except (OSError, PuzError) as e:
            print("puz_check: %s" % e, file=sys.stderr)
            print(json.dumps({"file": path, "error": str(e)}))
            status = 2
            continue
        result["file"] = path
        print(json.dumps(result))
        sys.stdout.flush()
    return status


if __name__ == "__main__":
    sys.exit(main())
