#!/usr/bin/env python3
"""The robot peers on the problems the `robot_peer` bench wrote: Pinocchio's forward kinematics
and Jacobian, TRAC-IK's and PyBullet's inverse kinematics, PyBullet's and coal's collision
verdicts, each beside atamp's answers from the same file. Prints the agreement and each peer's
figures as Markdown tables (book/src/bench/robot.md).

    cargo bench -p atamp-robot-bench --bench robot_peer
    /tmp/peers/robot-venv/bin/python bench/robot/peer.py [--problems target/robot-bench/robot.json]

Python calls cost more than the work of one small query, so every peer is timed over a batch,
and each table gives the cost of an empty call of the same shape beside it: a figure less that
overhead is the peer's own time.
"""

import argparse
import json
import math
import os
import sys
import tempfile
import time
import xml.etree.ElementTree as ElementTree

INSTALL = "bash scripts/install-robot-peers.sh"

try:
    import numpy as np
    import pinocchio as pin
    import pybullet
    import coal  # noqa: F401  (Pinocchio's collision back end; imported to fail early and clearly)
    from trac_ik import TracIK
except ImportError as error:
    sys.exit(f"peer.py: a robot peer is missing ({error}); install them with `{INSTALL}` and run "
             "this script with that venv's python (/tmp/peers/robot-venv/bin/python)")

BAND = 1e-3  # m: verdicts closer to contact than this are not counted as disagreements
FK_AGREEMENT = 1e-9  # m, rad and Jacobian entries: the bound on forward kinematics

# What `--check` fails on: each a sentence.
FAILURES = []


def quantile(values, fraction):
    if not values:
        return float("nan")
    ordered = sorted(values)
    rank = min(max(math.ceil(fraction * len(ordered)), 1), len(ordered))
    return ordered[rank - 1]


def pose_matrix(pose):
    """A 4x4 matrix from x, y, z and a quaternion's x, y, z, w."""
    x, y, z, qx, qy, qz, qw = pose
    return pin.SE3(pin.Quaternion(qw, qx, qy, qz).toRotationMatrix(), np.array([x, y, z]))


def angle_between(a, b):
    """The angle of the rotation from matrix a to matrix b (by the rotation's logarithm, which
    stays accurate near zero where the arccosine of the trace does not)."""
    return float(np.linalg.norm(pin.log3(a.T @ b)))


class Arm:
    """Pinocchio's model of the URDF, and where the chain's coordinates go in its q and v."""

    def __init__(self, problems):
        self.urdf = problems["urdf"]
        self.model = pin.buildModelFromUrdf(self.urdf)
        self.data = self.model.createData()
        self.base_name, self.tip_name = problems["base"], problems["tip"]
        self.base = self.model.getFrameId(self.base_name)
        self.tip = self.model.getFrameId(self.tip_name)
        self.joints = problems["joints"]
        self.slots = []
        for name in self.joints:
            joint = self.model.joints[self.model.getJointId(name)]
            self.slots.append((joint.idx_q, joint.nq, joint.idx_v))

    def q(self, coordinates):
        """Pinocchio's configuration: the chain's coordinates, every other joint at 0 (a
        continuous joint is its angle's cosine and sine)."""
        q = pin.neutral(self.model)
        for (index, size, _), value in zip(self.slots, coordinates):
            if size == 2:
                q[index], q[index + 1] = math.cos(value), math.sin(value)
            else:
                q[index] = value
        return q

    def tip_pose(self, q):
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        return self.data.oMf[self.base].inverse() * self.data.oMf[self.tip]

    def meets(self, coordinates, target, limits, position_tolerance, orientation_tolerance):
        """Whether a solver's answer is within the limits and puts the tip on the target."""
        # 1 µm or µrad of slack: TRAC-IK keeps its limits in single precision, so its answers at
        # a limit lie a few 1e-9 past the URDF's.
        for value, limit in zip(coordinates, limits):
            if limit is not None and not (limit[0] - 1e-6 <= value <= limit[1] + 1e-6):
                return False
        tip = self.tip_pose(self.q(coordinates))
        return (np.linalg.norm(tip.translation - target.translation) <= position_tolerance
                and angle_between(tip.rotation, target.rotation) <= orientation_tolerance)

    def limits(self):
        """Each coordinate's limits as the URDF gives them; None for a continuous joint."""
        limits = []
        for (index, size, _) in self.slots:
            limits.append(None if size == 2 else (self.model.lowerPositionLimit[index],
                                                  self.model.upperPositionLimit[index]))
        return limits


