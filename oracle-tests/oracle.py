#!/usr/bin/env python3
"""Pinocchio oracle for the `spatial` rigid-body dynamics library.

The oracle evaluates Pinocchio (pin 4.1.0) on random states of the models in
MODELS and writes two JSON files per model.  Two subcommands share one code path:

    oracle.py fixtures
        Writes the committed fixtures oracle-tests/fixtures/<name>.json with the
        fixed seed FIXTURE_SEED and FIXTURE_STATES states per model, and
        <name>_derivatives.json with the first FIXTURE_DERIVATIVE_STATES of them.

    oracle.py live [--seed N] --out DIR [--states K] [--derivative-states D]
        Draws fresh states from seed N (a random one from os.urandom if omitted),
        prints `oracle live seed: N` on stdout and writes DIR/<name>.json and
        DIR/<name>_derivatives.json (the first D states, LIVE_DERIVATIVE_STATES by
        default; none with 0) for the models in MODELS and for every other URDF of
        example-robot-data that Pinocchio loads (the sweep, with a free-flyer root
        and frames picked from the model: see `sweep_specs`).

File format (paths are relative to the repository root; matrices are lists of
rows; every six-dimensional vector or Jacobian row block is LINEAR first, then
angular, i.e. Pinocchio's Motion/Force `.vector` order):

    {"input": {"urdf": "oracle-tests/urdf/solo12.urdf",
               "root": "free_flyer" | "fixed",
               "frames": [frame names],
               "derivatives": true (only in <name>_derivatives.json),
               "states": [{"q": [nq], "v": [nv], "a": [nv], "tau": [nv],
                           "fext": [[6] per joint] (optional)}, ...]},
     "expected": {"nq": int, "nv": int, "total_mass": float,
                  "joint_names": model.names[1:] (without "universe"),
                  "results": [one object per state, see `evaluate_state`]}}

"expected" follows the `spatial-eval` output protocol. A quantity that Pinocchio
returns with a NaN or an infinity in it (ABA on an inertia that is not physical)
is left out of its state's result and named in that result's "errors", as
`spatial-eval` leaves out a quantity it cannot compute.  Each result holds
M (crba), nle, gravity, rnea(q, v, a), aba(q, v, tau), com, vcom, Jcom, Ag, hg,
dAg_v (= dAg @ v), dAg (the whole matrix), kinetic_energy, potential_energy, Minv (M^-1, symmetric),
integrate (q (+) v, a configuration after a unit time at v), difference
(neutral (-) q: the velocity from the neutral configuration to q) and, for every requested
frame, its world placement (4x4), its Jacobians in the WORLD, LOCAL and
LOCAL_WORLD_ALIGNED conventions (6 x nv), and its spatial velocity and classical
acceleration in LOCAL_WORLD_ALIGNED.

A derivatives request ("derivatives": true) adds to each result (see
`evaluate_derivatives`): rnea_dq, rnea_dv (computeRNEADerivatives at (q, v, a)),
aba_dq, aba_dv, aba_dtau (computeABADerivatives at (q, v, tau); aba_dtau = M^-1 with
both triangles), dh_dq, dhdot_dq, dhdot_dv, dhdot_da
(computeCentroidalDynamicsDerivatives), integrate_dq, integrate_dv (dIntegrate(q, v,
ARG0 / ARG1)), difference_dq0, difference_dq1 (dDifference(neutral, q, ARG0 / ARG1)),
regressor (computeJointTorqueRegressor, nv x 10 (njoints - 1)) and, per frame, in
LOCAL_WORLD_ALIGNED: velocity_dq, velocity_dv (getFrameVelocityDerivatives),
acceleration_dq, acceleration_dv, acceleration_da (the last three outputs of
getFrameAccelerationDerivatives: the spatial acceleration's) and
jacobian_dot_local_world_aligned (getFrameJacobianTimeVariation). A state's "fext"
(one force per joint, linear first, in the joint's frame; Pinocchio's fext[1:], with
fext[0] = 0 for the universe) applies to rnea, aba and their derivatives.

Which states carry derivatives and fext (the fixture-size rule): a model's derivatives
request holds the first FIXTURE_DERIVATIVE_STATES (2) of its states in the fixtures
(4.4 MB for the 14 models; at 10 states the nv x nv matrices would make Talos' file
alone 6 MB) and the first --derivative-states (default LIVE_DERIVATIVE_STATES: all 10)
in the live run, at the same q, v, a; every odd-indexed one of them carries fext (see
`derivative_states`), so each request checks the derivatives both with and without
external forces. Its results hold the base quantities too (those that do not depend on
fext are the base request's, computed once).

Random states (reproducible from the seed alone, independently for every model):
pin.seed(seed) and numpy.random.default_rng(seed) are reset before each model;
q = pin.randomConfiguration within the model's position limits, where unbounded
limits are replaced by [-1, 1] for a free-flyer translation and [-pi, pi]
otherwise (quaternions and continuous joints are sampled on their manifold);
v, a ~ N(0, 1); tau = rnea(q, v, u) with u ~ N(0, 1), so that aba(q, v, tau)
(= u) stays O(1) for every model (a plain N(0, 10^2) torque drives the light
talos gripper links to accelerations of order 1e6).
"""

