"""Sets spatial's criterion medians beside the Pinocchio harness's and writes OUT_JSON.

scripts/bench-compare passes $CARGO_TARGET_DIR/bench/pinocchio.json, $CARGO_TARGET_DIR/criterion
and $CARGO_TARGET_DIR/bench/compare.json (target/ when CARGO_TARGET_DIR is unset).

    python bench/merge.py PINOCCHIO_JSON CRITERION_DIR OUT_JSON

{"robot": {"algorithm": {"ours_ns": .., "pinocchio_ns": .., "ratio": ours / pinocchio}}}, and a
table per robot on stdout.
"""

import json
import sys
from pathlib import Path

ROBOTS = ["solo12", "hyq", "anymal_c", "talos", "vehicle"]
ALGORITHMS = ["fk", "rnea", "crba", "aba", "ccrba", "jacobians", "dccrba"]


def main(pinocchio_json, criterion_dir, out_json):
    pinocchio = json.loads(Path(pinocchio_json).read_text())
    compare = {}
    for robot in ROBOTS:
        compare[robot] = {}
        for algorithm in ALGORITHMS:
            estimates = Path(criterion_dir, robot, algorithm, "new", "estimates.json")
            ours = json.loads(estimates.read_text())["median"]["point_estimate"]
            theirs = pinocchio[robot][algorithm]
            compare[robot][algorithm] = {"ours_ns": ours, "pinocchio_ns": theirs, "ratio": ours / theirs}
    Path(out_json).write_text(json.dumps(compare, indent=2) + "\n")

    print("Median ns per call; ratio = ours / Pinocchio (below 1: we are faster).")
    for robot in ROBOTS:
        print(f"\n{robot}\n{'algorithm':<10} {'ours ns':>10} {'Pinocchio ns':>13} {'ratio':>7}")
        for algorithm, row in compare[robot].items():
            print(f"{algorithm:<10} {row['ours_ns']:>10.1f} {row['pinocchio_ns']:>13.1f} {row['ratio']:>7.3f}")
    print(f"\nwritten: {out_json}")


if __name__ == "__main__":
    main(*sys.argv[1:])