def per_call_us(function, inputs, minimum=0.3):
    """Microseconds a call of function over the inputs, the batch repeated for `minimum` s."""
    calls, started = 0, time.perf_counter()
    while calls == 0 or time.perf_counter() - started < minimum:
        for item in inputs:
            function(item)
        calls += len(inputs)
    return (time.perf_counter() - started) * 1e6 / calls


def empty(*_):
    return None


def forward_kinematics(arm, section):
    configurations = section["configurations"]
    qs = [arm.q(c) for c in configurations]
    worst_position = worst_angle = worst_jacobian = 0.0
    for index, (q, tip) in enumerate(zip(qs, section["tips"])):
        ours = pose_matrix(tip)
        theirs = arm.tip_pose(q)
        worst_position = max(worst_position, np.linalg.norm(ours.translation - theirs.translation))
        worst_angle = max(worst_angle, angle_between(ours.rotation, theirs.rotation))
        if index < len(section["jacobians"]):
            # Linear velocity of the tip's origin and angular velocity, in the base's axes
            # (base_link is Pinocchio's world here: the URDF's root).
            full = pin.computeFrameJacobian(arm.model, arm.data, q, arm.tip, pin.LOCAL_WORLD_ALIGNED)
            theirs_j = full[:, [v for (_, _, v) in arm.slots]]
            ours_j = np.array(section["jacobians"][index]).reshape(6, len(arm.slots))
            worst_jacobian = max(worst_jacobian, float(np.abs(ours_j - theirs_j).max()))
    fk_us = per_call_us(lambda q: (pin.forwardKinematics(arm.model, arm.data, q),
                                   pin.updateFramePlacement(arm.model, arm.data, arm.tip)), qs)
    jacobian_us = per_call_us(lambda q: pin.computeFrameJacobian(
        arm.model, arm.data, q, arm.tip, pin.LOCAL_WORLD_ALIGNED), qs)
    two_calls_us = per_call_us(lambda q: (empty(arm.model, arm.data, q), empty(arm.model, arm.data, q)), qs)
    one_call_us = per_call_us(lambda q: empty(arm.model, arm.data, q, arm.tip, pin.LOCAL_WORLD_ALIGNED), qs)
    print(f"## Forward kinematics against Pinocchio {pin.__version__} ({len(qs)} configurations)\n")
    print("| measure | value |")
    print("|---|---|")
    print(f"| largest gripper position difference (m) | {worst_position:.2e} |")
    print(f"| largest gripper orientation difference (rad) | {worst_angle:.2e} |")
    print(f"| largest Jacobian entry difference ({len(section['jacobians'])} configurations) | {worst_jacobian:.2e} |")
    print()
    print("| µs per call | atamp (Rust) | Pinocchio from Python | empty Python call of that shape |")
    print("|---|---|---|---|")
    print(f"| gripper pose (Pinocchio: forwardKinematics, updateFramePlacement) | {section['atamp_us']['fk']:.3f} | {fk_us:.3f} | {two_calls_us:.3f} |")
    for measure, value in (("gripper position", worst_position), ("gripper orientation", worst_angle),
                           ("Jacobian", worst_jacobian)):
        if value > FK_AGREEMENT:
            FAILURES.append(f"forward kinematics: the {measure} differs from Pinocchio's by {value:.2e}")
    print(f"| pose and Jacobian (Pinocchio: computeFrameJacobian) | {section['atamp_us']['jacobian']:.3f} | {jacobian_us:.3f} | {one_call_us:.3f} |")
    print()
    return worst_position