import argparse
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

REPO_ROOT = Path(__file__).resolve().parent.parent
FIXTURE_DIR = REPO_ROOT / "oracle-tests" / "fixtures"
FIXTURE_SEED = 20240917
FIXTURE_STATES = 10
# States of each model that a derivatives request carries (see the module's docstring): the
# first FIXTURE_DERIVATIVE_STATES in the fixtures, LIVE_DERIVATIVE_STATES (the default) in the
# live run. Every odd-indexed one carries fext.
FIXTURE_DERIVATIVE_STATES = 2
LIVE_DERIVATIVE_STATES = 10
# The stream of the external forces: numpy.random.default_rng([seed, FEXT_STREAM]).
FEXT_STREAM = 1

# Position limits with a magnitude at or above this are treated as unbounded
# (Pinocchio uses +-DBL_MAX for the free flyer).
UNBOUNDED_LIMIT = 1e300
FREE_FLYER_TRANSLATION_RANGE = 1.0
UNBOUNDED_JOINT_RANGE = np.pi

ROOTS = ("free_flyer", "fixed")


@dataclass(frozen=True)
class ModelSpec:
    """One oracle model: a URDF, how its root is attached, and frames to report.

    `frames` must all exist in the built model; `optional_frames` are reported
    only if they exist (used for a model whose author controls the names).
    """

    name: str
    urdf: str
    root: str
    frames: tuple[str, ...]
    optional_frames: tuple[str, ...] = ()


# example-robot-data's robots in the venv. The path goes through the venv's link to the wheels'
# prefix (made by scripts/venv), so that it names no Python version.
ROBOTS_DIR = "oracle-tests/.venv/cmeel.prefix/share/example-robot-data/robots"

# Talos is read from the venv's example-robot-data rather than committed: its file header
# licenses it CC BY-NC-ND 3.0, which this repository does not redistribute. Its fixture is
# therefore checked only where the venv exists (the test command makes it). TIAGo and Romeo
# are read from there too; their URDFs carry inertias that are not physical (TIAGo's antennas
# are not positive semi-definite, Romeo's torso and hips neither), which Pinocchio loads.
TALOS_URDF = f"{ROBOTS_DIR}/talos_data/robots/talos_full_v2.urdf"
TIAGO_URDF = f"{ROBOTS_DIR}/tiago_description/robots/tiago_no_hand.urdf"
ROMEO_URDF = f"{ROBOTS_DIR}/romeo_description/urdf/romeo_laas_small.urdf"

