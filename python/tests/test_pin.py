"""Every function of spatial_rs against Pinocchio 4.1.0, on the oracle's robots and on fresh
random states, within the oracle's tolerance."""

import numpy as np
import pinocchio as pin

import spatial_rs as sr
from conftest import close, pin_forces, solve_close

REFERENCES = {
    sr.WORLD: pin.ReferenceFrame.WORLD,
    sr.LOCAL: pin.ReferenceFrame.LOCAL,
    sr.LOCAL_WORLD_ALIGNED: pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
}


def test_model_matches_pinocchio(robot):
    ours, theirs = robot.ours, robot.pin
    assert (ours.nq, ours.nv) == (theirs.nq, theirs.nv)
    assert ours.joint_names == list(theirs.names)[1:]
    assert ours.frame_names == [f.name for f in theirs.frames][1:]
    close(pin.computeTotalMass(theirs), ours.total_mass)
    close(theirs.gravity.linear, ours.gravity)
    for name in ours.frame_names[::7]:
        assert ours.frame_names[ours.frame_index(name)] == name


def test_configuration_space(robot):
    ours, theirs = robot.ours, robot.pin
    close(pin.neutral(theirs), sr.neutral(ours))
    for s in robot.states:
        q1 = pin.integrate(theirs, s["q"], s["v"])
        close(q1, sr.integrate(ours, s["q"], s["v"]))
        close(pin.difference(theirs, s["q"], q1), sr.difference(ours, s["q"], q1))
    q = sr.random_configuration(ours, seed=7)
    assert np.array_equal(q, sr.random_configuration(ours, seed=7))
    lower, upper = robot.sampling_limits()
    bounded = np.isfinite(ours.lower_position_limit) & (np.abs(ours.lower_position_limit) < 1e300)
    assert np.all(q[bounded] >= lower[bounded]) and np.all(q[bounded] <= upper[bounded])


def test_dynamics(robot):
    ours, theirs = robot.ours, robot.pin
    data, pdata = ours.create_data(), theirs.createData()
    for s in robot.states:
        q, v, a, tau = s["q"], s["v"], s["a"], s["tau"]
        close(pin.rnea(theirs, pdata, q, v, a), sr.rnea(ours, data, q, v, a))
        close(pin.nonLinearEffects(theirs, pdata, q, v), sr.nonlinear_effects(ours, data, q, v))
        close(pin.computeGeneralizedGravity(theirs, pdata, q),
              sr.generalized_gravity(ours, data, q))
        m = pin.crba(theirs, pdata, q)
        close(m, sr.crba(ours, data, q))
        close(m, data.M)
        cond = np.linalg.cond(m)
        solve_close([pin.aba(theirs, pdata, q, v, tau)], lambda: [sr.aba(ours, data, q, v, tau)],
                    cond)
        solve_close([pin.computeMinverse(theirs, pdata, q)],
                    lambda: [sr.minv(ours, data, q)], cond)


def test_external_forces(robot):
    ours, theirs = robot.ours, robot.pin
    data, pdata = ours.create_data(), theirs.createData()
    for s in robot.states:
        q, v, a, tau, fext = s["q"], s["v"], s["a"], s["tau"], s["fext"]
        forces = pin_forces(fext)
        close(pin.rnea(theirs, pdata, q, v, a, forces), sr.rnea(ours, data, q, v, a, fext))
        cond = np.linalg.cond(pin.crba(theirs, pdata, q))
        solve_close([pin.aba(theirs, pdata, q, v, tau, forces)],
                    lambda: [sr.aba(ours, data, q, v, tau, fext)], cond)


def test_centroidal_and_energy(robot):
    ours, theirs = robot.ours, robot.pin
    data, pdata = ours.create_data(), theirs.createData()
    for s in robot.states:
        q, v = s["q"], s["v"]
        close(pin.centerOfMass(theirs, pdata, q), sr.center_of_mass(ours, data, q))
        close(pin.jacobianCenterOfMass(theirs, pdata, q), sr.jacobian_center_of_mass(ours, data, q))
        ag, hg = sr.ccrba(ours, data, q, v)
        close(pin.ccrba(theirs, pdata, q, v), ag)
        close(pdata.hg.vector, hg)
        close(pin.dccrba(theirs, pdata, q, v), sr.dccrba(ours, data, q, v))
        close(pin.computeKineticEnergy(theirs, pdata, q, v), sr.kinetic_energy(ours, data, q, v))
        close(pin.computePotentialEnergy(theirs, pdata, q), sr.potential_energy(ours, data, q))


