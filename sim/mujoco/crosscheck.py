"""Runs one MuJoCo experiment for sim's cross-check (sim/tests/mujoco.rs).

Reads a JSON request on stdin and writes the sampled trajectory as JSON on stdout:

  request: {"mjcf": "<mujoco ...>", "qpos": [...], "qvel": [...], "controls": N,
            "steps_per_control": n, "record_every": k,
            "pd": null | {"kp": float, "kd": float, "target": [...]}}
  reply:   {"time": [...], "qpos": [[...], ...], "qvel": [[...], ...]}

The PD (joint torques kp (target - q) - kd qd, clipped by the motors' force range) is
evaluated once per control period from the state at its start, as the Rust side does.
"""

import json
import sys

import mujoco
import numpy as np


def main():
    request = json.load(sys.stdin)
    model = mujoco.MjModel.from_xml_string(request["mjcf"])
    data = mujoco.MjData(model)
    data.qpos[:] = request["qpos"]
    data.qvel[:] = request["qvel"]
    mujoco.mj_forward(model, data)
    pd = request.get("pd")
    # Actuated joints: every actuator drives one joint; its qpos / qvel addresses.
    joints = model.actuator_trnid[:, 0]
    qadr, vadr = model.jnt_qposadr[joints], model.jnt_dofadr[joints]
    reply = {"time": [], "qpos": [], "qvel": []}

    def record():
        reply["time"].append(float(data.time))
        reply["qpos"].append(data.qpos.tolist())
        reply["qvel"].append(data.qvel.tolist())

    record()
    for tick in range(request["controls"]):
        if pd is not None:
            target = np.asarray(pd["target"])
            data.ctrl[:] = pd["kp"] * (target - data.qpos[qadr]) - pd["kd"] * data.qvel[vadr]
        mujoco.mj_step(model, data, nstep=request["steps_per_control"])
        if (tick + 1) % request["record_every"] == 0:
            record()
    json.dump(reply, sys.stdout)


if __name__ == "__main__":
    main()
