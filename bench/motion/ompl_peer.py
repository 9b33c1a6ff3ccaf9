"""OMPL's RRTConnect on atamp's motion benchmark scenes, for comparison with atamp's planner.

The scenes are the JSON files that `cargo bench -p atamp-motion --bench motion_peer` writes
(target/motion-bench/{room,shelf}.json), so both planners solve the identical problem: the same
robot geometry (disks in SE(2); an arm covered by balls), the same obstacles (boxes), start, goal,
step size (OMPL's range) and edge-checking resolution. Validity is checked by a vectorised numpy
function, as OMPL's Python bindings call one per state; the collision-check count is printed so
the per-check cost can be compared.

Usage: python ompl_peer.py [--seeds N] [--dir target/motion-bench]
Needs `pip install ompl numpy` (OMPL 2.0.1).
"""

import argparse
import json
import math
import os
import statistics

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou


def wrap(angle):
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class RoomChecker:
    """A rigid body of disks among rotated boxes: a disk hits a box when the box's nearest point
    to its centre is within the radius (touching counts, as in parry)."""

    def __init__(self, scene):
        boxes = scene["boxes"]
        self.cx = np.array([b["pose"][0] for b in boxes])
        self.cy = np.array([b["pose"][1] for b in boxes])
        self.cos = np.cos([b["pose"][2] for b in boxes])
        self.sin = np.sin([b["pose"][2] for b in boxes])
        self.hx = np.array([b["half"][0] for b in boxes])
        self.hy = np.array([b["half"][1] for b in boxes])
        self.disks = np.array(scene["robot_disks"])
        self.checks = 0

    def valid(self, x, y, yaw):
        self.checks += 1
        c, s = math.cos(yaw), math.sin(yaw)
        px = x + c * self.disks[:, 0:1] - s * self.disks[:, 1:2]
        py = y + s * self.disks[:, 0:1] + c * self.disks[:, 1:2]
        dx, dy = px - self.cx, py - self.cy
        lx = self.cos * dx + self.sin * dy
        ly = -self.sin * dx + self.cos * dy
        ex = np.abs(lx) - self.hx
        ey = np.abs(ly) - self.hy
        d2 = np.maximum(ex, 0.0) ** 2 + np.maximum(ey, 0.0) ** 2
        return not np.any(d2 <= self.disks[:, 2:3] ** 2)


def quaternion_matrix(x, y, z, w):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def axis_angle_matrix(axis, angle):
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1.0 - math.cos(angle)
    return np.array([
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ])


class ShelfChecker:
    """A chain's forward kinematics, its balls placed on the links, against axis-aligned boxes."""

    def __init__(self, scene):
        self.joints = scene["joints"]
        self.origins = [(np.array(j["origin_xyz"]), quaternion_matrix(*j["origin_xyzw"])) for j in self.joints]
        self.base = (np.array(scene["base_xyz"]), quaternion_matrix(*scene["base_xyzw"]))
        self.spheres_by_joint = {}
        for s in scene["spheres"]:
            self.spheres_by_joint.setdefault(s["joint"], []).append((s["center"], s["radius"]))
        self.sphere_joint = [[] for _ in self.joints]
        for j, balls in self.spheres_by_joint.items():
            self.sphere_joint[j] = (np.array([b[0] for b in balls]), np.array([b[1] for b in balls]))
        self.lo = np.array([np.array(b["center"]) - np.array(b["half"]) for b in scene["boxes"]])
        self.hi = np.array([np.array(b["center"]) + np.array(b["half"]) for b in scene["boxes"]])
        self.checks = 0

    def valid(self, q):
        self.checks += 1
        t, r = self.base
        coordinates = iter(q)
        centres, radii = [], []
        for (ot, orot), joint, balls in zip(self.origins, self.joints, self.sphere_joint):
            t, r = t + r @ ot, r @ orot
            if joint["kind"] in ("revolute", "continuous"):
                r = r @ axis_angle_matrix(joint["axis"], next(coordinates))
            elif joint["kind"] == "prismatic":
                t = t + r @ (np.array(joint["axis"]) * next(coordinates))
            if len(balls):
                centres.append(balls[0] @ r.T + t)
                radii.append(balls[1])
        c = np.concatenate(centres)[:, None, :]
        rad = np.concatenate(radii)[:, None]
        nearest = np.clip(c, self.lo[None], self.hi[None])
        d2 = np.sum((c - nearest) ** 2, axis=2)
        return not np.any(d2 <= rad ** 2)


def room_setup(scene):
    space = ob.SE2StateSpace()
    bounds = ob.RealVectorBounds(2)
    x0, y0, x1, y1 = scene["bounds"]
    bounds.setLow(0, x0)
    bounds.setLow(1, y0)
    bounds.setHigh(0, x1)
    bounds.setHigh(1, y1)
    space.setBounds(bounds)
    checker = RoomChecker(scene)
    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(lambda s: checker.valid(s.getX(), s.getY(), s.getYaw()))

    def state(values):
        s = space.allocState()
        s.setX(values[0])
        s.setY(values[1])
        s.setYaw(values[2])
        return s

    def values(s):
        return [s.getX(), s.getY(), s.getYaw()]

    def distance(a, b):
        return math.hypot(b[0] - a[0], b[1] - a[1]) + abs(wrap(b[2] - a[2]))

    # OMPL's SE(2) metric |dp| + |dθ| is atamp's, and the robot reaches less than 1 m from its
    # origin, so segments of `resolution` in that metric move no point farther than atamp's bound.
    segment = scene["resolution"]
    return space, setup, checker, state, values, distance, segment


