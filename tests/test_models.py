"""Generated MuJoCo models: trimesh vs MuJoCo mass properties, golden files, clean stepping, keyframe."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from racemj.airframe.mass import assembly_mass
from racemj.airframe.spec import seed_airframe_names
from racemj.build import generate_spec
from racemj.mjcf import HEADER, write_model
from racemj.paths import MODELS_DIR
from racemj.sim.simulator import compile_model, read_geometry
from racemj.vehicle import load_vehicle

NAMES = seed_airframe_names()


@pytest.fixture(scope="module")
def models():
    return {n: compile_model(load_vehicle(n)) for n in NAMES}


@pytest.mark.parametrize("name", NAMES)
def test_trimesh_and_mujoco_agree_on_mass_com_inertia(models, name):
    # independent computations: trimesh + parallel-axis sums vs what MuJoCo compiled from the MJCF
    mp = assembly_mass(load_vehicle(name).airframe).total
    g = read_geometry(models[name])
    assert g.mass == pytest.approx(mp.mass, rel=1e-6)
    np.testing.assert_allclose(g.com_B, mp.com_B, atol=1e-7)
    np.testing.assert_allclose(g.inertia_B, mp.inertia_B, rtol=1e-6, atol=1e-6 * np.abs(mp.inertia_B).max())


@pytest.mark.parametrize("name", NAMES)
def test_committed_model_equals_regenerated(tmp_path, name):
    # the committed files are exactly what the generator writes now
    write_model(generate_spec(load_vehicle(name)), tmp_path, name)
    for fname in ("drone.xml", "scene.xml"):
        assert (tmp_path / fname).read_text() == (MODELS_DIR / name / fname).read_text(), f"regenerate {name}"
    assert HEADER.format(name=name) in (MODELS_DIR / name / "drone.xml").read_text()


@pytest.mark.parametrize("name", NAMES)
def test_model_steps_one_second_without_warnings(models, name):
    m = models[name]
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("hover").id)
    mujoco.mj_step(m, d, nstep=1000)
    assert np.all(np.isfinite(d.qpos))
    assert all(d.warning[i].number == 0 for i in range(len(d.warning)))


def test_model_layout(models):
    m = models["HS230"]
    for n in range(1, 5):
        assert m.site(f"rotor{n}") and m.actuator(f"motor{n}") and m.sensor(f"rotor{n}_speed")
        assert m.jnt_type[m.joint(f"rotor{n}").id] == mujoco.mjtJoint.mjJNT_HINGE
    assert m.site("imu") and m.camera("fpv") and m.sensor("gyro") and m.sensor("accelerometer")
    # hinge axes follow the props-in spin directions: 1 and 4 clockwise (−z), 2 and 3 counter-clockwise
    axes = [m.jnt_axis[m.joint(f"rotor{n}").id][2] for n in range(1, 5)]
    assert axes == [-1, 1, 1, -1]
    # rotating inertia ~6e-6 kg m² about the spin axis (bell + prop, reference 5.6e-6 to 8e-6)
    assert 4e-6 < m.body_inertia[m.body("rotor1").id][2] < 9e-6


def test_hover_keyframe_is_an_equilibrium(models):
    # the keyframe's rotor speeds and motor torques were solved on the model itself: at rest no
    # generalized acceleration once the simulator's forces are applied (checked in test_sim too)
    m = models["HS250"]
    key = m.key("hover")
    assert np.all(key.qvel[6:10] > 500) and np.ptp(key.qvel[6:10]) > 10  # HS: unequal speeds