MODELS = (
    ModelSpec("solo12", "oracle-tests/urdf/solo12.urdf", "free_flyer",
              ("FL_FOOT", "HR_FOOT", "FL_KFE", "HL_ANKLE")),
    ModelSpec("hyq", "oracle-tests/urdf/hyq.urdf", "free_flyer",
              ("lf_foot", "rh_foot", "lf_kfe_joint", "trunk_imu")),
    ModelSpec("anymal_c", "oracle-tests/urdf/anymal_c.urdf", "free_flyer",
              ("LF_FOOT", "RH_FOOT", "RH_shank_fixed_RH_FOOT", "imu_link")),
    ModelSpec("go1", "oracle-tests/urdf/go1.urdf", "free_flyer",
              ("FL_foot", "RR_foot", "FL_calf_joint", "FL_calf_rotor")),
    ModelSpec("a1", "oracle-tests/urdf/a1.urdf", "free_flyer",
              ("FL_foot", "RR_foot", "RL_calf_joint", "FR_thigh_shoulder")),
    ModelSpec("b1", "oracle-tests/urdf/b1.urdf", "free_flyer",
              ("FL_foot", "RR_foot", "FR_calf_joint", "imu_link")),
    ModelSpec("talos_full_v2", TALOS_URDF, "free_flyer",
              ("left_sole_link", "gripper_right_base_link", "leg_right_4_joint")),
    ModelSpec("tiago_no_hand", TIAGO_URDF, "free_flyer",
              ("arm_tool_link", "base_antenna_left_link", "head_2_joint", "wheel_left_link")),
    ModelSpec("romeo_laas_small", ROMEO_URDF, "free_flyer",
              ("r_wrist", "RArm_effector", "LHipPitch_link", "gaze")),
    ModelSpec("ur5", "oracle-tests/urdf/ur5.urdf", "fixed",
              ("tool0", "ee_link", "elbow_joint", "wrist_3_joint")),
    ModelSpec("panda", "oracle-tests/urdf/panda.urdf", "fixed",
              ("panda_hand_tcp", "panda_leftfinger", "panda_rightfinger", "panda_joint4")),
    ModelSpec("zoo", "oracle-tests/urdf/zoo.urdf", "fixed",
              ("sole", "tool", "knee_joint", "ankle_mount")),
    ModelSpec("zoo_ff", "oracle-tests/urdf/zoo.urdf", "free_flyer",
              ("sole", "tool", "knee_joint", "ankle_mount")),
    ModelSpec("vehicle", "models/vehicle.urdf", "free_flyer",
              ("FL_foot", "FR_foot", "RL_foot", "RR_foot"), optional_frames=("FL_knee",)),
)


# Frames the sweep reports per model: a leaf, and frames spread along the frame list.
SWEEP_FRAMES = 3


