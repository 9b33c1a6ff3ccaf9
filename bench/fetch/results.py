#!/usr/bin/env python3
"""Runs the Fetch demonstration with both planners and writes what they did.

The demonstration (section 5.3 of the paper): on `domains/fetch/demo.atamp`, load the table's red
and blue cylinders into the cabinet, then unload the two reds to the table. Myopic plans each
task alone; AntTAMP ranks each task's candidate plans by their cost plus the committed
estimator's (`domains/fetch/results/model.safetensors`, from `make fetch-model`) prediction of
the tasks to come. Both decide among 200 candidates a task, seed 7, as the cabinet's evaluation.

Each planner's run writes, under `domains/fetch/results/`, its ROS trajectories
(`PLANNER.json`), the 3-D viewer's page (`PLANNER.html`) and the scene after each task from
above (`PLANNER.svg`); then `domains/fetch/RESULTS.md` gathers the figures atamp printed.

    make fetch-results        # or: python3 bench/fetch/results.py [--candidates N]
"""

import argparse
import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "fetch"
RESULTS = DOMAIN / "results"
TASKS = ["(load (red blue))", "(unload (red))"]
PLANNERS = [("Myopic", "myopic", []), ("AntTAMP", "antamp", ["--anticipatory", "domains/fetch/results/model.safetensors"])]

TASK_LINE = re.compile(r"^(\(.*\)): cost ([0-9.]+), (\d+) steps")
EXECUTION_LINE = re.compile(r"^execution ([0-9.]+) s \((.*)\)$")
TOTAL_LINE = re.compile(r"^total cost over \d+ tasks: ([0-9.]+)$")


def run(atamp, slug, extra, candidates, seed):
    """One planner on the demo: its per-task costs, action counts, execution times and actions."""
    command = [
        str(atamp), "run", "domains/fetch", "--scene", "domains/fetch/demo.atamp",
        "--seed", str(seed), "--candidates", str(candidates),
        "--trajectory", f"domains/fetch/results/{slug}.json",
        "--render", f"domains/fetch/results/{slug}.html",
        "--render", f"domains/fetch/results/{slug}.svg",
    ]
    for task in TASKS:
        command += ["--task", task]
    command += extra
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"fetch-results: {' '.join(command)} failed:\n{done.stdout}{done.stderr}")
    tasks = []
    execution = None
    total = {}
    for line in done.stdout.splitlines():
        if m := TASK_LINE.match(line):
            tasks.append({"task": m.group(1), "cost": float(m.group(2)), "actions": int(m.group(3))})
        elif m := EXECUTION_LINE.match(line):
            total["execution"] = m.group(1)
            execution = [float(s) for s in m.group(2).split(" + ")]
        elif m := TOTAL_LINE.match(line):
            total["cost"] = m.group(1)
    if [t["task"] for t in tasks] != TASKS or execution is None or len(execution) != len(TASKS) or len(total) != 2:
        sys.exit(f"fetch-results: cannot read the outcome of {' '.join(command)}:\n{done.stdout}")
    trajectory = json.loads((RESULTS / f"{slug}.json").read_text())
    for task, seconds, timed in zip(tasks, execution, trajectory["tasks"]):
        task["execution"] = seconds
        task["steps"] = [a["action"] for a in timed["actions"]]
    return tasks, total


def row(name, tasks, total):
    """The totals over both tasks, as atamp printed them (not sums of the rounded per-task figures)."""
    actions = sum(t["actions"] for t in tasks)
    return f"| {name} | {actions} | {total['cost']} | {total['execution']} |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--atamp", default=str(ROOT / "target" / "release" / "atamp"))
    parser.add_argument("--candidates", type=int, default=200)
    parser.add_argument("--seed", type=int, default=7)
    arguments = parser.parse_args()
    RESULTS.mkdir(parents=True, exist_ok=True)
    outcomes = [(name, slug, *run(arguments.atamp, slug, extra, arguments.candidates, arguments.seed))
                for name, slug, extra in PLANNERS]

    command = "make fetch-results"
    if arguments.candidates != 200 or arguments.seed != 7:
        command = f"python3 bench/fetch/results.py --candidates {arguments.candidates} --seed {arguments.seed}"
    lines = [
        "# The Fetch demonstration: results",
        "",
        f"Written by `{command}`: `atamp run domains/fetch --scene domains/fetch/demo.atamp "
        f"--task \"{TASKS[0]}\" --task \"{TASKS[1]}\" --seed {arguments.seed} --candidates {arguments.candidates}`, "
        "as Myopic, then as AntTAMP with `--anticipatory domains/fetch/results/model.safetensors`. "
        "Actions are picks, moves and places; cost is 20 a pick or place and the metres the base "
        "drives; execution is the plans' motions timed under the URDF's joint velocity limits and "
        "the base limits of `book/src/reference/trajectories.md`. The paper's claim: AntTAMP takes "
        "fewer actions and less execution time over the two tasks.",
        "",
    ]
    summary = ["| planner | actions | cost | execution s |", "|---|---|---|---|"]
    summary += [row(name, tasks, total) for name, _, tasks, total in outcomes]
    lines += summary
    for i, task in enumerate(TASKS):
        lines += ["", f"## Task {i + 1}: `{task}`", "", "| planner | actions | cost | execution s | plan |", "|---|---|---|---|---|"]
        for name, _, tasks, _ in outcomes:
            t = tasks[i]
            plan = " ".join(f"`{s}`" for s in t["steps"])
            lines.append(f"| {name} | {t['actions']} | {t['cost']:.2f} | {t['execution']:.1f} | {plan} |")
    lines += ["", "## The scene after each task", ""]
    lines += ["From above, each task's panel the scene after it, the items it moved outlined where they "
              "stood before it, the furniture seen from the room below.", ""]
    for name, slug, _, _ in outcomes:
        lines += [f"{name}:", "", f"![{name}: the scene after each task](results/{slug}.svg)", ""]
    lines += [
        "The plans play in 3-D in `results/myopic.html` and `results/antamp.html` (open them in a "
        "browser; they need nothing beside them), and replay on a robot from `results/myopic.json` "
        "and `results/antamp.json` (ROS `JointTrajectory` and `Path` messages).",
        "",
    ]
    (DOMAIN / "RESULTS.md").write_text("\n".join(lines))
    print("\n".join(summary))
    print(f"wrote {DOMAIN / 'RESULTS.md'} and {RESULTS}/{{myopic,antamp}}.{{json,html,svg}}")


if __name__ == "__main__":
    main()
