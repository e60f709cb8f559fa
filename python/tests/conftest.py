"""Shared fixtures: the robots (the oracle's fixture URDFs and example-robot-data's), both
libraries' models of each, random states from a printed seed, and the oracle's tolerance."""

import os
import pathlib
import random
import zlib

import numpy as np
import pinocchio as pin
import pytest

import spatial_rs

REPO = pathlib.Path(__file__).resolve().parents[2]
# example-robot-data's URDFs, in the wheels' prefix beside Pinocchio's package.
ROBOTS_DIR = pathlib.Path(pin.__file__).resolve().parents[4] / "share/example-robot-data/robots"

# (name, URDF, free flyer): the live oracle's models (oracle-tests/oracle.py).
ROBOTS = [
    ("solo12", REPO / "oracle-tests/urdf/solo12.urdf", True),
    ("hyq", REPO / "oracle-tests/urdf/hyq.urdf", True),
    ("anymal_c", REPO / "oracle-tests/urdf/anymal_c.urdf", True),
    ("go1", REPO / "oracle-tests/urdf/go1.urdf", True),
    ("a1", REPO / "oracle-tests/urdf/a1.urdf", True),
    ("b1", REPO / "oracle-tests/urdf/b1.urdf", True),
    ("ur5", REPO / "oracle-tests/urdf/ur5.urdf", False),
    ("panda", REPO / "oracle-tests/urdf/panda.urdf", False),
    ("zoo", REPO / "oracle-tests/urdf/zoo.urdf", False),
    ("zoo_ff", REPO / "oracle-tests/urdf/zoo.urdf", True),
    ("vehicle", REPO / "models/vehicle.urdf", True),
    ("talos_full_v2", ROBOTS_DIR / "talos_data/robots/talos_full_v2.urdf", True),
    ("tiago_no_hand", ROBOTS_DIR / "tiago_description/robots/tiago_no_hand.urdf", True),
    ("romeo_laas_small", ROBOTS_DIR / "romeo_description/urdf/romeo_laas_small.urdf", True),
]

# The oracle's tolerance (oracle-tests/src/compare.rs): RELATIVE * (1 + largest |reference|),
# plus cond(M) * eps * largest |reference| for what solves with the mass matrix.
RELATIVE_TOLERANCE = 1e-9
STATES = 3
FREE_FLYER_TRANSLATION_RANGE = 1.0
UNBOUNDED_JOINT_RANGE = np.pi


def pytest_report_header(config):
    return f"spatial_rs random states: seed {SEED} (set SPATIAL_RS_SEED={SEED} to replay)"


SEED = int(os.environ.get("SPATIAL_RS_SEED", random.SystemRandom().randrange(2**32)))


def close(reference, actual, cond=None):
    """Assert the oracle's tolerance holds; return the ratio of error to tolerance."""
    reference, actual = np.asarray(reference, dtype=float), np.asarray(actual, dtype=float)
    assert reference.shape == actual.shape, (reference.shape, actual.shape)
    scale = float(np.max(np.abs(reference), initial=0.0))
    tolerance = RELATIVE_TOLERANCE * (1.0 + scale)
    if cond is not None:
        tolerance += cond * np.finfo(float).eps * scale
    error = float(np.max(np.abs(reference - actual), initial=0.0))
    assert error <= tolerance, f"max abs error {error:.3e} > tolerance {tolerance:.3e} (seed {SEED})"
    WORST.append((error / tolerance, error))
    return error / tolerance


def solve_close(reference, ours, cond):
    """`close` for what solves with the mass matrix: where Pinocchio returns values that are not
    finite (an inertia that is not physical, as Romeo's), spatial must refuse with an error.
    `ours` is called with no argument; returns its result or None."""
    if not all(np.all(np.isfinite(r)) for r in reference):
        with pytest.raises(spatial_rs.SpatialError, match="not positive definite"):
            ours()
        REFUSED.append(1)
        return None
    actual = ours()
    for r, x in zip(reference, actual):
        close(r, x, cond)
    return actual


# Solves that Pinocchio answered with NaN and spatial refused.
REFUSED = []

# (ratio, error) of every comparison, for the summary line.
WORST = []


def pytest_terminal_summary(terminalreporter):
    if WORST:
        ratio, error = max(WORST)
        terminalreporter.write_line(
            f"spatial_rs vs pin: {len(WORST)} quantities, the worst at {ratio:.3f} of its tolerance "
            f"(error {error:.3e}), {len(REFUSED)} solves refused where pin gave NaN, "
            f"seed {SEED}")


class Robot:
    """One robot in both libraries, with random states drawn from the seed."""

    def __init__(self, name, urdf, free_flyer):
        self.name = name
        self.ours = spatial_rs.Model.from_urdf(str(urdf), free_flyer=free_flyer)
        if free_flyer:
            self.pin = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
        else:
            self.pin = pin.buildModelFromUrdf(str(urdf))
        self.states = self.draw_states(STATES)

    def sampling_limits(self):
        """Pinocchio's position limits with every unbounded one made finite (as the oracle)."""
        lower = self.pin.lowerPositionLimit.copy()
        upper = self.pin.upperPositionLimit.copy()
        for joint in self.pin.joints[1:]:
            if joint.shortname() == "JointModelFreeFlyer":
                lower[joint.idx_q:joint.idx_q + 3] = -FREE_FLYER_TRANSLATION_RANGE
                upper[joint.idx_q:joint.idx_q + 3] = FREE_FLYER_TRANSLATION_RANGE
        lower[np.abs(lower) >= 1e300] = -UNBOUNDED_JOINT_RANGE
        upper[np.abs(upper) >= 1e300] = UNBOUNDED_JOINT_RANGE
        return lower, upper

    def draw_states(self, count):
        """`count` dicts q, v, a, tau (tau = rnea(q, v, u) for a random u), fext (njoints, 6)."""
        pin.seed(SEED)
        rng = np.random.default_rng([SEED, zlib_hash(self.name)])
        lower, upper = self.sampling_limits()
        states = []
        for _ in range(count):
            q = pin.randomConfiguration(self.pin, lower, upper)
            v, a, u = (rng.standard_normal(self.pin.nv) for _ in range(3))
            tau = pin.rnea(self.pin, self.pin.createData(), q, v, u)
            fext = rng.standard_normal((self.pin.njoints - 1, 6))
            states.append({"q": q, "v": v, "a": a, "tau": tau, "fext": fext})
        return states


def zlib_hash(name):
    """A stable integer for a robot's name (Python's hash() is salted per process)."""
    return zlib.crc32(name.encode())


def pin_forces(fext):
    """Pinocchio's fext: a pin.Force per joint, the universe's zero."""
    return [pin.Force.Zero()] + [pin.Force(np.asarray(f, dtype=float)) for f in fext]


@pytest.fixture(scope="session", params=ROBOTS, ids=[r[0] for r in ROBOTS])
def robot(request):
    name, urdf, free_flyer = request.param
    if not urdf.exists():
        pytest.fail(f"{urdf} is missing: install example-robot-data==6.0.0 (scripts/python-test)")
    return Robot(name, urdf, free_flyer)