def sweep_specs():
    """One free-flyer ModelSpec per example-robot-data URDF that Pinocchio loads and that no
    model of MODELS already reads (compared by content), named `erd_<path>`. Its frames are
    SWEEP_FRAMES of the model's uniquely named frames, evenly spaced and ending at the last."""
    robots = REPO_ROOT / ROBOTS_DIR
    covered = {(REPO_ROOT / spec.urdf).read_bytes() for spec in MODELS
               if (REPO_ROOT / spec.urdf).exists()}
    specs = []
    for path in sorted(robots.rglob("*.urdf")):
        if path.read_bytes() in covered:
            continue
        relative = path.relative_to(robots)
        urdf = f"{ROBOTS_DIR}/{relative}"
        try:
            model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
        except (RuntimeError, ValueError) as error:
            print(f"sweep: {relative}: Pinocchio does not load it ({str(error).splitlines()[0]}), "
                  "skipped", file=sys.stderr)
            continue
        names = [frame.name for frame in model.frames[1:]]
        unique = [name for name in names if names.count(name) == 1]
        step = max(1, len(unique) // SWEEP_FRAMES)
        frames = tuple(unique[::-1][::step][:SWEEP_FRAMES][::-1])
        slug = str(relative.with_suffix("")).replace("/", "_").replace(".", "_")
        specs.append(ModelSpec(f"erd_{slug}", urdf, "free_flyer", frames))
    return specs


def build_model(spec):
    """Build the Pinocchio model of `spec` (free-flyer or fixed root)."""
    path = str(REPO_ROOT / spec.urdf)
    if spec.root == "free_flyer":
        return pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    if spec.root == "fixed":
        return pin.buildModelFromUrdf(path)
    raise ValueError(f"{spec.name}: unknown root {spec.root!r}, expected one of {ROOTS}")


def resolve_frames(model, spec):
    """Return the frame names to report for `spec`, checking they exist and are unambiguous.

    Pinocchio's getFrameId raises if several frames share a name, so every name
    returned here designates exactly one frame.
    """
    missing = [name for name in spec.frames if not model.existFrame(name)]
    if missing:
        raise ValueError(f"{spec.name}: frames {missing} do not exist in {spec.urdf}")
    names = list(spec.frames) + [n for n in spec.optional_frames if model.existFrame(n)]
    for name in names:
        model.getFrameId(name)
    return names


def sampling_limits(model):
    """Position limits for randomConfiguration with every unbounded limit made finite."""
    lower = model.lowerPositionLimit.copy()
    upper = model.upperPositionLimit.copy()
    for joint in model.joints[1:]:
        if joint.shortname() == "JointModelFreeFlyer":
            translation = slice(joint.idx_q, joint.idx_q + 3)
            lower[translation] = -FREE_FLYER_TRANSLATION_RANGE
            upper[translation] = FREE_FLYER_TRANSLATION_RANGE
    lower[np.abs(lower) >= UNBOUNDED_LIMIT] = -UNBOUNDED_JOINT_RANGE
    upper[np.abs(upper) >= UNBOUNDED_LIMIT] = UNBOUNDED_JOINT_RANGE
    return lower, upper


def draw_states(model, seed, count):
    """Draw `count` random states {q, v, a, tau} (numpy arrays) reproducibly from `seed`."""
    pin.seed(seed)
    rng = np.random.default_rng(seed)
    lower, upper = sampling_limits(model)
    states = []
    for _ in range(count):
        q = pin.randomConfiguration(model, lower, upper)
        v = rng.standard_normal(model.nv)
        a = rng.standard_normal(model.nv)
        u = rng.standard_normal(model.nv)
        tau = pin.rnea(model, model.createData(), q, v, u)
        states.append({"q": q, "v": v, "a": a, "tau": tau, "u": u})
    return states


def derivative_states(model, seed, states):
    """The states of a derivatives request: `states` (from `draw_states`), every odd-indexed one
    with external forces. Each fext is (njoints - 1) x 6, N(0, 1), drawn from
    numpy.random.default_rng([seed, FEXT_STREAM]) (a stream of its own, so that the states of
    `draw_states` stay those of the seed), and its state's tau becomes rnea(q, v, u, fext), so
    that aba(q, v, tau, fext) is u again."""
    rng = np.random.default_rng([seed, FEXT_STREAM])
    out = []
    for k, state in enumerate(states):
        state = dict(state)
        if k % 2 == 1:
            fext = rng.standard_normal((model.njoints - 1, 6))
            state["fext"] = fext
            state["tau"] = pin.rnea(model, model.createData(), state["q"], state["v"],
                                    state["u"], pin_forces(fext))
        out.append(state)
    return out


def pin_forces(fext):
    """Pinocchio's fext argument for the protocol's per-joint forces: a pin.Force per joint,
    with the universe's (index 0) zero."""
    return [pin.Force.Zero()] + [pin.Force(np.asarray(f, dtype=float)) for f in fext]


def owned(array):
    """A float copy of a numpy array, which may be a view into a Data that is about to go."""
    return np.array(array, dtype=float, copy=True)


def as_list(array):
    """Convert a numpy vector or matrix (or anything array-like) to nested lists of floats."""
    return np.asarray(array, dtype=float).tolist()


def evaluate_frame(model, frame_id, q, v, a):
    """Kinematic quantities of one frame at state (q, v, a), as numpy arrays."""
    data = model.createData()
    pin.forwardKinematics(model, data, q, v, a)
    pin.updateFramePlacements(model, data)
    lwa = pin.LOCAL_WORLD_ALIGNED
    result = {
        "placement": data.oMf[frame_id].homogeneous,
        "velocity_local_world_aligned": pin.getFrameVelocity(model, data, frame_id, lwa).vector,
        "classical_acceleration_local_world_aligned":
            pin.getFrameClassicalAcceleration(model, data, frame_id, lwa).vector,
    }
    for key, reference in (("J_world", pin.WORLD), ("J_local", pin.LOCAL),
                           ("J_local_world_aligned", lwa)):
        result[key] = pin.computeFrameJacobian(model, model.createData(), q, frame_id, reference)
    return {key: owned(value) for key, value in result.items()}


def frame_derivatives(model, frame_names, q, v, a):
    """Per frame, the derivatives of its twist and spatial acceleration and its Jacobian's time
    variation, all in LOCAL_WORLD_ALIGNED: one forward pass of each kind serves every frame."""
    lwa = pin.LOCAL_WORLD_ALIGNED
    kinematics, time_variation = model.createData(), model.createData()
    pin.computeForwardKinematicsDerivatives(model, kinematics, q, v, a)
    pin.computeJointJacobiansTimeVariation(model, time_variation, q, v)
    frames = {}
    for name in frame_names:
        frame_id = model.getFrameId(name)
        dv_dq, dv_dv = pin.getFrameVelocityDerivatives(model, kinematics, frame_id, lwa)
        _, da_dq, da_dv, da_da = pin.getFrameAccelerationDerivatives(model, kinematics,
                                                                     frame_id, lwa)
        frames[name] = {
            "velocity_dq": owned(dv_dq),
            "velocity_dv": owned(dv_dv),
            "acceleration_dq": owned(da_dq),
            "acceleration_dv": owned(da_dv),
            "acceleration_da": owned(da_da),
            "jacobian_dot_local_world_aligned":
                owned(pin.getFrameJacobianTimeVariation(model, time_variation, frame_id, lwa)),
        }
    return frames


def symmetric_from_upper(matrix):
    """The symmetric matrix whose upper triangle is `matrix`'s (computeMinverse and
    computeABADerivatives' ddq_dtau fill only that triangle and leave junk below)."""
    return np.triu(matrix) + np.triu(matrix, 1).T


def evaluate_state(model, frame_names, state):
    """The protocol's quantities at one state without fext (numpy arrays and floats); every
    algorithm runs on its own fresh Data."""
    q, v, a, tau = state["q"], state["v"], state["a"], state["tau"]

    def fresh():
        return model.createData()

    mass_matrix = pin.crba(model, fresh(), q)
    # pin's Python crba returns the full matrix (it fills the lower triangle).
    assert np.array_equal(mass_matrix, mass_matrix.T), "crba returned a non-symmetric M"

    com_data = fresh()
    pin.centerOfMass(model, com_data, q, v)

    centroidal = fresh()
    ag = pin.ccrba(model, centroidal, q, v)
    hg = centroidal.hg.vector

    dccrba_data = fresh()
    pin.dccrba(model, dccrba_data, q, v)

    quantities = {
        "M": mass_matrix,
        "nle": pin.nonLinearEffects(model, fresh(), q, v),
        "gravity": pin.computeGeneralizedGravity(model, fresh(), q),
        "rnea": pin.rnea(model, fresh(), q, v, a),
        "aba": pin.aba(model, fresh(), q, v, tau),
        "com": com_data.com[0],
        "vcom": com_data.vcom[0],
        "Jcom": pin.jacobianCenterOfMass(model, fresh(), q),
        "Ag": ag,
        "hg": hg,
        "dAg_v": dccrba_data.dAg @ v,
        "dAg": dccrba_data.dAg,
        "kinetic_energy": float(pin.computeKineticEnergy(model, fresh(), q, v)),
        "potential_energy": float(pin.computePotentialEnergy(model, fresh(), q)),
        "Minv": symmetric_from_upper(pin.computeMinverse(model, fresh(), q)),
        "integrate": pin.integrate(model, q, v),
        "difference": pin.difference(model, pin.neutral(model), q),
    }
    # Some results are views into a Data (com, hg, ...): copy each before its Data goes.
    quantities = {key: value if isinstance(value, float) else owned(value)
                  for key, value in quantities.items()}
    quantities["frames"] = {name: evaluate_frame(model, model.getFrameId(name), q, v, a)
                            for name in frame_names}
    return quantities


def evaluate_derivatives(model, frame_names, state, base):
    """The quantities of a derivatives request at `state`: those of `base` (evaluate_state's,
    at the same q, v, a), rnea and aba again with the state's fext and tau if it has fext, and
    the derivative quantities, with fext for RNEA's and ABA's."""
    q, v, a, tau = state["q"], state["v"], state["a"], state["tau"]
    fext = () if state.get("fext") is None else (pin_forces(state["fext"]),)
    result = dict(base)
    if fext:
        result["rnea"] = owned(pin.rnea(model, model.createData(), q, v, a, *fext))
        result["aba"] = owned(pin.aba(model, model.createData(), q, v, tau, *fext))
    # Several of these return views into their Data: copy each before its Data goes.
    rnea_data, aba_data = model.createData(), model.createData()
    rnea_dq, rnea_dv, _ = (owned(m) for m in
                           pin.computeRNEADerivatives(model, rnea_data, q, v, a, *fext))
    aba_dq, aba_dv, aba_dtau = (owned(m) for m in
                                pin.computeABADerivatives(model, aba_data, q, v, tau, *fext))
    centroidal_data = model.createData()
    dh_dq, dhdot_dq, dhdot_dv, dhdot_da = (owned(m) for m in
                                           pin.computeCentroidalDynamicsDerivatives(
                                               model, centroidal_data, q, v, a))
    neutral = pin.neutral(model)
    result.update({
        "rnea_dq": rnea_dq,
        "rnea_dv": rnea_dv,
        "aba_dq": aba_dq,
        "aba_dv": aba_dv,
        "aba_dtau": symmetric_from_upper(aba_dtau),
        "dh_dq": dh_dq,
        "dhdot_dq": dhdot_dq,
        "dhdot_dv": dhdot_dv,
        "dhdot_da": dhdot_da,
        "integrate_dq": owned(pin.dIntegrate(model, q, v, pin.ARG0)),
        "integrate_dv": owned(pin.dIntegrate(model, q, v, pin.ARG1)),
        "difference_dq0": owned(pin.dDifference(model, neutral, q, pin.ARG0)),
        "difference_dq1": owned(pin.dDifference(model, neutral, q, pin.ARG1)),
        "regressor": owned(pin.computeJointTorqueRegressor(model, model.createData(), q, v, a)),
    })
    derivatives = frame_derivatives(model, frame_names, q, v, a)
    result["frames"] = {name: {**base["frames"][name], **derivatives[name]}
                        for name in frame_names}
    return result


def protocol_result(quantities):
    """One state's result in the protocol's layout (lists), without the quantities that hold a
    NaN or an infinity, each named in the result's "errors" instead (json.dump with
    allow_nan=False refuses them)."""
    result, errors = {}, {}
    for key, value in quantities.items():
        if key == "frames":
            continue
        if np.all(np.isfinite(np.asarray(value, dtype=float))):
            result[key] = value if isinstance(value, float) else as_list(value)
        else:
            errors[key] = "Pinocchio returned values that are not finite"
    result["frames"] = {}
    for name, frame in quantities["frames"].items():
        for key, value in frame.items():
            if not np.all(np.isfinite(np.asarray(value, dtype=float))):
                raise ValueError(f"frame {name}: {key} is not finite")
        result["frames"][name] = {key: as_list(value) for key, value in frame.items()}
    if errors:
        result["errors"] = errors
    return result


STATE_KEYS = ("q", "v", "a", "tau", "fext")


def oracle_documents(spec, seed, count, derivative_count):
    """The documents {"input", "expected"} of one model, keyed by file name: <name> with
    `count` states, and <name>_derivatives with the first `derivative_count` of them (if any)
    as `derivative_states` makes them, with "derivatives": true. Empty if its URDF is missing."""
    if not (REPO_ROOT / spec.urdf).exists():
        print(f"warning: {spec.name}: {spec.urdf} does not exist, skipped", file=sys.stderr)
        return {}
    model = build_model(spec)
    frame_names = resolve_frames(model, spec)
    states = draw_states(model, seed, count)
    base = [evaluate_state(model, frame_names, state) for state in states]
    documents = {spec.name: oracle_document(model, spec, frame_names, states, base, False)}
    if derivative_count:
        with_forces = derivative_states(model, seed, states[:derivative_count])
        results = [evaluate_derivatives(model, frame_names, state, quantities)
                   for state, quantities in zip(with_forces, base)]
        documents[f"{spec.name}_derivatives"] = oracle_document(
            model, spec, frame_names, with_forces, results, True)
    return documents


def oracle_document(model, spec, frame_names, states, results, derivatives):
    """The request on `states` and Pinocchio's response to it, of per-state `results`."""
    request = {
        "urdf": spec.urdf,
        "root": spec.root,
        "frames": frame_names,
    }
    if derivatives:
        request["derivatives"] = True
    request["states"] = [{key: as_list(state[key]) for key in STATE_KEYS if key in state}
                         for state in states]
    return {
        "input": request,
        "expected": {
            "nq": model.nq,
            "nv": model.nv,
            "total_mass": float(pin.computeTotalMass(model)),
            "joint_names": list(model.names[1:]),
            "results": [protocol_result(quantities) for quantities in results],
        },
    }


def write_all(out_dir, seed, specs, count, derivative_count):
    """Write <out_dir>/<name>.json with `count` states and <out_dir>/<name>_derivatives.json
    with `derivative_count` of them for every model of `specs`; one stderr line per file."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for spec in specs:
        for name, document in oracle_documents(spec, seed, count, derivative_count).items():
            path = out_dir / f"{name}.json"
            # json.dumps, unlike json.dump, runs the C encoder: 5x faster on 150 MB.
            text = json.dumps(document, separators=(",", ":"), allow_nan=False)
            path.write_text(text + "\n")
            expected = document["expected"]
            print(f"{name}: nq={expected['nq']} nv={expected['nv']} "
                  f"states={len(expected['results'])} frames={document['input']['frames']} "
                  f"-> {path} ({path.stat().st_size / 1024:.0f} KiB)", file=sys.stderr)


def seed_value(text):
    """argparse type: a seed accepted by both numpy and pin.seed (0 <= seed < 2**32)."""
    seed = int(text)
    if not 0 <= seed < 2**32:
        raise argparse.ArgumentTypeError("seed must be in [0, 2**32)")
    return seed


def positive_int(text):
    """argparse type: an integer >= 1."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be >= 1")
    return value


