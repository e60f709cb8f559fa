"""Bad input: a SpatialError (a ValueError) naming the culprit, never a crash, and the model and
data usable afterwards."""

import numpy as np
import pytest

import spatial_rs as sr
import spatial_rs.batch
from conftest import REPO

SOLO = str(REPO / "oracle-tests/urdf/solo12.urdf")


@pytest.fixture
def solo():
    model = sr.Model.from_urdf(SOLO)
    return model, model.create_data(), sr.neutral(model), np.zeros(model.nv)


def raises(match):
    return pytest.raises(sr.SpatialError, match=match)


def test_spatial_error_is_a_value_error():
    assert issubclass(sr.SpatialError, ValueError)


def test_wrong_length(solo):
    model, data, q, v = solo
    with raises("q has length 18, but the model needs 19"):
        sr.rnea(model, data, q[:-1], v, v)
    with raises("v has length 19, but the model needs 18"):
        sr.aba(model, data, q, np.zeros(19), v)
    with raises("tau has length 3"):
        sr.aba(model, data, q, v, np.zeros(3))


def test_wrong_dtype_and_type(solo):
    model, data, q, v = solo
    with raises(r"q must be a 1-d float64 numpy array, got a 1-d float32 array of shape \[19\]"):
        sr.crba(model, data, q.astype(np.float32))
    with raises("q must be a 1-d float64 numpy array, got list"):
        sr.crba(model, data, list(q))
    with raises("got a 1-d int64 array"):
        sr.crba(model, data, np.zeros(19, dtype=np.int64))


def test_dimensions_and_layout(solo):
    model, data, q, v = solo
    with raises(r"q must be a 1-d float64 numpy array, got a 2-d float64 array of shape \[1, 19\]"):
        sr.crba(model, data, q[None, :])
    with raises(r"Q must be a 2-d float64 numpy array, got a 1-d"):
        sr.batch.crba(model, q)
    with raises(r"q is not C-contiguous"):
        sr.crba(model, data, np.repeat(q, 2)[::2])
    with raises(r"Q is not C-contiguous"):
        sr.batch.crba(model, np.asfortranarray(np.tile(q, (3, 1))))
    with raises(r"V has shape \[2, 18\], but the batch needs \(3, 18\)"):
        sr.batch.rnea(model, np.tile(q, (3, 1)), np.zeros((2, 18)), np.zeros((3, 18)))
    with raises(r"TAU has shape \[3, 17\], but the batch needs \(3, 18\)"):
        sr.batch.aba(model, np.tile(q, (3, 1)), np.zeros((3, 18)), np.zeros((3, 17)))


def test_not_finite_and_not_normalized(solo):
    model, data, q, v = solo
    bad = v.copy()
    bad[4] = np.nan
    with raises(r"v\[4\] is not finite \(NaN\)"):
        sr.rnea(model, data, q, bad, v)
    Q = np.tile(q, (5, 1))
    Q[3, 7] = np.inf
    with raises(r"row 3: q\[7\] is not finite \(inf\)"):
        sr.batch.aba(model, Q, np.zeros((5, 18)), np.zeros((5, 18)), threads=2)
    unnormalized = q.copy()
    unnormalized[3:7] = [0.0, 0.0, 0.0, 2.0]
    with raises(r"joint 'root_joint': q\[3..7\] has norm 2"):
        sr.crba(model, data, unnormalized)


def test_frames(solo):
    model, data, q, v = solo
    with raises("no frame named 'FL_FOOTX'"):
        model.frame_index("FL_FOOTX")
    with raises("no frame named 'nope'"):
        sr.frame_jacobian(model, data, q, "nope", sr.WORLD)
    with raises(f"frame index 999 is out of range: the model has {len(model.frame_names)} frames"):
        sr.frame_placement(model, data, 999)
    with raises("frame must be a frame name or index, got 1.5"):
        sr.frame_placement(model, data, 1.5)
    with raises("no frame named 'x'"):
        sr.batch.forward_kinematics_frames(model, np.tile(q, (2, 1)), ["FL_FOOT", "x"])


def test_external_forces(solo):
    model, data, q, v = solo
    with raises(r"fext has shape \[12, 6\], but the model needs \(13, 6\)"):
        sr.rnea(model, data, q, v, v, np.zeros((12, 6)))
    with raises("fext must be a 2-d float64 numpy array"):
        sr.aba(model, data, q, v, v, np.zeros(78))


def test_urdf_errors():
    with raises("URDF"):
        sr.Model.from_urdf_string("<robot name='x'><link name='a'></robot>")
    with raises("URDF"):
        sr.Model.from_urdf_string("not xml at all")
    with pytest.raises(sr.SpatialError):
        sr.Model.from_urdf("/nonexistent/robot.urdf")


def test_data_of_another_model(solo):
    model, data, q, v = solo
    other = sr.Model.from_urdf(str(REPO / "oracle-tests/urdf/ur5.urdf"), free_flyer=False)
    with raises("this Data was not made for model 'solo'"):
        sr.crba(model, other.create_data(), q)


def test_threads_argument(solo):
    model, _, q, v = solo
    with raises("threads must be at least 1"):
        sr.batch.crba(model, np.tile(q, (2, 1)), threads=0)
    with pytest.raises(OverflowError):
        sr.batch.crba(model, np.tile(q, (2, 1)), threads=-1)


def test_model_and_data_usable_after_errors(solo):
    model, data, q, v = solo
    q = sr.random_configuration(model, seed=3)
    before = sr.aba(model, data, q, v, np.ones(model.nv))
    for bad in (q[:-1], q.astype(np.float32), np.full(model.nq, np.nan)):
        with pytest.raises(sr.SpatialError):
            sr.aba(model, data, bad, v, np.ones(model.nv))
    assert np.array_equal(before, sr.aba(model, data, q, v, np.ones(model.nv)))
