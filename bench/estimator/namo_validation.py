#!/usr/bin/env python3
"""Chooses NAMO's featurisation on validation scenes, and writes what each choice measured.

The evaluation must not choose its own settings, so every variant here is trained and measured
on a dataset of its own: `atamp datagen` with seed 1 (scene seeds derive_seed(1, 2i)), disjoint
from the reproduction's dataset (seed 0: derive_seed(0, 2i)) and from its trials (scene seeds
1000000 + t). Each variant is the shipped domain with one featurisation in place of
`namo-graph`; each is trained as `atamp eval` trains (10 epochs, seed 0, the defaults otherwise)
and read back from its model file's training record: the held-out MAE of the best epoch (the
one kept) and of the last, and the kept epoch's pairwise order accuracy.

Writes `domains/namo/results/validation.md`, which `atamp eval` includes in RESULTS.md.

    make namo-validation        # or: python3 bench/estimator/namo_validation.py [--states N]
"""

import argparse
import json
import pathlib
import re
import statistics
import struct
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
ATAMP = ROOT / "target" / "release" / "atamp"
DOMAIN = ROOT / "domains" / "namo" / "namo.atamp"
OUT = ROOT / "domains" / "namo" / "results" / "validation.md"
SEED = 1

EDGES = """  (:edges (?x ?y - body)
    (std/distance ?x ?y)
    (std/count-between ?x ?y movable :clearance 0.35))"""

# (name, what it is, the node features): the paper's, then one change at a time.
VARIANTS = [
    ("paper", "the paper's: type, pose (x, y, raw yaw), distance to the robot",
     ["(std/one-hot-type ?x)", "(std/pose ?x)", "(std/distance ?x robot)"]),
    ("heading", "raw yaw replaced by a heading with the square's symmetry (cos 4θ, sin 4θ)",
     ["(std/one-hot-type ?x)", "(std/position ?x)", "(std/heading ?x :symmetry 4)",
      "(std/distance ?x robot)"]),
    ("corridor", "heading, and the blocks in the straight corridor from the robot (no route search)",
     ["(std/one-hot-type ?x)", "(std/position ?x)", "(std/heading ?x :symmetry 4)",
      "(std/distance ?x robot)", "(std/count-between ?x robot movable :clearance 0.35)"]),
    ("crossings", "heading, and the blocks a route from the robot must pass (std/crossings): shipped",
     ["(std/one-hot-type ?x)", "(std/position ?x)", "(std/heading ?x :symmetry 4)",
      "(std/distance ?x robot)", "(std/crossings ?x robot)"]),
]


def run(*arguments):
    print("+", " ".join(str(a) for a in arguments), file=sys.stderr, flush=True)
    subprocess.run([str(a) for a in arguments], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)


def header(model):
    data = model.read_bytes()
    (length,) = struct.unpack("<Q", data[:8])
    return json.loads(json.loads(data[8:8 + length])["__metadata__"]["atamp_estimator"])


def order_accuracy(training):
    """The pairwise order accuracy the training record holds for the kept epoch, if any."""
    order = (training["report"].get("held_out") or {}).get("order") or {}
    return order.get("accuracy")


def labels(data):
    values = []
    for part in sorted(data.glob("part-*.ron")):
        values += [float(v) for v in re.findall(r"v_ap: ([0-9.eE+-]+)", part.read_text())]
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=3000)
    parser.add_argument("--work", type=pathlib.Path, default=ROOT / "target" / "namo-validation")
    args = parser.parse_args()
    work = args.work
    data = work / f"data-{args.states}"
    work.mkdir(parents=True, exist_ok=True)
    run(ATAMP, "datagen", "domains/namo", "--states", args.states, "--seed", SEED, "--out", data)
    text = DOMAIN.read_text()
    shipped = text.index("(define (features namo-graph)")
    rows = []
    for name, what, nodes in VARIANTS:
        body = "\n".join(f"    {n}" for n in nodes)
        variant = text[:shipped] + f"(define (features namo-graph)\n  (:domain namo)\n  (:nodes (?x - body)\n{body})\n{EDGES})\n"
        folder = work / name
        folder.mkdir(exist_ok=True)
        (folder / f"{name}.atamp").write_text(variant)
        model = folder / "model.safetensors"
        run(ATAMP, "train", data, "--domain", folder / f"{name}.atamp", "--epochs", 10, "--seed", 0,
            "--out", model)
        training = header(model)["training"]
        errors = [e["held_out_mae"] for e in training["report"]["epochs"] if e.get("held_out_mae") is not None]
        pairwise = order_accuracy(training)
        rows.append((name, what, min(errors), errors[-1], pairwise))
    values = labels(data)
    median = statistics.median(values)
    constant = sum(abs(v - median) for v in values) / len(values)
    lines = [
        f"Measured by `make namo-validation` on {len(values)} validation states (`atamp datagen --seed {SEED}`: "
        "scene seeds derive_seed(1, 2i), disjoint from the dataset's derive_seed(0, 2i) and the trials' "
        "1000000 + t), each variant trained as the evaluation trains (10 epochs, seed 0) and measured on "
        "its held-out tenth. The median label as a constant scores an MAE of "
        f"{constant:.1f} on these states.",
        "",
        "| node features | best held-out MAE | last epoch's | pairwise order accuracy |",
        "|---|---|---|---|",
    ]
    for name, what, best, last, pairwise in rows:
        accuracy = "—" if pairwise is None else f"{pairwise:.3f}"
        lines.append(f"| `{name}`: {what} | {best:.1f} | {last:.1f} | {accuracy} |")
    OUT.write_text("\n".join(lines) + "\n")
    print(OUT.read_text())


if __name__ == "__main__":
    main()