def non_negative_int(text):
    """argparse type: an integer >= 0."""
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError("must be >= 0")
    return value


def main(argv=None):
    """Command-line entry point (see the module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("fixtures", help="write the committed fixtures to oracle-tests/fixtures/")
    live = commands.add_parser("live", help="evaluate fresh random states")
    live.add_argument("--seed", type=seed_value, help="random seed (default: from os.urandom)")
    live.add_argument("--out", type=Path, required=True, help="output directory")
    live.add_argument("--states", type=positive_int, default=FIXTURE_STATES,
                      help=f"states per model (default {FIXTURE_STATES})")
    live.add_argument("--derivative-states", type=non_negative_int,
                      default=LIVE_DERIVATIVE_STATES,
                      help="states per model of the derivatives request, at most --states "
                           f"(default {LIVE_DERIVATIVE_STATES}; 0: none)")
    args = parser.parse_args(argv)

    if args.command == "fixtures":
        write_all(FIXTURE_DIR, FIXTURE_SEED, MODELS, FIXTURE_STATES, FIXTURE_DERIVATIVE_STATES)
    else:
        seed = args.seed if args.seed is not None else int.from_bytes(os.urandom(4), "little")
        print(f"oracle live seed: {seed}", flush=True)
        write_all(args.out, seed, [*MODELS, *sweep_specs()], args.states,
                  min(args.derivative_states, args.states))


if __name__ == "__main__":
    main()
