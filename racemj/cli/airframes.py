"""``racemj airframes``, ``build``, ``inspect``, ``thrust-curve``: the airframe generator on the command line."""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import RacemjError
from .common import table as _table

VOLTAGE_LIMIT = 1.5
"""``thrust-curve --voltage`` may be at most this many times the airframe's full pack voltage."""


def cmd_airframes(args) -> int:
    import numpy as np

    from ..airframe.mass import assembly_mass
    from ..airframe.spec import seed_airframe_names
    from ..vehicle import load_vehicle

    names = list(seed_airframe_names()) + list(args.airframe_file or [])
    rows = []
    for name in names:
        v = load_vehicle(name)
        a, m = v.airframe, assembly_mass(v.airframe)
        i = np.diag(m.total.inertia_B)
        rows.append([a.name, a.shape, f"{a.wheelbase_front * 1e3:.0f}", f"{a.wheelbase_rear * 1e3:.0f}",
                     f"{np.degrees(a.alpha):.0f}", f"{np.degrees(a.beta):.0f}", f"{m.dry.mass * 1e3:.1f}",
                     f"{m.total.mass * 1e3:.1f}", f"{i[0] * 1e3:.3f}", f"{i[1] * 1e3:.3f}", f"{i[2] * 1e3:.3f}",
                     f"{a.prop_clearance() * 1e3:.1f}"])
    print(_table(rows, ["name", "shape", "W_a mm", "W_b mm", "α°", "β°", "dry g", "all-up g", "Ixx e-3", "Iyy e-3",
                        "Izz e-3", "prop gap mm"]))
    return 0


def cmd_build(args) -> int:
    from ..airframe.spec import seed_airframe_names
    from ..build import build_model
    from ..io import probe_dir
    from ..paths import seed_models_dir, user_models_dir
    from ..vehicle import check_user_name, load_vehicle

    names = list(args.names)
    if args.all:
        names += seed_airframe_names()
    names += list(args.airframe_file or [])
    if not names:
        raise RacemjError("build: name an airframe, give --airframe-file FILE, or use --all")
    if args.force and not args.out:
        raise RacemjError("--force: only with --out DIR (the shipped models are never overwritten)")
    vehicles = [load_vehicle(n) for n in names]  # validate everything before writing anything
    targets = []
    for v in vehicles:
        if v.is_seed:
            root = Path(args.out) if args.out else seed_models_dir("build")
        else:
            check_user_name(v, "--airframe-file", force=args.force)
            root = user_models_dir(args.out, "--out")
        targets.append((v, root / v.name))
    for _v, out in targets:
        probe_dir(out.parent, "--out")
    for v, out in targets:
        drone, scene = build_model(v, out)
        print(f"{v.name}: wrote {drone} and {scene}")
    return 0


def inspect_dict(name: str) -> dict:
    """Everything ``racemj inspect --json`` prints for one airframe."""
    from ..airframe.mass import assembly_mass, motor_positions_from_com
    from ..sim.simulator import Simulator
    from ..vehicle import load_vehicle

    v = load_vehicle(name)
    m = assembly_mass(v.airframe)
    sim = Simulator(v)
    sim.reset()
    g = sim.geometry
    return {
        "name": v.name, "shape": v.airframe.shape, "source": str(v.source),
        "mass_kg": m.total.mass, "dry_mass_kg": m.dry.mass, "com_m": m.total.com_B.tolist(),
        "inertia_kg_m2": m.total.inertia_B.tolist(),
        "mujoco": {"mass_kg": g.mass, "com_m": g.com_B.tolist(), "inertia_kg_m2": g.inertia_B.tolist()},
        "motor_positions_m": v.airframe.motor_positions_B().tolist(),
        "motor_positions_from_com_m": motor_positions_from_com(v.airframe, m).tolist(),
        "prop_clearance_mm": v.airframe.prop_clearance() * 1e3,
        "rotor_inertia_kg_m2": g.rotor_inertia.tolist(),
        "hover": sim.trim.as_dict(),
        "allocation": sim.allocation.tolist(),
        "mixer": sim.mixer.tolist(),
    }


def cmd_inspect(args) -> int:
    import numpy as np

    info = inspect_dict(args.name)
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    h = info["hover"]
    print(f"{info['name']} ({info['shape']}) from {info['source']}")
    print(f"  mass {info['mass_kg'] * 1e3:.1f} g (dry {info['dry_mass_kg'] * 1e3:.1f} g), "
          f"COM {np.round(np.array(info['com_m']) * 1e3, 2).tolist()} mm")
    mj = info["mujoco"]
    print(f"  inertia diag {np.round(np.diag(info['inertia_kg_m2']) * 1e3, 4).tolist()} e-3 kg·m² (trimesh); "
          f"compiled by MuJoCo: mass {mj['mass_kg'] * 1e3:.1f} g, "
          f"inertia diag {np.round(np.diag(mj['inertia_kg_m2']) * 1e3, 4).tolist()} e-3 kg·m²")
    print(f"  prop clearance {info['prop_clearance_mm']:.1f} mm")
    print("  motors (from COM, mm): " + "; ".join(f"{j + 1}: {np.round(np.array(p) * 1e3, 1).tolist()}"
                                              for j, p in enumerate(info["motor_positions_from_com_m"])))
    print(f"  hover: throttle {np.round(h['throttle'], 3).tolist()}, {np.round(h['rotor_speed_rpm'], 0).tolist()} rpm, "
          f"{np.round(h['current_a'], 2).tolist()} A, {h['electrical_power_w']:.0f} W, T/W {h['thrust_to_weight']:.2f}")
    print("  mixer [T1..T4] = M [T, τx, τy, τz] (N; N·m):")
    for j, row in enumerate(info["mixer"]):
        print(f"    m{j + 1}: " + "  ".join(f"{x:+9.3f}" for x in row))
    return 0


