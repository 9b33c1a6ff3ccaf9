#!/usr/bin/env python3
"""Runs atamp and Fast Downward side by side on the IPC corpus and prints a table per problem.

For each problem, atamp and FD run one after the other (interleaved, so machine load hits both
alike), each as a whole process under the same wall-clock limit. Both plans are checked with
VAL when it is given. Prints one row per problem (solved, cost, expansions, wall time and
landmark count for both, and the ratios), then a summary per tier: coverage (solved or proved
unsolvable), median and worst expansion ratio, the problems FD solves in under 10,000 expansions
that take atamp more than ten times as many, median wall-time ratio, median cost ratio, and on
how many problems atamp finds at least as many landmarks as FD, counting all of FD's and only
those on the task's own atoms (FD's are dumped by a run of their own; atamp's count comes from
`atamp check --stats`, run apart from the timed run).

A run that hits its limit is killed with every process it started (FD's driver starts the search
as a child of its own, which would otherwise go on running and load the machine for the rest of
the bench). With `--tsv` each row is appended as soon as it is measured; `--resume` reads that
file first and measures only the problems it lacks, so a long run (the wide tier takes about two
hours) that is killed loses nothing but the problem it was on.

  python3 bench/classical/peer.py --fd FAST_DOWNWARD_PY [--val VALIDATE] [--config lama-first|lmcut]
        [--tier ipc] [--tier ipc-tier2] [--tier ipc-wide] [--time-limit 60] [--domain NAME]
        [--tsv OUT.tsv [--resume]]

The corpus is read from $ATAMP_BENCHMARKS (default ../shared/benchmarks beside the checkout).
"""

import argparse
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

CONFIGS = {
    # name: (atamp --search, FD arguments after the input files or before them)
    "lama-first": ("lama-first", ["--alias", "lama-first"], []),
    "lmcut": ("astar(lmcut())", [], ["--search", "astar(lmcut())"]),
}


# The limit on the untimed helper runs: VAL, `atamp check --stats` and FD's landmark dump.
HELPER_LIMIT = 300


def run_timed(command, cwd, limit):
    """Runs `command`, returning (exit code, wall seconds, stdout, stderr). At `limit` it kills the
    command's whole process group, children included, and the exit code is 124; what it printed
    until then is kept."""
    start = time.monotonic()
    process = subprocess.Popen(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, start_new_session=True)
    try:
        out, err = process.communicate(timeout=limit)
        code = process.returncode
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        code = 124
    finally:
        # A child that outlived a finished parent is killed too.
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return code, time.monotonic() - start, out, err


def validate(val, domain, problem, plan_path):
    """VAL's verdict and plan value, or ('-', None) without VAL; a VAL run past the helper
    limit counts as a rejection."""
    if not val or not os.path.exists(plan_path):
        return "-", None
    code, _, out, err = run_timed([val, domain, problem, plan_path], None, HELPER_LIMIT)
    if re.search(r"Problem in (domain|problem) definition", out + err):
        # VAL cannot read the task at all (data-network's domain, for one): no verdict.
        return "unread", None
    value = re.search(r"Final value: (\S+)", out)
    return ("yes" if code == 0 else "no"), (float(value.group(1)) if value else None)


def plan_cost(plan_path):
    """The `; cost = N` of a plan file."""
    if not os.path.exists(plan_path):
        return None
    match = re.search(r"; cost = (\S+)", open(plan_path).read())
    return float(match.group(1)) if match else None


def run_atamp(binary, search, domain, problem, limit, val):
    with tempfile.TemporaryDirectory() as work:
        plan = os.path.join(work, "plan")
        command = [binary, "plan", domain, problem, "--search", search, "--plan-file", plan,
                   "--time-limit", str(limit), "--format", "json"]
        code, wall, out, _ = run_timed(command, work, limit + 5)
        expanded = re.search(r'"expanded": (\d+)', out)
        valid, _ = validate(val, domain, problem, plan)
        # atamp's exit codes 10 and 11: unsolvable before search, every reachable state expanded.
        return {"solved": code == 0, "code": code, "cost": plan_cost(plan), "wall": wall,
                "expanded": int(expanded.group(1)) if expanded else None, "valid": valid,
                "unsolvable": code in (10, 11)}


