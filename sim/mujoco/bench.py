"""Times MuJoCo's mj_step on sim/mujoco/vehicle_load.xml (the vehicle standing on four feet
with the 60 kg load on its torso, joints held by the same PD as sim/benches/step.rs), and,
given criterion's estimate for the plant, prints the ratio per simulated second.

  python sim/mujoco/bench.py sim/mujoco/vehicle_load.xml [target/criterion/plant_step_1ms/new/estimates.json]

Both sides report medians; per simulated second, since one plant step is a 1 ms control period
(two 0.5 ms sub-steps) and one mj_step is 0.5 ms.
"""

import json
import sys
import time

import mujoco
import numpy as np

KP, KD = 2000.0, 50.0  # sim/tests/common/mod.rs


def main():
    model = mujoco.MjModel.from_xml_path(sys.argv[1])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    # The motors become PD servos inside mj_step: force = kp (ctrl - q) - kd qd, ctrl = the
    # posture, clipped by the motors' force range, as the plant's PD and effort limits.
    model.actuator_gaintype[:] = mujoco.mjtGain.mjGAIN_FIXED
    model.actuator_gainprm[:, 0] = KP
    model.actuator_biastype[:] = mujoco.mjtBias.mjBIAS_AFFINE
    model.actuator_biasprm[:, :3] = [0.0, -KP, -KD]
    model.actuator_forcelimited[:] = 1
    data.ctrl[:] = data.qpos[model.jnt_qposadr[model.actuator_trnid[:, 0]]]
    dt = model.opt.timestep
    steps = int(round(1.0 / dt))
    mujoco.mj_step(model, data, nstep=steps)  # settle for a second
    # Medians, as criterion's estimate for the plant.
    per_second = float(np.median([timed(model, data, steps) for _ in range(21)]))
    loop = float(np.median([timed_python_loop(model, data, 2000) for _ in range(5)]))
    result = {
        "timestep_s": dt,
        "contacts": int(data.ncon),
        "mj_step_us": per_second / steps * 1e6,
        "mj_step_python_loop_us": loop / 2000 * 1e6,
        "per_simulated_second_ms": per_second * 1e3,
        "torso_height_m": float(data.qpos[2]),
    }
    if len(sys.argv) > 2:
        with open(sys.argv[2]) as f:
            step_ns = json.load(f)["median"]["point_estimate"]
        plant_ms = step_ns * 1e-6 / 1e-3  # one plant step is a 1 ms control period
        result["plant_step_1ms_us"] = step_ns * 1e-3
        result["plant_per_simulated_second_ms"] = plant_ms
        result["ratio_plant_over_mujoco"] = plant_ms / result["per_simulated_second_ms"]
    print(json.dumps(result, indent=2))


def timed(model, data, steps):
    start = time.perf_counter()
    mujoco.mj_step(model, data, nstep=steps)
    return time.perf_counter() - start


def timed_python_loop(model, data, steps):
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