class quiet:
    """Silences the C library's own output (PyBullet prints a warning for each link without
    inertial data: atamp's Fetch has none) while a model loads."""

    def __enter__(self):
        sys.stdout.flush()
        self.saved = os.dup(1)
        self.null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(self.null, 1)

    def __exit__(self, *_):
        os.dup2(self.saved, 1)
        os.close(self.null)
        os.close(self.saved)


def locked_urdf(urdf, chain_joints, folder):
    """The URDF with every joint off the chain made fixed, for PyBullet's IK, which moves every
    joint it can."""
    tree = ElementTree.parse(urdf)
    for joint in tree.getroot().iter("joint"):
        if joint.get("name") not in chain_joints and joint.get("type") != "fixed":
            joint.set("type", "fixed")
    path = os.path.join(folder, "fetch-arm-locked.urdf")
    tree.write(path)
    return path


def pybullet_link_index(body, name):
    if pybullet.getBodyInfo(body)[0].decode() == name:
        return -1
    for index in range(pybullet.getNumJoints(body)):
        if pybullet.getJointInfo(body, index)[12].decode() == name:
            return index
    raise SystemExit(f"peer.py: PyBullet's model has no link `{name}`")


def inverse_kinematics(arm, section, folder):
    targets = section["targets"]
    seed = section["seed"]
    position_tolerance, orientation_tolerance = section["position_tolerance"], section["orientation_tolerance"]
    budget = section["budget_s"]
    limits = arm.limits()
    rng = np.random.default_rng(7)
    results = {"atamp DLS": [], "TRAC-IK (Speed)": [], "PyBullet (restarts)": []}
    # TRAC-IK stops when every component of its error twist is within epsilon: this epsilon
    # keeps the position's norm within the tolerance, and the angle far within its own.
    tracik = TracIK(arm.base_name, arm.tip_name, arm.urdf, timeout=budget,
                    epsilon=position_tolerance / math.sqrt(3.0), solver_type="Speed")
    client = pybullet.connect(pybullet.DIRECT)
    with quiet():
        body = pybullet.loadURDF(locked_urdf(arm.urdf, set(arm.joints), folder), useFixedBase=True)
    movable = [i for i in range(pybullet.getNumJoints(body))
               if pybullet.getJointInfo(body, i)[2] != pybullet.JOINT_FIXED]
    names = [pybullet.getJointInfo(body, i)[1].decode() for i in movable]
    if names != arm.joints:
        raise SystemExit(f"peer.py: PyBullet's movable joints {names} are not the chain {arm.joints}")
    end = pybullet_link_index(body, arm.tip_name)
    wide = [(-math.pi, math.pi) if limit is None else limit for limit in limits]

    def random_start():
        return [rng.uniform(low, high) for low, high in wide]

    def bullet_solve(target, quaternion):
        started, start = time.perf_counter(), list(seed)
        while True:
            for joint, value in zip(movable, start):
                pybullet.resetJointState(body, joint, value)
            # Plain damped least squares: its null-space variant (joint limits, ranges and rest
            # poses given) reached 5 of 100 targets in one try of 200 iterations where this
            # reached 22, and
            # neither keeps within the limits, so an answer outside them is a restart.
            solution = pybullet.calculateInverseKinematics(
                body, end, list(target.translation), quaternion, maxNumIterations=100, residualThreshold=1e-6)
            elapsed = time.perf_counter() - started
            if arm.meets(solution, target, limits, position_tolerance, orientation_tolerance):
                return True, elapsed
            if elapsed >= budget:
                return False, elapsed
            start = random_start()

    for row in targets:
        target = pose_matrix(row["pose"])
        results["atamp DLS"].append((row["kind"], row["atamp"]["success"], row["atamp"]["seconds"]))
        started = time.perf_counter()
        solution = tracik.ik(target.translation, target.rotation, np.array(seed))
        elapsed = time.perf_counter() - started
        solved = solution is not None and arm.meets(list(solution), target, limits, position_tolerance,
                                                     orientation_tolerance)
        results["TRAC-IK (Speed)"].append((row["kind"], solved, elapsed))
        x, y, z, w = row["pose"][3:]
        solved, elapsed = bullet_solve(target, [x, y, z, w])
        results["PyBullet (restarts)"].append((row["kind"], solved, elapsed))
    pybullet.disconnect(client)
    overhead_us = per_call_us(lambda _: empty(targets[0], targets[0], seed), range(1000))
    print(f"## Inverse kinematics ({len(targets)} targets, {position_tolerance * 1e3:g} mm and "
          f"{orientation_tolerance:g} rad, {budget * 1e3:g} ms each, from the same seed)\n")
    print("| solver | targets | solved | median ms per target | 95th percentile ms |")
    print("|---|---|---|---|---|")
    for solver, rows in results.items():
        for kind in ("random", "grasp", "all"):
            chosen = [r for r in rows if kind == "all" or r[0] == kind]
            times = [r[2] * 1e3 for r in chosen]
            solved = sum(1 for r in chosen if r[1])
            print(f"| {solver} ({kind}) | {len(chosen)} | {100.0 * solved / max(len(chosen), 1):.1f}% | "
                  f"{quantile(times, 0.5):.3f} | {quantile(times, 0.95):.3f} |")
    print(f"\nAn empty Python call with a solver's arguments costs {overhead_us:.3f} µs; PyBullet's "
          "times include resetting its joints for each start and judging each answer by forward kinematics.\n")


