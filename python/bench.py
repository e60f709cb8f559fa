"""spatial_rs against Pinocchio's Python bindings, on the same random states.

Per call: spatial_rs.rnea/aba/crba against pin.rnea/aba/crba on solo12 and Talos (free-flyer),
each the best of REPEATS loops over STATES states. Batch: ABA on 4096 HyQ states by
spatial_rs.batch.aba against a Python loop over pin.aba and against pin.abaInParallel, each
with every core. Prints a markdown table; ratios are spatial_rs time / Pinocchio time (below 1:
spatial_rs is faster).

    target/python-venv/bin/python python/bench.py
"""

import os
import pathlib
import time

import numpy as np
import pinocchio as pin

import spatial_rs as sr
import spatial_rs.batch

REPO = pathlib.Path(__file__).resolve().parents[1]
ROBOTS_DIR = pathlib.Path(pin.__file__).resolve().parents[4] / "share/example-robot-data/robots"
SINGLE = {
    "solo12": REPO / "oracle-tests/urdf/solo12.urdf",
    "talos": ROBOTS_DIR / "talos_data/robots/talos_full_v2.urdf",
}
HYQ = REPO / "oracle-tests/urdf/hyq.urdf"
STATES, REPEATS, BATCH = 200, 15, 4096
SEED = 1


def states(model, count, seed):
    """`count` random (q, v, a, tau) of a Pinocchio model, the free-flyer translation in [-1, 1]."""
    pin.seed(seed)
    rng = np.random.default_rng(seed)
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    lower[:3], upper[:3] = -1.0, 1.0
    lower, upper = np.maximum(lower, -np.pi), np.minimum(upper, np.pi)
    data = model.createData()
    out = []
    for _ in range(count):
        q = pin.randomConfiguration(model, lower, upper)
        v, a = rng.standard_normal(model.nv), rng.standard_normal(model.nv)
        out.append((q, v, a, pin.rnea(model, data, q, v, a)))
    return out


def best(run, calls):
    """Best time per call (us) of `run()` making `calls` calls, over REPEATS runs."""
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times) / calls * 1e6


def per_call(name, urdf):
    """Rows (robot, function, ours us, pin us, ratio) for rnea, aba and crba."""
    theirs = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    ours = sr.Model.from_urdf(str(urdf))
    pdata, data = theirs.createData(), ours.create_data()
    s = states(theirs, STATES, SEED)
    calls = {
        "rnea": (lambda: [sr.rnea(ours, data, q, v, a) for q, v, a, _ in s],
                 lambda: [pin.rnea(theirs, pdata, q, v, a) for q, v, a, _ in s]),
        "aba": (lambda: [sr.aba(ours, data, q, v, t) for q, v, _, t in s],
                lambda: [pin.aba(theirs, pdata, q, v, t) for q, v, _, t in s]),
        "crba": (lambda: [sr.crba(ours, data, q) for q, *_ in s],
                 lambda: [pin.crba(theirs, pdata, q) for q, *_ in s]),
    }
    rows = []
    for function, (mine, reference) in calls.items():
        t_ours, t_pin = best(mine, len(s)), best(reference, len(s))
        rows.append((f"{name} (nv={theirs.nv})", function, t_ours, t_pin, t_ours / t_pin))
    return rows


def batch_aba(cores):
    """Rows for ABA on BATCH HyQ states: the batch call, a Python loop over pin.aba, and
    pin.abaInParallel, all on `cores` threads where they can use them."""
    theirs = pin.buildModelFromUrdf(str(HYQ), pin.JointModelFreeFlyer())
    ours = sr.Model.from_urdf(str(HYQ))
    s = states(theirs, BATCH, SEED)
    Q, V, TAU = (np.ascontiguousarray([x[k] for x in s]) for k in (0, 1, 3))
    pdata = theirs.createData()
    t_batch = best(lambda: sr.batch.aba(ours, Q, V, TAU, threads=cores), BATCH)
    t_loop = best(lambda: [pin.aba(theirs, pdata, q, v, t) for q, v, t in zip(Q, V, TAU)], BATCH)
    rows = [(f"hyq, {BATCH} states", f"batch.aba, {cores} threads / loop over pin.aba",
             t_batch, t_loop, t_batch / t_loop)]
    if hasattr(pin, "abaInParallel"):
        pool = pin.ModelPool(theirs, cores)
        QT, VT, TAUT = (np.asfortranarray(x.T) for x in (Q, V, TAU))
        ddq = np.asfortranarray(np.zeros((theirs.nv, BATCH)))
        t_par = best(lambda: pin.abaInParallel(cores, pool, QT, VT, TAUT, ddq), BATCH)
        assert np.allclose(ddq.T, sr.batch.aba(ours, Q, V, TAU), rtol=1e-6, atol=1e-6)
        rows.append((f"hyq, {BATCH} states", f"batch.aba, {cores} threads / pin.abaInParallel",
                     t_batch, t_par, t_batch / t_par))
    return rows


def main():
    cores = os.cpu_count()
    rows = [r for name, urdf in SINGLE.items() for r in per_call(name, urdf)]
    rows += batch_aba(cores)
    print(f"{cores} cores; best of {REPEATS}; time per state in us\n")
    print("| robot | call | spatial_rs (us) | pin (us) | ratio |")
    print("| --- | --- | ---: | ---: | ---: |")
    for robot, call, ours, theirs, ratio in rows:
        print(f"| {robot} | {call} | {ours:.2f} | {theirs:.2f} | {ratio:.2f} |")


if __name__ == "__main__":
    main()