def atamp_landmarks(binary, domain, problem):
    """The landmark count `atamp check --stats` prints (untimed: a run of its own)."""
    _, _, out, _ = run_timed([binary, "check", "--stats", domain, problem], None, HELPER_LIMIT)
    match = re.search(r"^  (\d+) landmarks? ", out, re.MULTILINE)
    return int(match.group(1)) if match else None


def fd_landmark_atoms(fd, domain, problem):
    """FD's lama-first landmark graph, dumped by a run of its own (untimed, the search cut at 5 s
    after the graph is built): the number of landmarks, and of those on atoms of the PDDL task,
    leaving out the ones on the axiom atoms (`new-axiom@N`) FD's translator makes of quantified
    and disjunctive conditions, which atamp's grounding keeps as conditions."""
    with tempfile.TemporaryDirectory() as work:
        command = [sys.executable if fd.endswith(".py") else fd] + ([fd] if fd.endswith(".py") else [])
        command += ["--search-time-limit", "5", domain, problem, "--search",
                    "eager_greedy([landmark_sum(lm_reasonable_orders_hps(lm_rhw(verbosity=debug)),pref=false)])"]
        _, _, out, _ = run_timed(command, work, HELPER_LIMIT)
    nodes = re.findall(r'^\s*lm\d+ \[label="([^"]*)"', out, re.MULTILINE)
    if not nodes:
        return None
    return sum("new-axiom@" not in label for label in nodes)


def run_fd(fd, config, domain, problem, limit, val):
    _, before, after = CONFIGS[config]
    with tempfile.TemporaryDirectory() as work:
        plan = os.path.join(work, "plan")
        command = [sys.executable if fd.endswith(".py") else fd] + ([fd] if fd.endswith(".py") else [])
        command += ["--plan-file", plan] + before + [domain, problem] + after
        code, wall, out, _ = run_timed(command, work, limit)
        expanded = re.findall(r"Expanded (\d+) state", out)
        landmarks = re.findall(r"Discovered (\d+) landmarks", out)
        unsupported = code == 34 or "not supported" in out
        valid, _ = validate(val, domain, problem, plan)
        # FD's exit codes 10 and 11: unsolvable found by the translator, or by a complete search.
        return {"solved": code == 0 and os.path.exists(plan), "code": code, "cost": plan_cost(plan),
                "wall": wall, "expanded": int(expanded[-1]) if expanded else None, "valid": valid,
                "unsupported": unsupported, "unsolvable": code in (10, 11),
                "landmarks": int(landmarks[-1]) if landmarks else None}


def problems(corpus, tiers, only):
    for tier in tiers:
        base = os.path.join(corpus, tier)
        for domain in sorted(os.listdir(base)):
            folder = os.path.join(base, domain)
            if not os.path.isdir(folder) or (only and domain not in only):
                continue
            names = sorted(f for f in os.listdir(folder) if re.fullmatch(r"[pqw]\d+\.pddl", f))
            for name in names:
                yield tier, domain, os.path.join(folder, "domain.pddl"), os.path.join(folder, name)


def fmt(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}f}" if value != int(value) or digits else str(int(value))
    return str(value)


HEADER = ["tier", "domain", "problem", "atamp", "cost", "expanded", "wall_s", "val",
          "fd", "fd_cost", "fd_expanded", "fd_wall_s", "fd_val", "landmarks", "fd_landmarks",
          "fd_pddl_landmarks", "wall_ratio", "cost_ratio", "exp_ratio"]


def measure(args, search, tier, domain, domain_path, problem_path):
    """One problem's row: atamp's run, then FD's, then both landmark counts."""
    ours = run_atamp(args.atamp, search, domain_path, problem_path, args.time_limit, args.val)
    ours["landmarks"] = atamp_landmarks(args.atamp, domain_path, problem_path)
    theirs = run_fd(args.fd, args.config, domain_path, problem_path, args.time_limit, args.val)
    theirs["pddl_landmarks"] = fd_landmark_atoms(args.fd, domain_path, problem_path)
    both = ours["solved"] and theirs["solved"]
    wall_ratio = ours["wall"] / theirs["wall"] if both else None
    cost_ratio = ours["cost"] / theirs["cost"] if both and theirs["cost"] else None
    exp_ratio = (ours["expanded"] / theirs["expanded"]
                 if both and ours["expanded"] is not None and theirs["expanded"] else None)
    fd_status = "unsupported" if theirs.get("unsupported") else ("solved" if theirs["solved"] else f"rc{theirs['code']}")
    return [tier, domain, os.path.basename(problem_path)[:-5],
            "solved" if ours["solved"] else f"rc{ours['code']}", fmt(ours["cost"], 0), fmt(ours["expanded"]),
            fmt(ours["wall"]), ours["valid"], fd_status, fmt(theirs["cost"], 0), fmt(theirs["expanded"]),
            fmt(theirs["wall"]), theirs["valid"], fmt(ours["landmarks"]), fmt(theirs["landmarks"]),
            fmt(theirs["pddl_landmarks"]), fmt(wall_ratio), fmt(cost_ratio), fmt(exp_ratio)]