class Scene:
    """One collision scene in both peers: the bodies' primitives, and the robot at its base."""

    def __init__(self, arm, scene):
        self.arm, self.scene = arm, scene
        self.base = pose_matrix(scene["base"])
        self.world_links = scene["world_links"]
        self.self_pairs = [tuple(p) for p in scene["self_pairs"]]
        self.parts = [(body["name"], part) for body in scene["bodies"] for part in body["parts"]]

    # --- coal, through Pinocchio's geometry model (Pinocchio collides with coal) ---

    def coal_model(self):
        geometry = pin.buildGeomFromUrdf(self.arm.model, self.arm.urdf, pin.GeometryType.COLLISION)
        by_link = {}
        for index, item in enumerate(geometry.geometryObjects):
            by_link.setdefault(self.arm.model.frames[item.parentFrame].name, []).append(index)
        bodies = []
        for number, (name, part) in enumerate(self.parts):
            shape = part["shape"]
            if "box" in shape:
                hx, hy, hz = shape["box"]
                solid = coal.Box(2 * hx, 2 * hy, 2 * hz)
            elif "cylinder" in shape:
                radius, half = shape["cylinder"]
                solid = coal.Cylinder(radius, 2 * half)
            elif "sphere" in shape:
                solid = coal.Sphere(shape["sphere"])
            else:
                radius, half = shape["capsule"]
                solid = coal.Capsule(radius, 2 * half)
            # Pinocchio's world is the robot's base frame: bodies are placed relative to it.
            placement = self.base.inverse() * pose_matrix(part["pose"])
            bodies.append(geometry.addGeometryObject(pin.GeometryObject(f"{name}#{number}", 0, 0, placement, solid)))
        pairs = []
        for link in self.world_links:
            for geom in by_link.get(link, []):
                for body in bodies:
                    pairs.append((geom, body, "world", link, self.parts[body - bodies[0]][0]))
        for a, b in self.self_pairs:
            for ga in by_link.get(a, []):
                for gb in by_link.get(b, []):
                    pairs.append((ga, gb, "self", a, b))
        for ga, gb, *_ in pairs:
            geometry.addCollisionPair(pin.CollisionPair(ga, gb))
        return geometry, pairs

    # --- PyBullet ---

    def bullet_model(self):
        client = pybullet.connect(pybullet.DIRECT)
        with quiet():
            robot = pybullet.loadURDF(self.arm.urdf, list(self.base.translation),
                                      list(pin.Quaternion(self.base.rotation).coeffs()), useFixedBase=True)
        index = {pybullet.getJointInfo(robot, i)[12].decode(): i for i in range(pybullet.getNumJoints(robot))}
        index[pybullet.getBodyInfo(robot)[0].decode()] = -1
        joint_index = {pybullet.getJointInfo(robot, i)[1].decode(): i for i in range(pybullet.getNumJoints(robot))}
        bodies = []
        for name, part in self.parts:
            shape = part["shape"]
            if "box" in shape:
                collision = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=shape["box"])
            elif "cylinder" in shape:
                radius, half = shape["cylinder"]
                collision = pybullet.createCollisionShape(pybullet.GEOM_CYLINDER, radius=radius, height=2 * half)
            elif "sphere" in shape:
                collision = pybullet.createCollisionShape(pybullet.GEOM_SPHERE, radius=shape["sphere"])
            else:
                radius, half = shape["capsule"]
                collision = pybullet.createCollisionShape(pybullet.GEOM_CAPSULE, radius=radius, height=2 * half)
            x, y, z, qx, qy, qz, qw = part["pose"]
            bodies.append((name, pybullet.createMultiBody(0, collision, -1, [x, y, z], [qx, qy, qz, qw])))
        chain = [joint_index[name] for name in self.arm.joints]
        return client, robot, index, chain, bodies


