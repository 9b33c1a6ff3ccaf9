#!/usr/bin/env python3
"""Compares atamp's expansions under any search string with Fast Downward's recorded ones.

A quick probe beside peer.py: it runs only atamp (`atamp plan --format json --search S`) on
every problem each tier's `fd-lama-first.tsv` records as solved, two at a time, and sets the
expansions beside that file's. Per tier it prints how many atamp solved within the limit, the
median and worst expansion ratio, how many of the problems FD solves in under 10,000 expansions
take atamp more than ten times as many, and the worst eight problems. FD's figures are those
of `lama-first`, so the ratios mean most for searches close to it. With `--beyond-fd` it also
runs the problems FD did not solve within its recorded limit and says which of them atamp
solves.

  python3 bench/classical/expansions.py [--atamp target/release/atamp] [--search lama-first]
        [--tier ipc] [--tier ipc-tier2] [--time-limit 20] [--beyond-fd]

The corpus is read from $ATAMP_BENCHMARKS (default ../shared/benchmarks beside the checkout).
"""

import argparse
import csv
import json
import os
import statistics
import subprocess
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def domain_file(folder, problem):
    for name in (f"{problem}-domain.pddl", f"domain-{problem}.pddl", "domain.pddl"):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


def expansions(atamp, search, limit, folder, problem):
    """atamp's expansions on a problem, or None when it finds no plan within `limit` seconds."""
    command = [atamp, "plan", "--format", "json", "--search", search, "--time-limit", str(limit),
               domain_file(folder, problem), os.path.join(folder, problem + ".pddl")]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=limit + 30)
        document = json.loads(done.stdout)
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        return None
    return document["statistics"]["expanded"] if document.get("exit_code") == 0 else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--atamp", default=os.path.join(ROOT, "target", "release", "atamp"))
    parser.add_argument("--search", default="lama-first")
    parser.add_argument("--tier", action="append", help="ipc, ipc-tier2, ipc-wide (default the first two)")
    parser.add_argument("--time-limit", type=float, default=20.0)
    parser.add_argument("--beyond-fd", action="store_true",
                        help="also run the problems FD did not solve, and list those atamp solves")
    args = parser.parse_args()
    corpus = os.environ.get("ATAMP_BENCHMARKS", os.path.join(ROOT, "..", "shared", "benchmarks"))
    tiers = args.tier or ["ipc", "ipc-tier2"]
    rows = []
    for tier in tiers:
        with open(os.path.join(corpus, tier, "fd-lama-first.tsv")) as table:
            for row in csv.DictReader(table, delimiter="\t"):
                if row["status"] == "solved":
                    rows.append((tier, row["domain"], row["problem"], int(row["expanded"])))
                elif args.beyond_fd:
                    rows.append((tier, row["domain"], row["problem"], None))

    def run(row):
        tier, domain, problem, _ = row
        return expansions(args.atamp, args.search, args.time_limit, os.path.join(corpus, tier, domain), problem)

    with ThreadPoolExecutor(2) as pool:
        ours = list(pool.map(run, rows))
    print(f"search: {args.search}")
    for tier in tiers:
        beyond = [(row, mine) for row, mine in zip(rows, ours) if row[0] == tier and row[3] is None]
        results = [(row, mine) for row, mine in zip(rows, ours) if row[0] == tier and row[3] is not None]
        ratios = [(mine / max(row[3], 1), row, mine) for row, mine in results if mine is not None]
        blown = [row for row, mine in results if row[3] < 10_000 and (mine is None or mine > 10 * row[3])]
        unsolved = [f"{row[1]}/{row[2]}" for row, mine in results if mine is None]
        print(f"{tier}: solved {len(ratios)} of {len(results)}; expansion ratio median "
              f"{statistics.median(r for r, _, _ in ratios):.3f}, worst {max(r for r, _, _ in ratios):.1f}; "
              f"FD under 10,000, atamp over 10x (or unsolved): {len(blown)}; unsolved {unsolved}")
        for ratio, row, mine in sorted(ratios, key=lambda r: -r[0])[:8]:
            print(f"  {ratio:8.2f}  {row[1]}/{row[2]}  FD {row[3]}  atamp {mine}")
        if beyond:
            solved = [f"{row[1]}/{row[2]} ({mine})" for row, mine in beyond if mine is not None]
            print(f"  of the {len(beyond)} FD did not solve, atamp solved {len(solved)}: {solved}")


if __name__ == "__main__":
    main()
