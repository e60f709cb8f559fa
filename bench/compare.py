"""Times spatial against Pinocchio interleaved, so that the machine's drift cancels out of the
ratios, and writes OUT_JSON and a table per robot. scripts/bench-compare runs it:

    python bench/compare.py HARNESS OURS STATES_DIR OUT_JSON [CELL ...]

HARNESS (bench/pinocchio/harness.cpp, given STATES_DIR) and OURS (spatial/benches/interleaved.rs,
given `serve`) are timing servers: `time <robot> <algorithm> <calls>` on stdin, the mean CPU ns
per call on stdout. In each of R rounds, for every cell (robot, algorithm), the two sides take turns
batch by batch, the side that starts alternating between rounds; the round's ratio is the median
of our batches over the median of theirs. Each cell reports the median ratio over the rounds with
its quartiles and extremes, and each side's median ns. CELL arguments (regular expressions on
`robot/algorithm`, as `talos/aba$`) time only the matching cells and keep the others from the
last OUT_JSON.

BENCH_QUICK=1: fewer, shorter rounds. BENCH_ROUNDS=N: N rounds.
"""

import json
import math
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROBOTS = ["solo12", "hyq", "anymal_c", "talos", "vehicle"]
ALGORITHMS = ["fk", "rnea", "crba", "aba", "ccrba", "jacobians", "dccrba",
              "rnea_derivatives", "aba_derivatives", "centroidal_derivatives"]
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
ROUNDS = int(os.environ.get("BENCH_ROUNDS") or (5 if QUICK else 15))
BATCHES = 3 if QUICK else 5  # per side, per cell and round
BATCH_NS = 2e6 if QUICK else 10e6  # the aimed length of one batch (10 ms)


class Server:
    """One side's timing server, started once, with the algorithms its `ready` line names."""

    def __init__(self, name, command):
        self.name = name
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        ready = self.process.stdout.readline().split()
        if ready[:1] != ["ready"]:
            sys.exit(f"{name} ({command[0]}) did not start: {' '.join(ready) or 'no ready line'}")
        self.algorithms = set(ready[1:])

    def time(self, robot, algorithm, calls):
        self.process.stdin.write(f"time {robot} {algorithm} {calls}\n")
        self.process.stdin.flush()
        answer = self.process.stdout.readline()
        try:
            return float(answer)
        except ValueError:
            sys.exit(f"{self.name}, time {robot} {algorithm} {calls}: {answer.strip() or 'no answer (it died)'}")


def spread(values):
    """The median, quartiles and extremes of one cell's per-round ratios."""
    q1, median, q3 = statistics.quantiles(values, n=4, method="inclusive") if len(values) > 1 else values * 3
    figures = {"ratio": median, "ratio_q1": q1, "ratio_q3": q3, "ratio_min": min(values), "ratio_max": max(values)}
    return {key: round(value, 4) for key, value in figures.items()}


def main(harness, ours, states_dir, out_json, *patterns):
    start = time.monotonic()
    servers = {"pinocchio": Server("Pinocchio", [harness, states_dir]), "ours": Server("ours", [ours, "serve"])}
    both = servers["pinocchio"].algorithms & servers["ours"].algorithms
    for algorithm in ALGORITHMS:
        for server in servers.values():
            if algorithm not in server.algorithms:
                print(f"left out: {algorithm} ({server.name} has none)", file=sys.stderr)
    cells = [(robot, algorithm) for robot in ROBOTS for algorithm in ALGORITHMS if algorithm in both
             and (not patterns or any(re.search(p, f"{robot}/{algorithm}") for p in patterns))]
    if not cells:
        sys.exit(f"no cell matches {' '.join(patterns)}")

    # One batch's calls per cell, the same on both sides: about BATCH_NS, whole passes over the states.
    calls = {}
    for robot, algorithm in cells:
        count = int(Path(states_dir, f"{robot}.txt").read_text().split(maxsplit=4)[3])
        ns = statistics.mean(s.time(robot, algorithm, count) for s in servers.values())
        calls[robot, algorithm] = count * max(1, math.ceil(BATCH_NS / ns / count))

    ns = {(cell, side): [] for cell in cells for side in servers}  # per round, the median of the batches
    print(f"{ROUNDS} rounds of {len(cells)} cells, {BATCHES} batches of about {BATCH_NS / 1e6:g} ms a side",
          file=sys.stderr)
    for number in range(ROUNDS):
        round_start = time.monotonic()
        order = ["pinocchio", "ours"] if number % 2 == 0 else ["ours", "pinocchio"]
        for cell in cells:
            batches = {side: [] for side in order}
            for _ in range(BATCHES):
                for side in order:
                    batches[side].append(servers[side].time(*cell, calls[cell]))
            for side in order:
                ns[cell, side].append(statistics.median(batches[side]))
        print(f"round {number + 1}/{ROUNDS} ({servers[order[0]].name} first): "
              f"{time.monotonic() - round_start:.1f} s", file=sys.stderr)
    for server in servers.values():
        server.process.stdin.close()
        server.process.wait()

    # With CELL arguments, the other cells come from the last run.
    earlier = json.loads(Path(out_json).read_text()) if patterns and Path(out_json).exists() else {}
    for robot, algorithm in cells:
        ours_ns, theirs_ns = ns[(robot, algorithm), "ours"], ns[(robot, algorithm), "pinocchio"]
        row = {"ours_ns": round(statistics.median(ours_ns), 1), "pinocchio_ns": round(statistics.median(theirs_ns), 1)}
        row |= spread([o / p for o, p in zip(ours_ns, theirs_ns)])
        row |= {"rounds": ROUNDS, "batches": BATCHES, "calls": calls[robot, algorithm]}
        earlier.setdefault(robot, {})[algorithm] = row
    compare = {robot: {a: earlier[robot][a] for a in ALGORITHMS if "ratio_q1" in earlier[robot].get(a, {})}
               for robot in ROBOTS if robot in earlier}
    Path(out_json).write_text(json.dumps(compare, indent=2) + "\n")

    print("ratio = ours / Pinocchio within a round (below 1: we are faster): its median over the rounds,\n"
          "[q1, q3] its quartiles and min-max its extremes; ns: each side's median CPU time per call.")
    for robot, rows in compare.items():
        print(f"\n{robot}\n{'algorithm':<23} {'ours ns':>9} {'Pinocchio ns':>12} {'ratio':>6}  "
              f"{'[q1, q3]':<14}  min-max")
        for algorithm, r in rows.items():
            print(f"{algorithm:<23} {r['ours_ns']:>9.1f} {r['pinocchio_ns']:>12.1f} {r['ratio']:>6.3f}  "
                  f"[{r['ratio_q1']:.3f}, {r['ratio_q3']:.3f}]  {r['ratio_min']:.3f}-{r['ratio_max']:.3f}"
                  f"{'' if (robot, algorithm) in cells else '  (earlier run)'}")
    print(f"\nwritten: {out_json}, after {time.monotonic() - start:.0f} s of timing")


if __name__ == "__main__":
    main(*sys.argv[1:])