def record(row):
    """What the summary reads of a row, measured now or read back from the TSV."""
    cells = dict(zip(HEADER, row))

    def number(key):
        return None if cells[key] == "-" else float(cells[key])

    # Exit codes 10 and 11, for both planners: proved unsolvable.
    return {"tier": cells["tier"], "name": f"{cells['domain']}/{cells['problem']}",
            "solved": cells["atamp"] == "solved",
            "unsolvable": cells["atamp"] in ("rc10", "rc11"), "valid": cells["val"],
            "wall": number("wall_s"), "landmarks": number("landmarks"),
            "fd": cells["fd"], "fd_solved": cells["fd"] == "solved", "fd_valid": cells["fd_val"],
            "fd_unsolvable": cells["fd"] in ("rc10", "rc11"), "fd_expanded": number("fd_expanded"),
            "fd_wall": number("fd_wall_s"), "fd_landmarks": number("fd_landmarks"),
            "fd_pddl_landmarks": number("fd_pddl_landmarks"), "wall_ratio": number("wall_ratio"),
            "cost_ratio": number("cost_ratio"), "exp_ratio": number("exp_ratio")}


def read_rows(path):
    """The rows of an earlier run's TSV, by (tier, domain, problem)."""
    if not os.path.exists(path):
        return {}
    rows = [line.rstrip("\n").split("\t") for line in open(path) if line.strip()]
    return {tuple(row[:3]): row for row in rows if len(row) == len(HEADER)}


def landmark_pairs(rows, fd_count):
    """(atamp's landmark count, FD's `fd_count`) of every row that has both."""
    return [(r["landmarks"], r[fd_count]) for r in rows
            if r["landmarks"] is not None and r[fd_count] is not None]


