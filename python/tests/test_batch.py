"""spatial_rs.batch against the single-state functions: the same numbers, whatever the number
of threads, and the GIL released while Rust works."""

import threading
import time

import numpy as np
import pytest

import spatial_rs as sr
import spatial_rs.batch
from conftest import REPO

THREADS = [None, 1, 2, 3]


def stacked(robot, key):
    return np.array([s[key] for s in robot.states])


@pytest.mark.parametrize("threads", THREADS)
def test_batch_equals_single(robot, threads):
    ours, data = robot.ours, robot.ours.create_data()
    q, v, a, tau = (stacked(robot, k) for k in ("q", "v", "a", "tau"))
    names = ours.frame_names[::5]
    expected = {
        "rnea": [sr.rnea(ours, data, *s) for s in zip(q, v, a)],
        "aba": [],
        "crba": [sr.crba(ours, data, s) for s in q],
        "frames": [],
    }
    refused = []
    for k, s in enumerate(zip(q, v, tau)):
        try:
            expected["aba"].append(sr.aba(ours, data, *s))
        except sr.SpatialError:
            # Romeo's M is not positive definite at some states.
            refused.append(k)
    for s in q:
        sr.forward_kinematics(ours, data, s)
        expected["frames"].append([sr.frame_placement(ours, data, n) for n in names])
    if refused:
        with pytest.raises(sr.SpatialError, match="not positive definite") as error:
            sr.batch.aba(ours, q, v, tau, threads=threads)
        assert any(str(error.value).startswith(f"row {k}: ") for k in refused)
    else:
        # The batch's ABA is spatial's aba_batch, four states to a vector register: the same
        # numbers to rounding, which a solve with M scales by its condition number (the
        # oracle's form of tolerance, with 1e-11 for its relative term).
        got = sr.batch.aba(ours, q, v, tau, threads=threads)
        for qk, want, row in zip(q, expected["aba"], got):
            cond = np.linalg.cond(sr.crba(ours, data, qk))
            scale = np.max(np.abs(want))
            tolerance = 1e-11 * (1 + scale) + cond * np.finfo(float).eps * scale
            assert np.max(np.abs(row - want)) <= tolerance, (cond, scale)
    assert np.array_equal(np.array(expected["rnea"]), sr.batch.rnea(ours, q, v, a, threads=threads))
    assert np.array_equal(np.array(expected["crba"]), sr.batch.crba(ours, q, threads=threads))
    frames = sr.batch.forward_kinematics_frames(ours, q, names, threads=threads)
    assert frames.shape == (len(q), len(names), 4, 4)
    assert np.array_equal(np.array(expected["frames"]), frames)
    indices = [ours.frame_index(n) for n in names]
    assert np.array_equal(frames, sr.batch.forward_kinematics_frames(ours, q, indices))


def test_many_rows_and_an_empty_batch(robot):
    ours, data = robot.ours, robot.ours.create_data()
    rng = np.random.default_rng(0)
    q = np.array([sr.random_configuration(ours, seed=k) for k in range(103)])
    v = rng.standard_normal((103, ours.nv))
    a = rng.standard_normal((103, ours.nv))
    tau = sr.batch.rnea(ours, q, v, a, threads=2)
    assert tau.shape == (103, ours.nv) and tau.flags["C_CONTIGUOUS"]
    for k in (0, 51, 102):
        assert np.array_equal(tau[k], sr.rnea(ours, data, q[k], v[k], a[k]))
    assert sr.batch.crba(ours, np.zeros((0, ours.nq))).shape == (0, ours.nv, ours.nv)


def test_the_gil_is_released():
    ours = sr.Model.from_urdf(str(REPO / "oracle-tests/urdf/hyq.urdf"))
    n = 40000
    q = np.tile(sr.neutral(ours), (n, 1))
    v, tau = np.zeros((n, ours.nv)), np.zeros((n, ours.nv))
    done = []
    worker = threading.Thread(target=lambda: done.append(sr.batch.aba(ours, q, v, tau, threads=1)))
    start = time.perf_counter()
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1
        time.sleep(0)
    elapsed = time.perf_counter() - start
    worker.join()
    assert done and done[0].shape == (n, ours.nv)
    # Held, the GIL would keep this loop still for the whole call (tens of milliseconds).
    assert elapsed > 0.01 and ticks > 100, (elapsed, ticks)