def test_frames(robot):
    ours, theirs = robot.ours, robot.pin
    data, pdata = ours.create_data(), theirs.createData()
    # Every frame of the small robots; a spread of Talos' and the others' large frame lists.
    names = ours.frame_names[:: max(1, len(ours.frame_names) // 12)] + ours.frame_names[-1:]
    for s in robot.states:
        q = s["q"]
        sr.forward_kinematics(ours, data, q)
        pin.forwardKinematics(theirs, pdata, q)
        pin.updateFramePlacements(theirs, pdata)
        for name in names:
            fid = theirs.getFrameId(name)
            close(pdata.oMf[fid].homogeneous, sr.frame_placement(ours, data, name))
            index = ours.frame_index(name)
            assert fid == index + 1
            for ref, pin_ref in REFERENCES.items():
                j = pin.computeFrameJacobian(theirs, pdata, q, fid, pin_ref)
                close(j, sr.frame_jacobian(ours, data, q, index, ref))


def test_derivatives(robot):
    ours, theirs = robot.ours, robot.pin
    data, pdata = ours.create_data(), theirs.createData()
    for k, s in enumerate(robot.states):
        q, v, a, tau = s["q"], s["v"], s["a"], s["tau"]
        # Every other state with external forces, as the oracle does.
        fext = s["fext"] if k % 2 else None
        extra = [pin_forces(fext)] if k % 2 else []
        dq, dv, da = pin.computeRNEADerivatives(theirs, pdata, q, v, a, *extra)
        ours_dq, ours_dv, ours_da = sr.rnea_derivatives(ours, data, q, v, a, fext)
        close(dq, ours_dq)
        close(dv, ours_dv)
        close(da, ours_da)
        cond = np.linalg.cond(pin.crba(theirs, pdata, q))
        ddq_dq, ddq_dv, ddq_dtau = pin.computeABADerivatives(theirs, pdata, q, v, tau, *extra)
        solve_close([ddq_dq, ddq_dv, ddq_dtau],
                    lambda: sr.aba_derivatives(ours, data, q, v, tau, fext), cond)
        theirs_c = pin.computeCentroidalDynamicsDerivatives(theirs, pdata, q, v, a)
        for reference, actual in zip(theirs_c, sr.centroidal_dynamics_derivatives(ours, data, q, v, a)):
            close(reference, actual)


def test_outputs_are_c_contiguous_float64(robot):
    ours = robot.ours
    data, s = ours.create_data(), robot.states[0]
    for out in (sr.crba(ours, data, s["q"]), sr.frame_jacobian(ours, data, s["q"], 0, sr.WORLD),
                sr.ccrba(ours, data, s["q"], s["v"])[0], sr.rnea(ours, data, s["q"], s["v"], s["a"])):
        assert out.dtype == np.float64 and out.flags["C_CONTIGUOUS"]


def test_data_attributes_hold_the_last_results(robot):
    ours = robot.ours
    data, s = ours.create_data(), robot.states[0]
    q, v, a = s["q"], s["v"], s["a"]
    tau = sr.rnea(ours, data, q, v, a)
    assert np.array_equal(tau, data.tau)
    com = sr.center_of_mass(ours, data, q)
    assert np.array_equal(com, data.com)
    ag, _ = sr.ccrba(ours, data, q, v)
    assert np.array_equal(ag, data.Ag)
    dag = sr.dccrba(ours, data, q, v)
    assert np.array_equal(dag, data.dAg)
    assert sr.kinetic_energy(ours, data, q, v) == data.kinetic_energy
    assert sr.potential_energy(ours, data, q) == data.potential_energy
    try:
        ddq = sr.aba(ours, data, q, v, s["tau"])
    except sr.SpatialError:
        return  # Romeo: refused, as test_dynamics checks
    assert np.array_equal(ddq, data.ddq)