def summarise(tier, rows, config):
    """The tier's summary lines, from its records."""
    ours_solved = sum(r["solved"] for r in rows)
    fd_solved = sum(r["fd_solved"] for r in rows)
    ours_covered = sum(r["solved"] or r["unsolvable"] for r in rows)
    fd_covered = sum(r["fd_solved"] or r["fd_unsolvable"] for r in rows)
    invalid = sum(r["valid"] == "no" for r in rows)
    # Where VAL rejects FD's plan as well, the fault is more likely VAL's reading of the task.
    both_invalid = sum(r["valid"] == "no" and r["fd_valid"] == "no" for r in rows)
    walls = [r["wall_ratio"] for r in rows if r["wall_ratio"] is not None]
    costs = [r["cost_ratio"] for r in rows if r["cost_ratio"] is not None]
    print(f"{tier}: coverage (solved or proved unsolvable) atamp {ours_covered}/{len(rows)}, "
          f"FD {fd_covered}/{len(rows)}; solved atamp {ours_solved}, FD {fd_solved}; "
          f"VAL rejected {invalid} of atamp's plans ({both_invalid} of them FD's too)")
    ours_only = [r["name"] for r in rows if (r["solved"] or r["unsolvable"]) and not (r["fd_solved"] or r["fd_unsolvable"])]
    theirs_only = [r["name"] for r in rows if (r["fd_solved"] or r["fd_unsolvable"]) and not (r["solved"] or r["unsolvable"])]
    if theirs_only:
        print(f"  covered by FD only: {', '.join(theirs_only)}")
    if ours_only:
        print(f"  covered by atamp only: {', '.join(ours_only)}")
    exps = [r["exp_ratio"] for r in rows if r["exp_ratio"] is not None]
    if exps:
        print(f"  expansion ratio atamp/FD: median {statistics.median(exps):.3f}, worst {max(exps):.3f} "
              f"over {len(exps)} problems")
    small = [r for r in rows if r["fd_solved"] and r["fd_expanded"] is not None and r["fd_expanded"] < 10_000]
    blown = [r for r in small if not r["solved"] or (r["exp_ratio"] is not None and r["exp_ratio"] > 10)]
    print(f"  FD solves {len(small)} in under 10,000 expansions; atamp takes over 10x as many "
          f"(or fails) on {len(blown)}")
    counted = landmark_pairs(rows, "fd_landmarks")
    if counted:
        as_many = sum(ours >= theirs for ours, theirs in counted)
        print(f"  landmarks: atamp finds at least as many as FD on {as_many} of {len(counted)} problems "
              f"(median atamp {statistics.median(o for o, _ in counted):g}, "
              f"FD {statistics.median(t for _, t in counted):g})")
    on_atoms = landmark_pairs(rows, "fd_pddl_landmarks")
    if on_atoms:
        as_many = sum(ours >= theirs for ours, theirs in on_atoms)
        print(f"  landmarks on the task's own atoms (FD's translator's new-axiom@N left out): atamp "
              f"finds at least as many on {as_many} of {len(on_atoms)} problems")
    if walls:
        print(f"  median wall ratio atamp/FD {statistics.median(walls):.3f} over {len(walls)} problems "
              f"(atamp median {statistics.median(r['wall'] for r in rows if r['wall_ratio']):.3f} s, "
              f"FD {statistics.median(r['fd_wall'] for r in rows if r['wall_ratio']):.3f} s)")
    if costs:
        better = sum(c < 1 for c in costs)
        worse = sum(c > 1 for c in costs)
        print(f"  median cost ratio {statistics.median(costs):.3f}; cheaper on {better}, dearer on {worse}")
    if config == "lmcut":
        exps = [r["exp_ratio"] for r in rows if r["exp_ratio"] is not None and r["fd"] == "solved"]
        differs = [r for r in rows if r["fd"] == "solved" and r["solved"] and r["cost_ratio"] != 1.0]
        print(f"  optimal cost differs from FD's LM-cut on {len(differs)} problems; "
              f"FD solved {sum(r['fd'] == 'solved' for r in rows)}, atamp solved "
              f"{sum(r['fd'] == 'solved' and r['solved'] for r in rows)} of those")
        if exps:
            print(f"  expansions ratio (LM-cut rows): median {statistics.median(exps):.3f}, "
                  f"max {max(exps):.3f} over {len(exps)} problems")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fd", required=True, help="fast-downward.py (or a driver binary)")
    parser.add_argument("--val", help="VAL's Validate binary")
    parser.add_argument("--atamp", default=os.path.join(ROOT, "target", "release", "atamp"))
    parser.add_argument("--config", choices=sorted(CONFIGS), default="lama-first")
    parser.add_argument("--tier", action="append", help="ipc, ipc-tier2, ipc-wide (default all three)")
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--domain", action="append", help="only these domain folders")
    parser.add_argument("--tsv", help="also write the rows here, each as soon as it is measured")
    parser.add_argument("--resume", action="store_true",
                        help="take the rows already in --tsv as measured and run only the others")
    args = parser.parse_args()
    if args.resume and not args.tsv:
        parser.error("--resume needs --tsv, the file of the run to resume")
    corpus = os.environ.get("ATAMP_BENCHMARKS", os.path.join(ROOT, "..", "shared", "benchmarks"))
    tiers = args.tier or ["ipc", "ipc-tier2", "ipc-wide"]
    search = CONFIGS[args.config][0]
    earlier = read_rows(args.tsv) if args.resume else {}

    records = []
    print("| " + " | ".join(HEADER) + " |")
    print("|" + "---|" * len(HEADER))
    for tier, domain, domain_path, problem_path in problems(corpus, tiers, args.domain):
        key = (tier, domain, os.path.basename(problem_path)[:-5])
        row = earlier.get(key)
        if row is None:
            row = measure(args, search, tier, domain, domain_path, problem_path)
            if args.tsv:
                with open(args.tsv, "a") as out:
                    out.write("\t".join(row) + "\n")
        records.append(record(row))
        print("| " + " | ".join(row) + " |", flush=True)

    print()
    for tier in tiers:
        tier_rows = [r for r in records if r["tier"] == tier]
        if tier_rows:
            summarise(tier, tier_rows, args.config)


if __name__ == "__main__":
    main()