def shelf_setup(scene):
    movable = [j for j in scene["joints"] if j["kind"] != "fixed"]
    limited = [i for i, j in enumerate(movable) if j["limits"] is not None]
    continuous = [i for i, j in enumerate(movable) if j["limits"] is None]
    space = ob.CompoundStateSpace()
    vector = ob.RealVectorStateSpace(len(limited))
    bounds = ob.RealVectorBounds(len(limited))
    for k, i in enumerate(limited):
        bounds.setLow(k, movable[i]["limits"][0])
        bounds.setHigh(k, movable[i]["limits"][1])
    vector.setBounds(bounds)
    space.addSubspace(vector, 1.0)
    for _ in continuous:
        space.addSubspace(ob.SO2StateSpace(), 1.0)
    checker = ShelfChecker(scene)
    n = len(movable)

    def values(s):
        q = [0.0] * n
        v = s[0]
        for k, i in enumerate(limited):
            q[i] = v[k]
        for k, i in enumerate(continuous):
            q[i] = s[k + 1].value
        return q

    def state(q):
        s = space.allocState()
        v = s[0]
        for k, i in enumerate(limited):
            v[k] = q[i]
        for k, i in enumerate(continuous):
            s[k + 1].value = q[i]
        return s

    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(lambda s: checker.valid(values(s)))

    def distance(a, b):
        return math.sqrt(sum(
            (wrap(b[i] - a[i]) if movable[i]["limits"] is None else b[i] - a[i]) ** 2 for i in range(n)))

    # A segment of resolution / max reach radians moves no point of the arm farther than the
    # resolution when one joint turns, as atamp's bound does.
    segment = scene["resolution"] / max(scene["reach"])
    return space, setup, checker, state, values, distance, segment


def agreement(scene, build):
    """How many of the scene's probe configurations this checker judges as atamp's parry did."""
    space, setup, checker, state, values, distance, segment = build(scene)
    checker_valid = setup.getStateValidityChecker()
    same = sum(bool(checker_valid.isValid(state(p["q"]))) == p["valid"] for p in scene["probes"])
    return same, len(scene["probes"])


def run(name, scene, build, seeds):
    same, total = agreement(scene, build)
    if same != total:
        raise SystemExit(f"{name}: the numpy checker disagrees with atamp's on {total - same} of {total} probes")
    rows = []
    for seed in range(seeds):
        space, setup, checker, state, values, distance, segment = build(scene)
        info = setup.getSpaceInformation()
        info.setStateValidityCheckingResolution(segment / space.getMaximumExtent())
        planner = og.RRTConnect(info)
        planner.setRange(scene["step_size"])
        setup.setPlanner(planner)
        setup.setStartAndGoalStates(state(scene["start"]), state(scene["goal"]))
        solved = setup.solve(10.0)
        exact = bool(solved) and setup.haveExactSolutionPath()
        if not exact:
            rows.append((False, 0, 0, 0, checker.checks))
            continue
        time = setup.getLastPlanComputationTime()
        path = setup.getSolutionPath()
        first = [values(path.getState(i)) for i in range(path.getStateCount())]
        first_length = sum(distance(a, b) for a, b in zip(first, first[1:]))
        checks_first = checker.checks
        setup.simplifySolution()
        path = setup.getSolutionPath()
        simple = [values(path.getState(i)) for i in range(path.getStateCount())]
        length = sum(distance(a, b) for a, b in zip(simple, simple[1:]))
        rows.append((True, time * 1e3, first_length, length, checks_first))
    done = [r for r in rows if r[0]]
    median = lambda k: statistics.median(r[k] for r in done) if done else float("nan")
    print(f"| OMPL RRTConnect | {name} | {len(done)}/{len(rows)} | {median(1):.2f} | {median(2):.2f} "
          f"| {median(3):.2f} | {median(4):.0f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=100)
    parser.add_argument("--dir", default=os.path.join(os.path.dirname(__file__), "../../target/motion-bench"))
    args = parser.parse_args()
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    # OMPL seeds its generators once per process; every run draws on from that seed.
    ou.RNG.setSeed(1)
    with open(os.path.join(args.dir, "room.json")) as f:
        room = json.load(f)
    with open(os.path.join(args.dir, "shelf.json")) as f:
        shelf = json.load(f)
    print("| planner | scene | solved | median time to first solution (ms) | median first length "
          "| median simplified length | median collision checks to first solution |")
    print("|---|---|---|---|---|---|---|")
    run("room (SE(2), 10 boxes)", room, room_setup, args.seeds)
    run("shelf (7-DOF arm)", shelf, shelf_setup, args.seeds)


if __name__ == "__main__":
    main()