def cmd_thrust_curve(args) -> int:
    import numpy as np

    from ..conventions import GRAVITY
    from ..physics.steady import steady_rotor
    from ..vehicle import load_vehicle

    if args.plot:
        from ..io import check_output_file

        check_output_file(args.plot, "--plot", (".png",))
    v = load_vehicle(args.name)
    full = v.propulsion.battery.full_voltage
    volts = args.voltage if args.voltage is not None else full
    if not (0 < volts <= VOLTAGE_LIMIT * full):
        raise RacemjError(f"--voltage = {volts:g}: a supply voltage > 0 and <= {VOLTAGE_LIMIT:g} × the full "
                          f"{v.propulsion.battery.cells}S pack of {v.name} ({VOLTAGE_LIMIT * full:.1f} V); "
                          "for another pack set propulsion.battery.cells in the airframe file")
    u = np.linspace(0.0, 1.0, 11)
    s = steady_rotor(u, volts, v.propulsion)
    rows = [[f"{ui * 100:.0f}", f"{s.omega[k] * 60 / (2 * np.pi):.0f}", f"{s.thrust[k]:.2f}",
             f"{s.thrust[k] / GRAVITY * 1e3:.0f}", f"{s.motor_current[k]:.2f}", f"{s.supply_current[k]:.2f}"]
            for k, ui in enumerate(u)]
    print(f"{v.name}: static thrust per motor at a {volts:.2f} V supply (held)")
    print(_table(rows, ["throttle %", "rpm", "thrust N", "thrust g", "motor A", "supply A"]))
    if args.plot:
        from ..viz.plots import plot_thrust_curve

        uu = np.linspace(0, 1, 101)
        plot_thrust_curve(uu, steady_rotor(uu, volts, v.propulsion), f"{v.name}: static thrust curve at {volts:.2f} V",
                          args.plot)
        print(f"wrote {args.plot}")
    return 0


def _volts(text: str) -> float:
    from .common import number

    return number(text, "a supply voltage in V, > 0")


def register(sub) -> None:
    p = sub.add_parser("airframes", help="table of the 15 seed airframes (and user files)",
                       description="List the seed airframes with shape, wheelbases, arm angles, masses and inertia.")
    p.add_argument("--airframe-file", action="append", metavar="FILE", help="also list this airframe YAML file")
    p.set_defaults(func=cmd_airframes)

    p = sub.add_parser("build", help="generate MuJoCo models (MJCF) into models/<NAME>/",
                       description="Generate drone.xml (with the hover keyframe) and scene.xml for airframes. Seed "
                                   "airframes go to racemj's own models/ in a source checkout; user files go to "
                                   "./models/<NAME>/ of the working directory (or --out DIR), named by their YAML "
                                   "`name`, which may not be a seed airframe's (unless --force --out DIR).")
    p.add_argument("names", nargs="*", metavar="AIRFRAME", help="seed airframe names (e.g. SY250)")
    p.add_argument("--all", action="store_true", help="all 15 seed airframes")
    p.add_argument("--airframe-file", action="append", metavar="FILE", help="an airframe YAML file of your own")
    p.add_argument("--out", metavar="DIR", help="write into DIR/<NAME>/")
    p.add_argument("--force", action="store_true", help="with --out: allow a user file that takes a seed's name")
    p.set_defaults(func=cmd_build)

    p = sub.add_parser("inspect", help="mass properties, motor layout, hover trim and mixer of an airframe",
                       description="Mass, COM, inertia (trimesh and as MuJoCo compiled it), motor positions, hover "
                                   "trim (solved on the full model) and the mixer.")
    p.add_argument("name", metavar="AIRFRAME", help="seed airframe name or airframe YAML file")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_inspect)

    p = sub.add_parser("thrust-curve", help="static thrust, rpm and current against throttle",
                       description="Static bench curve of one motor + propeller of the airframe, supply held fixed.")
    p.add_argument("name", metavar="AIRFRAME", help="seed airframe name or airframe YAML file")
    p.add_argument("--voltage", type=_volts, metavar="V",
                   help=f"supply voltage, V, > 0 and <= {VOLTAGE_LIMIT:g} × the full pack (default: the full pack)")
    p.add_argument("--plot", metavar="FILE", help="also write a plot (.png)")
    p.set_defaults(func=cmd_thrust_curve)