def bullet_distance(robot, index, bodies, self_pairs, world_links, reach):
    """The smallest signed distance PyBullet finds within `reach` over the pairs, and its pair."""
    nearest, pair = float("inf"), None
    for link in world_links:
        for name, body in bodies:
            for point in pybullet.getClosestPoints(robot, body, reach, linkIndexA=index[link]):
                if point[8] < nearest:
                    nearest, pair = point[8], (link, name)
    for a, b in self_pairs:
        for point in pybullet.getClosestPoints(robot, robot, reach, linkIndexA=index[a], linkIndexB=index[b]):
            if point[8] < nearest:
                nearest, pair = point[8], (a, b)
    return nearest, pair


def moved_links(arm):
    """Every link with collision geometry whose pose the chain's joints change: the chain's links
    after its first movable joint, and every link hanging off them (fingers, head, sensors)."""
    model = arm.model
    chain = {model.getJointId(name) for name in arm.joints}
    geometry = pin.buildGeomFromUrdf(model, arm.urdf, pin.GeometryType.COLLISION)
    solid = {model.frames[item.parentFrame].name for item in geometry.geometryObjects}
    moved = set()
    for frame in model.frames:
        if frame.type != pin.FrameType.BODY or frame.name not in solid:
            continue
        joint = frame.parentJoint
        while joint > 0:
            if joint in chain:
                moved.add(frame.name)
                break
            joint = model.parents[joint]
    return sorted(moved)


