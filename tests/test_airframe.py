"""Airframe description, validation, geometry and mass properties (racemj.airframe)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from racemj.airframe import (AirframeSpec, MassProperties, airframe_from_dict, assembly_mass, combine,
                             component_meshes, frame_meshes, load_airframe_file, motor_positions_from_com,
                             parallel_axis, rotor_meshes, seed_airframe_names, seed_airframe_path)
from racemj.airframe.geometry import CYLINDER_SECTIONS, arm_footprint, box_mesh, component_parts, frame_parts
from racemj.airframe.mass import mesh_mass_properties
from racemj.conventions import DEG, INCH, MM
from racemj.errors import RacemjError

PROP = 5.0 * INCH  # the largest standard size that fits the tightest seed frames (SPEC §2)
NAMES = seed_airframe_names()

# Seed paper Table 6 (SY250): mass 0.376 kg, Ixx 2.046e-3, Iyy 2.078e-3, Izz 4.062e-3 kg·m².
PAPER_MASS = 0.375997845
PAPER_INERTIA = np.array([2.046459543e-3, 2.077889524e-3, 4.062291704e-3])


@pytest.fixture(scope="module")
def seeds():
    """name -> (spec, AssemblyMass) for the 15 shipped airframes."""
    out = {}
    for n in NAMES:
        spec = load_airframe_file(seed_airframe_path(n), PROP)
        out[n] = (spec, assembly_mass(spec))
    return out


def seed_dict(seed: str, **changes) -> dict:
    d = yaml.safe_load(seed_airframe_path(seed).read_text())
    d.update(changes)
    return d


def raises(data, *fragments, prop=PROP):
    with pytest.raises(RacemjError) as info:
        airframe_from_dict(data, "test.yaml", prop)
    msg = str(info.value)
    assert msg.startswith("test.yaml: "), msg
    for f in fragments:
        assert f in msg, msg
    return msg


def polygon_area_centroid(poly: np.ndarray) -> tuple[float, np.ndarray]:
    """Shoelace area and centroid of a simple polygon (n, 2), independent of trimesh."""
    x, y = poly[:, 0], poly[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * cross.sum()
    c = np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6 * area)
    return abs(area), c


# ---------------------------------------------------------------------------- seeds


def test_seed_names_follow_the_spec_table_and_files_match():
    assert NAMES == ["SY250", "SY230", "SY220", "SY210", "SY200", "NSY250", "NSY230", "NSY220", "NSY210",
                     "NSY200", "HS250", "HS230", "HS220", "HS210", "HS200"]
    angles = {"NSY": (65, 68, 72, 79, 80), "HS": (65, 68, 72, 79, 80), "SY": (90,) * 5}
    for n in NAMES:
        path = seed_airframe_path(n)
        assert path.name == f"{n}.yaml" and path.is_file()
        d = yaml.safe_load(path.read_text())
        shape, w = n.rstrip("0123456789"), int(n[-3:])
        alpha = angles[shape][(250, 230, 220, 210, 200).index(w)]
        beta = alpha if shape == "NSY" else 90
        assert d == {"name": n, "shape": shape, "wheelbase_front_mm": w, "wheelbase_rear_mm": w,
                     "alpha_deg": alpha, "beta_deg": beta}
    with pytest.raises(RacemjError, match="SY250"):
        seed_airframe_path("XY999")


def test_motor_positions_follow_betaflight_order_and_spec_formula(seeds):
    spec, _ = seeds["HS230"]
    p = spec.motor_positions_B()
    la, a, b = 0.115, 68 * DEG / 2, 90 * DEG / 2
    expected = [[-la * math.cos(b), -la * math.sin(b)], [la * math.cos(a), -la * math.sin(a)],
                [-la * math.cos(b), la * math.sin(b)], [la * math.cos(a), la * math.sin(a)]]  # RR FR RL FL
    np.testing.assert_allclose(p[:, :2], expected, atol=1e-12)
    np.testing.assert_allclose(p[:, 2], spec.frame.arm_thickness / 2)  # motor base on the arm top
    r = spec.rotor_positions_B()
    np.testing.assert_allclose(r[:, :2], p[:, :2])
    assert np.all(r[:, 2] > p[:, 2] + spec.motor.height)


@pytest.mark.parametrize("name", ["NSY230", "NSY200"])
def test_tightest_frames_have_128_6_mm_between_front_motors(seeds, name):
    spec, _ = seeds[name]
    d = spec.motor_axis_distances()
    # SPEC §2: 230 sin 34° = 200 sin 40° = 128.6 mm between motors 2 (FR) and 4 (FL).
    assert d[(2, 4)] == pytest.approx(128.6 * MM, abs=0.1 * MM)
    assert spec.max_prop_diameter() == pytest.approx(d[(2, 4)])  # the tightest pair
    assert 0 < spec.prop_clearance() < 2 * MM  # a 5.0-inch prop fits with ~1.6 mm to spare
    raises(seed_dict(name), "propeller discs overlap", "2-4", "128.", "5.06 in", prop=5.1 * INCH)


def test_every_seed_fits_a_5_inch_prop(seeds):
    for spec, _ in seeds.values():
        assert spec.prop_clearance() > 0


# ---------------------------------------------------------------------------- geometry


def test_meshes_are_watertight_and_named(seeds):
    spec, _ = seeds["NSY250"]
    fm, cm, rm = frame_meshes(spec), component_meshes(spec), rotor_meshes(spec)
    assert set(fm) == {"bottom_plate", "top_plate"} | {f"arm{j}" for j in range(1, 5)} | {f"standoff{j}" for j in range(1, 5)}
    assert set(cm) == {"battery", "fc_stack", "camera", "vtx_rx", "wiring"} | {f"motor{j}_stator" for j in range(1, 5)}
    assert len(rm) == 4
    for m in [*fm.values(), *cm.values(), *rm]:
        assert m.is_watertight and m.volume > 0
    for m in [*fm.values(), *cm.values()]:  # convex, so MuJoCo's convex hull is the solid itself
        assert m.volume == pytest.approx(m.convex_hull.volume, rel=1e-9)


def test_mujoco_compiles_the_same_mass_properties_from_the_meshes(seeds):
    # Independent integration: MuJoCo's own mesh inertia (one geom per convex part, density =
    # mass / volume) against trimesh + our parallel-axis sums, for the non-rotating frame body.
    mujoco = pytest.importorskip("mujoco")
    spec, mass = seeds["HS230"]
    s = mujoco.MjSpec()
    body = s.worldbody.add_body(name="frame")
    body.add_freejoint()
    for p in frame_parts(spec) + component_parts(spec):
        mesh = s.add_mesh(name=p.name)
        mesh.uservert = p.mesh.vertices.flatten().tolist()
        mesh.userface = p.mesh.faces.flatten().tolist()
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=p.name, density=p.mass / p.mesh.volume)
    model = s.compile()
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, model.body_iquat[1])
    rot = rot.reshape(3, 3)
    inertia = rot @ np.diag(model.body_inertia[1]) @ rot.T
    assert model.body_mass[1] == pytest.approx(mass.frame.mass, rel=1e-6)
    np.testing.assert_allclose(model.body_ipos[1], mass.frame.com_B, atol=1e-7)
    np.testing.assert_allclose(inertia, mass.frame.inertia_B, atol=1e-6 * mass.frame.inertia_B[2, 2])


def test_sy_arm_volume_counts_the_central_overlap_once(seeds):
    spec, mass = seeds["SY250"]
    f = spec.frame
    w, end = f.arm_width, 0.125 + spec.motor.radius
    # Four boxes at 90° from the centre overlap pairwise in (w/2)² squares: union area 4wL − w².
    expected = f.density * f.arm_thickness * (4 * w * end - w * w)
    assert sum(mass.parts[f"arm{j}"].mass for j in range(1, 5)) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("name", ["NSY250", "HS200", "SY210"])
def test_arm_pieces_tile_the_union_of_arm_boxes(seeds, name):
    spec, _ = seeds[name]
    ang, lam, w = spec.arm_angles(), spec.arm_lengths, spec.frame.arm_width
    pieces = [arm_footprint(spec, j) for j in range(4)]
    pts = np.random.default_rng(0).uniform(-0.15, 0.15, size=(40000, 2))
    pts = np.vstack([pts, np.random.default_rng(1).uniform(-0.02, 0.02, size=(20000, 2))])  # dense at the hub

    def in_box(j):
        u = np.array([math.cos(ang[j]), math.sin(ang[j])])
        s, n = pts @ u, pts @ np.array([-u[1], u[0]])
        return (s >= 0) & (s <= lam[j] + spec.motor.radius) & (np.abs(n) <= w / 2)

    def in_convex(poly):
        e = np.roll(poly, -1, axis=0) - poly
        cross = e[:, 0][None] * (pts[:, 1][:, None] - poly[:, 1][None]) - e[:, 1][None] * (pts[:, 0][:, None] - poly[:, 0][None])
        return np.all(cross >= -1e-12, axis=1)

    union = np.any([in_box(j) for j in range(4)], axis=0)
    count = np.sum([in_convex(p) for p in pieces], axis=0)
    assert union.sum() > 1000
    # Every point of the union lies in exactly one piece, and nothing outside it in any piece.
    assert np.all(count[union] == 1) and np.all(count[~union] == 0)


def test_single_plate_inertia_matches_closed_form(seeds):
    spec, mass = seeds["SY220"]
    f = spec.frame
    a, b, c = f.plate_length, f.plate_width, f.bottom_plate_thickness
    m = f.density * a * b * c
    mp = mass.parts["bottom_plate"]
    assert mp.mass == pytest.approx(m, rel=1e-12)
    # Plate about its centre: Izz = m(a² + b²)/12, Ixx = m(b² + c²)/12, Iyy = m(a² + c²)/12.
    np.testing.assert_allclose(np.diag(mp.inertia_B), [m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                                                       m * (a * a + b * b) / 12], rtol=1e-9)
    np.testing.assert_allclose(mp.com_B, [0, 0, -f.arm_thickness / 2 - c / 2], atol=1e-15)


def test_single_arm_box_inertia_matches_closed_form():
    # An arm as a box L × w × t along 45°, centred at its midpoint: rotate the principal inertia
    # diag(m(w²+t²)/12, m(L²+t²)/12, m(L²+w²)/12) by Rz(45°) and compare with trimesh.
    L, w, t, rho = 0.139, 0.014, 0.005, 1550.0
    m = rho * L * w * t
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    mesh = box_mesh((L, w, t), (0, 0, 0))
    mesh.apply_transform(np.block([[R, np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]))
    mesh.apply_translation([c * L / 2, s * L / 2, 0])
    mp = mesh_mass_properties(mesh, m)
    principal = np.diag([m * (w * w + t * t) / 12, m * (L * L + t * t) / 12, m * (L * L + w * w) / 12])
    np.testing.assert_allclose(mp.inertia_B, R @ principal @ R.T, atol=1e-12)
    np.testing.assert_allclose(mp.com_B, [c * L / 2, s * L / 2, 0], atol=1e-12)
    # About the frame centre (the arm's root), rod-like: Izz = m(L² + w²)/12 + m(L/2)².
    assert mp.inertia_about([0, 0, 0])[2, 2] == pytest.approx(m * (L * L + w * w) / 12 + m * L * L / 4, rel=1e-9)


def test_combine_and_parallel_axis_closed_form():
    # Two 1 kg point-like cubes 2 m apart on x: Iyy = Izz = 2·(I_cube + 1·1²), Ixx = 2·I_cube.
    cube = 1.0 * (2 * 0.01 ** 2) / 12
    a = MassProperties(1.0, [1, 0, 0], np.eye(3) * cube)
    b = MassProperties(1.0, [-1, 0, 0], np.eye(3) * cube)
    both = combine([a, b])
    np.testing.assert_allclose(both.com_B, 0)
    np.testing.assert_allclose(np.diag(both.inertia_B), [2 * cube, 2 * cube + 2, 2 * cube + 2])
    np.testing.assert_allclose(parallel_axis(np.zeros((3, 3)), 2.0, [0, 0, 3])[0, 0], 18.0)
    moments, axes = both.principal()
    assert np.all(np.diff(moments) >= 0) and np.linalg.det(axes) == pytest.approx(1.0)


# ---------------------------------------------------------------------------- mass properties


def test_total_mass_is_the_sum_of_all_parts(seeds):
    spec, mass = seeds["HS210"]
    f, n = spec.frame, CYLINDER_SECTIONS
    plates = f.plate_length * f.plate_width * (f.bottom_plate_thickness + f.top_plate_thickness)
    arms = sum(polygon_area_centroid(arm_footprint(spec, j))[0] for j in range(4)) * f.arm_thickness
    polygon = 0.5 * n * math.sin(2 * math.pi / n) * (f.standoff_diameter / 2) ** 2  # 64-gon area
    standoffs = 4 * polygon * (f.arm_thickness + f.standoff_height) * f.standoff_density
    given = sum(c.mass for c in spec.components) + 4 * (spec.motor.mass + spec.prop.mass)
    assert mass.total.mass == pytest.approx(given + f.density * (plates + arms) + standoffs, rel=1e-9)
    assert mass.dry.mass == pytest.approx(mass.total.mass - spec.component("battery").mass, rel=1e-12)
    assert mass.frame.mass + sum(r.mass for r in mass.rotors) == pytest.approx(mass.total.mass, rel=1e-12)


def test_rotor_is_axisymmetric_with_realistic_inertia(seeds):
    spec, mass = seeds["SY250"]
    m, p = spec.motor, spec.prop
    # Bell: solid cylinder ½ m R²; propeller: rod of length D about its centre, m D²/12 (= disc of
    # radius D/√6). The cylinders are 64-gons carrying the given mass: their polar inertia is
    # (2 + cos(2π/n))/3 = 0.9984 of a true cylinder's (closed form for a regular n-gon).
    circle = 0.5 * m.bell_mass * m.radius ** 2 + p.mass * p.diameter ** 2 / 12
    polygon = circle * (2 + math.cos(2 * math.pi / CYLINDER_SECTIONS)) / 3
    for r, pos in zip(mass.rotors, spec.motor_positions_B()):
        assert r.inertia_B[2, 2] == pytest.approx(polygon, rel=1e-9)
        assert r.inertia_B[2, 2] == pytest.approx(circle, rel=2e-3)
        assert 5.6e-6 < r.inertia_B[2, 2] < 8e-6  # racer-5in.md: 5.64e-6 (UZH), 6–8e-6 estimated
        np.testing.assert_allclose(r.com_B[:2], pos[:2], atol=1e-15)  # on the motor axis
        assert r.inertia_B[0, 0] == r.inertia_B[1, 1]
        assert np.count_nonzero(r.inertia_B - np.diag(np.diag(r.inertia_B))) == 0
        assert r.mass == pytest.approx(m.bell_mass + p.mass)


def test_sy250_matches_paper_table_6(seeds):
    _, mass = seeds["SY250"]
    assert mass.dry.mass == pytest.approx(PAPER_MASS, rel=0.15)  # Table 6, taken as dry (no battery)
    assert 0.55 <= mass.total.mass <= 0.70  # racer-5in.md: real 5-inch racers all-up
    ratio = np.diag(mass.total.inertia_B) / PAPER_INERTIA
    assert np.all((ratio > 1 / 1.5) & (ratio < 1.5)), ratio


@pytest.mark.parametrize("name", NAMES)
def test_inertia_is_physical(seeds, name):
    _, mass = seeds[name]
    for r in mass.rotors:  # MuJoCo rejects bodies that violate Izz <= Ixx + Iyy
        assert r.inertia_B[2, 2] < r.inertia_B[0, 0] + r.inertia_B[1, 1]
    for mp in (mass.total, mass.dry, mass.frame):
        i = np.diag(mp.inertia_B)
        assert np.all(np.linalg.eigvalsh(mp.inertia_B) > 0)
        # Triangle inequalities; a nearly planar body has Izz close to Ixx + Iyy.
        assert i[2] <= i[0] + i[1] and i[0] <= i[1] + i[2] and i[1] <= i[0] + i[2]
        assert i[2] > 0.7 * (i[0] + i[1])  # not fully planar: the battery sits ~25 mm above the COM
        assert abs(mp.inertia_B[0, 1]) < 1e-12 and abs(mp.inertia_B[1, 2]) < 1e-12  # mirror-symmetric in y
        assert abs(mp.com_B[1]) < 1e-12


@pytest.mark.parametrize("name", [n for n in NAMES if n.startswith("SY")])
def test_sy_frames_have_zero_products_and_near_equal_roll_pitch(seeds, name):
    spec, mass = seeds[name]
    i = mass.total.inertia_B
    # Mirror symmetry in x and y (the VTX balances the nose camera): all products vanish.
    assert np.max(np.abs(i - np.diag(np.diag(i)))) < 1e-15  # round-off only (diagonal ~1e-3)
    assert abs(mass.total.com_B[0]) < 1e-12
    # The arm cross with motors and rotors alone has Ixx = Iyy exactly ...
    cross = combine([mass.parts[k] for k in mass.parts if k.startswith(("arm", "motor", "rotor"))])
    assert cross.inertia_B[0, 0] == pytest.approx(cross.inertia_B[1, 1], rel=1e-9)
    # ... the body (plates, battery, camera, VTX) is longer than wide, so Iyy exceeds Ixx, by < 30 %.
    assert i[0, 0] < i[1, 1] < 1.3 * i[0, 0]


@pytest.mark.parametrize("name", [n for n in NAMES if n.startswith("NSY")])
def test_nsy_frames_pitch_harder_than_they_roll(seeds, name):
    _, mass = seeds[name]
    i = mass.total.inertia_B
    assert i[1, 1] > 1.2 * i[0, 0]  # motors stretched along x


@pytest.mark.parametrize("name", [n for n in NAMES if n.startswith("HS")])
def test_hs_centre_of_mass_is_ahead_of_frame_centre(seeds, name):
    spec, mass = seeds[name]
    x = mass.total.com_B[0]
    # Independent: the SY layout has x_com = 0, so only motors and arms move it. Motor assembly
    # mass at each motor x plus each arm piece's shoelace first moment, over the total mass.
    per_motor = spec.motor.mass + spec.prop.mass
    moment = per_motor * spec.motor_positions_B()[:, 0].sum()
    for j in range(4):
        area, c = polygon_area_centroid(arm_footprint(spec, j))
        moment += spec.frame.density * spec.frame.arm_thickness * area * c[0]
    assert x == pytest.approx(moment / mass.total.mass, rel=1e-9)
    assert x > 0.5 * MM  # front arms at α/2 < 45° reach further forward than the rear ones
    rel = motor_positions_from_com(spec, mass)
    np.testing.assert_allclose(rel[:, 0], spec.motor_positions_B()[:, 0] - x)


# ---------------------------------------------------------------------------- loading and validation


def test_defaults_overrides_and_user_components():
    base = airframe_from_dict(seed_dict("SY230"), "t", PROP)
    data = seed_dict("SY230", components={"battery": {"mass_g": 150},
                                          "gopro": {"mass_g": 30, "size_mm": [60, 40, 30], "position_mm": [40, 0, 50]},
                                          "buzzer": {"mass_g": 2, "radius_mm": 6, "length_mm": 9,
                                                     "position_mm": [-50, 0, 10]},
                                          "motor": {"bell_mass_g": 12}, "propeller": {"mass_g": 4.5}},
                     frame={"arm_width_mm": 12, "standoff_height_mm": 30}, camera_uptilt_deg=45, props_out=True)
    spec = airframe_from_dict(data, "t", PROP)
    batt = spec.component("battery")
    assert batt.mass == pytest.approx(0.150) and batt.shape == base.component("battery").shape
    assert batt.position_B[2] == pytest.approx(base.component("battery").position_B[2] + 5 * MM)  # follows the frame
    assert spec.component("gopro").position_B == pytest.approx((0.040, 0.0, 0.050))
    assert spec.component("buzzer").shape.radius == pytest.approx(0.006)
    assert spec.motor.bell_mass == pytest.approx(0.012) and spec.prop.mass == pytest.approx(0.0045)
    assert spec.camera_uptilt == pytest.approx(45 * DEG) and spec.props_out
    np.testing.assert_array_equal(spec.spin_directions(), -base.spin_directions())
    assert spec.frame.arm_width == pytest.approx(0.012)
    parts = assembly_mass(spec).parts
    assert parts["gopro"].mass == pytest.approx(0.030) and parts["buzzer"].mass == pytest.approx(0.002)
    np.testing.assert_allclose(parts["gopro"].com_B, [0.040, 0, 0.050], atol=1e-12)
    assert isinstance(spec, AirframeSpec)


def test_wheelbase_limit_and_override():
    d = seed_dict("SY250", wheelbase_front_mm=310, wheelbase_rear_mm=310)
    raises(d, "wheelbase_front_mm = 310.0", "at most 300.0 mm", "max_wheelbase_mm")
    spec = airframe_from_dict({**d, "max_wheelbase_mm": 330}, "t", PROP)  # FAI 330 mm
    assert spec.max_wheelbase == pytest.approx(0.330)
    raises({**d, "max_wheelbase_mm": 305}, "at most 305.0 mm", "max_wheelbase_mm")
    raises(seed_dict("HS250", wheelbase_rear_mm=320), "wheelbase_rear_mm = 320.0")


@pytest.mark.parametrize("changes, fragments", [
    ({"colour": "red"}, ["colour", "unknown key"]),
    ({"frame": {"arm_length_mm": 3}}, ["frame.arm_length_mm", "unknown key"]),
    ({"components": {"battery": {"capacity_mah": 1500}}}, ["components.battery.capacity_mah", "unknown key"]),
    ({"components": {"motor": {"kv": 2550}}}, ["components.motor.kv", "unknown key"]),
    ({"shape": "X"}, ["shape = 'X'", "SY", "NSY", "HS"]),
    ({"alpha_deg": 85}, ["alpha_deg = 85.0", "90 for shape SY"]),
    ({"beta_deg": 100}, ["beta_deg = 100.0", "90 for shape SY"]),
    ({"shape": "NSY", "alpha_deg": 70, "beta_deg": 72}, ["beta_deg = 72.0", "equal to alpha_deg"]),
    ({"shape": "NSY"}, ["alpha_deg = 90.0", "less than 90", "SY"]),
    ({"shape": "HS", "alpha_deg": 70, "beta_deg": 80}, ["beta_deg = 80.0", "90 for shape HS"]),
    ({"shape": "HS"}, ["alpha_deg = 90.0", "less than 90 for shape HS"]),
    ({"alpha_deg": 0}, ["alpha_deg = 0.0", "strictly between 0 and 180"]),
    ({"alpha_deg": 180}, ["alpha_deg = 180.0", "strictly between 0 and 180"]),
    ({"beta_deg": -10}, ["beta_deg = -10.0", "strictly between 0 and 180"]),
    ({"wheelbase_front_mm": 0}, ["wheelbase_front_mm = 0.0", "> 0"]),
    ({"frame": {"arm_width_mm": 0}}, ["frame.arm_width_mm = 0", "> 0"]),
    ({"frame": {"density_kg_m3": -1550}}, ["frame.density_kg_m3", "> 0"]),
    ({"frame": {"plate_width_mm": 15}}, ["frame.plate_width_mm = 15.0", "standoff"]),
    ({"components": {"battery": {"mass_g": -5}}}, ["components.battery.mass_g = -5", "> 0"]),
    ({"components": {"camera": {"size_mm": [19, 0, 19]}}}, ["components.camera.size_mm[1]", "> 0"]),
    ({"components": {"motor": {"height_mm": 0}}}, ["components.motor.height_mm", "> 0"]),
    ({"components": {"propeller": {"mass_g": 0}}}, ["components.propeller.mass_g", "> 0"]),
    ({"components": {"vtx_rx": {"position_mm": [0, 0, 200]}}},
     ["components.vtx_rx.position_mm = [0.0, 0.0, 200.0]", "outside the frame", "z in ["]),
    ({"components": {"gps": {"mass_g": 8, "size_mm": [20, 20, 8], "position_mm": [-300, 0, 30]}}},
     ["components.gps.position_mm", "outside the frame"]),
    ({"components": {"gps": {"mass_g": 8, "position_mm": [0, 0, 30]}}}, ["components.gps.size_mm", "user component"]),
    ({"components": {"gps": {"size_mm": [1, 1, 1], "position_mm": [0, 0, 30]}}}, ["components.gps.mass_g", "required"]),
    ({"components": {"camera": {"size_mm": [19, 19, 19], "radius_mm": 5}}}, ["components.camera.size_mm", "not both"]),
    ({"components": {"camera": {"radius_mm": 5}}}, ["components.camera.length_mm", "together"]),
    ({"components": {"battery": {"position_mm": [0, 0]}}}, ["components.battery.position_mm", "3 numbers"]),
    ({"components": {"battery": 5}}, ["components.battery", "mapping"]),
    ({"frame": [1, 2]}, ["frame", "mapping"]),
    ({"name": "../evil"}, ["name = '../evil'", "letters, digits"]),
    ({"name": 250}, ["name = 250", "a string"]),
    ({"props_out": "yes"}, ["props_out = 'yes'", "true or false"]),
    ({"camera_uptilt_deg": 120}, ["camera_uptilt_deg = 120.0", "[-90, 90]"]),
    ({"alpha_deg": "ninety"}, ["alpha_deg = 'ninety'", "a number"]),
])
def test_validation_errors_name_file_key_and_what_is_allowed(changes, fragments):
    raises(seed_dict("SY250", **changes), *fragments)


def test_bad_propulsion_section_is_named_by_the_vehicle_loader():
    from racemj.vehicle import vehicle_from_dict

    with pytest.raises(RacemjError) as info:
        vehicle_from_dict(seed_dict("SY250", propulsion={"motor": "x"}), "test.yaml")
    assert str(info.value).startswith("test.yaml: ") and "propulsion.motor = 'x'" in str(info.value)


def test_missing_key_and_non_mapping():
    d = seed_dict("SY250")
    del d["beta_deg"]
    raises(d, "beta_deg = None", "required key missing")
    with pytest.raises(RacemjError, match="test.yaml"):
        airframe_from_dict([1, 2], "test.yaml", PROP)
    raises(seed_dict("SY250"), "propeller diameter", "> 0", prop=0.0)