def collisions(arm, section):
    print("## Collision verdicts against PyBullet and coal\n")
    print(f"Disagreements are counted where the peer's signed distance is more than {BAND * 1e3:g} mm from "
          "contact; each is listed below the table.\n")
    rows, listed = [], []
    everything = moved_links(arm)
    for scene_json in section["scenes"]:
        scene = Scene(arm, scene_json)
        configurations, verdicts = scene_json["configurations"], scene_json["valid"]
        qs = [arm.q(c) for c in configurations]
        # coal (in Pinocchio's geometry model, over atamp's pairs).
        geometry, pairs = scene.coal_model()
        geometry_data = pin.GeometryData(geometry)
        coal_free, coal_far = [], []
        for q in qs:
            coal_free.append(not pin.computeCollisions(arm.model, arm.data, geometry, geometry_data, q, True))
            pin.computeDistances(arm.model, arm.data, geometry, geometry_data, q)
            distances = [r.min_distance for r in geometry_data.distanceResults]
            k = int(np.argmin(distances))
            coal_far.append((distances[k], pairs[k][3], pairs[k][4]))
        coal_us = per_call_us(lambda q: pin.computeCollisions(arm.model, arm.data, geometry, geometry_data, q, True), qs[:500])
        overhead_us = per_call_us(lambda q: empty(arm.model, arm.data, geometry, geometry_data, q, True), qs[:500])
        # PyBullet (over atamp's pairs, and over every link the chain moves).
        client, robot, index, chain, bodies = scene.bullet_model()
        bullet_free, bullet_far, extra = [], [], []
        others = [link for link in everything if link not in scene.world_links]
        started = time.perf_counter()
        for coordinates in configurations:
            for joint, value in zip(chain, coordinates):
                pybullet.resetJointState(robot, joint, value)
            distance, pair = bullet_distance(robot, index, bodies, scene.self_pairs, scene.world_links, 0.01)
            bullet_free.append(distance > 0.0)
            bullet_far.append((distance, pair))
        bullet_us = (time.perf_counter() - started) * 1e6 / len(configurations)
        for coordinates in configurations:
            for joint, value in zip(chain, coordinates):
                pybullet.resetJointState(robot, joint, value)
            extra.append(bullet_distance(robot, index, bodies, [], others, 0.01))
        calls = len(scene.world_links) * len(bodies) + len(scene.self_pairs)
        pybullet.disconnect(client)
        for peer, free, far in (("PyBullet", bullet_free, bullet_far), ("coal", coal_free, coal_far)):
            disagreements = 0
            for n, (ours, theirs, (distance, *pair)) in enumerate(zip(verdicts, free, far)):
                if ours != theirs and abs(distance) > BAND:
                    disagreements += 1
                    listed.append(f"- {scene_json['label']}, configuration {n}: atamp says "
                                  f"{'free' if ours else 'touching (' + str(scene_json['contact'][n]) + ')'}, "
                                  f"{peer} {distance * 1e3:.2f} mm at {pair}")
            if disagreements:
                FAILURES.append(f"collision: {disagreements} verdicts differ from {peer}'s at {scene_json['label']}")
            within = sum(1 for ours, theirs, (d, *_) in zip(verdicts, free, far) if ours != theirs and abs(d) <= BAND)
            rows.append((scene_json["label"], peer, len(verdicts), disagreements, within))
        missed = [(n, d, p) for n, (d, p) in enumerate(extra) if d <= -BAND and verdicts[n]]
        rows.append((scene_json["label"], f"links atamp leaves out ({', '.join(others) or 'none'})",
                     len(verdicts), len(missed), 0))
        if missed:
            FAILURES.append(f"collision: {len(missed)} configurations touch with links atamp does not check")
        for n, d, p in missed[:5]:
            listed.append(f"- {scene_json['label']}, configuration {n}: atamp says free, PyBullet finds "
                          f"{p} {d * 1e3:.2f} mm deep (a link atamp does not check)")
        print(f"Fetch {scene_json['label']}: atamp {scene_json['atamp_us']:.2f} µs a check; coal through "
              f"Pinocchio's computeCollisions {coal_us:.2f} µs (an empty call {overhead_us:.2f} µs); PyBullet "
              f"{bullet_us:.1f} µs ({calls} getClosestPoints calls a check, Python bound).\n")
    print("| scene | peer | configurations | disagreements outside the band | within the band |")
    print("|---|---|---|---|---|")
    for label, peer, count, disagreements, within in rows:
        print(f"| Fetch {label} | {peer} | {count} | {disagreements} | {within} |")
    print()
    for line in listed[:40]:
        print(line)
    if len(listed) > 40:
        print(f"- … and {len(listed) - 40} more")
    print()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", default="target/robot-bench/robot.json")
    parser.add_argument("--only", help="comma-separated sections: fk, ik, collision")
    parser.add_argument("--check", action="store_true",
                        help="exit with status 1 where forward kinematics differ by more than 1e-9 or a "
                             "collision verdict differs outside the band")
    arguments = parser.parse_args()
    with open(arguments.problems) as file:
        problems = json.load(file)
    wanted = set((arguments.only or "fk,ik,collision").split(","))
    arm = Arm(problems)
    with tempfile.TemporaryDirectory() as folder:
        if "fk" in wanted and "fk" in problems:
            forward_kinematics(arm, problems["fk"])
        if "ik" in wanted and "ik" in problems:
            inverse_kinematics(arm, problems["ik"], folder)
        if "collision" in wanted and "collision" in problems:
            collisions(arm, problems["collision"])
    if arguments.check:
        if FAILURES:
            print("agreement: failed:\n" + "\n".join(f"- {failure}" for failure in FAILURES))
            sys.exit(1)
        print("agreement: every check passed")


if __name__ == "__main__":
    main()
