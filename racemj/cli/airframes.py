"""``racemj airframes``, ``build``, ``inspect``, ``thrust-curve``: the airframe generator on the command line."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..airframe.mass import assembly_mass, motor_positions_from_com
from ..airframe.spec import seed_airframe_names
from ..errors import RacemjError
from ..paths import MODELS_DIR
from ..vehicle import load_vehicle


def _table(rows: list[list], header: list[str]) -> str:
    cells = [header] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def cmd_airframes(args) -> int:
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
    from ..build import build_model

    names = list(args.names)
    if args.all:
        names += seed_airframe_names()
    names += list(args.airframe_file or [])
    if not names:
        raise RacemjError("build: name an airframe, give --airframe-file F, or use --all")
    vehicles = [load_vehicle(n) for n in names]  # validate everything before writing anything
    for v in vehicles:
        out = Path(args.out) / v.name if args.out else MODELS_DIR / v.name
        drone, scene = build_model(v, out)
        print(f"{v.name}: wrote {drone} and {scene}")
    return 0


def inspect_dict(name: str) -> dict:
    """Everything ``racemj inspect --json`` prints for one airframe."""
    from ..sim.simulator import Simulator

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
    info = inspect_dict(args.name)
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    h = info["hover"]
    print(f"{info['name']} ({info['shape']}) from {info['source']}")
    print(f"  mass {info['mass_kg'] * 1e3:.1f} g (dry {info['dry_mass_kg'] * 1e3:.1f} g), "
          f"COM {np.round(np.array(info['com_m']) * 1e3, 2).tolist()} mm")
    print(f"  inertia diag {np.round(np.diag(info['inertia_kg_m2']) * 1e3, 4).tolist()} e-3 kg·m²")
    print(f"  prop clearance {info['prop_clearance_mm']:.1f} mm")
    print("  motors (from COM, mm): " + "; ".join(f"{j + 1}: {np.round(np.array(p) * 1e3, 1).tolist()}"
                                              for j, p in enumerate(info["motor_positions_from_com_m"])))
    print(f"  hover: throttle {np.round(h['throttle'], 3).tolist()}, {np.round(h['rotor_speed_rpm'], 0).tolist()} rpm, "
          f"{np.round(h['current_a'], 2).tolist()} A, {h['electrical_power_w']:.0f} W, T/W {h['thrust_to_weight']:.2f}")
    return 0


def cmd_thrust_curve(args) -> int:
    from ..physics.steady import steady_rotor

    v = load_vehicle(args.name)
    volts = args.voltage if args.voltage is not None else v.propulsion.battery.full_voltage
    if not volts > 0:
        raise RacemjError(f"--voltage = {volts}: a supply voltage > 0 V")
    u = np.linspace(0.0, 1.0, 11)
    s = steady_rotor(u, volts, v.propulsion)
    rows = [[f"{ui * 100:.0f}", f"{s.omega[k] * 60 / (2 * np.pi):.0f}", f"{s.thrust[k]:.2f}",
             f"{s.thrust[k] / 9.81 * 1e3:.0f}", f"{s.motor_current[k]:.2f}", f"{s.supply_current[k]:.2f}"]
            for k, ui in enumerate(u)]
    print(f"{v.name}: static thrust per motor at a {volts:.2f} V supply (held)")
    print(_table(rows, ["throttle %", "rpm", "thrust N", "thrust g", "motor A", "supply A"]))
    if args.plot:
        from matplotlib.figure import Figure

        uu = np.linspace(0, 1, 101)
        ss = steady_rotor(uu, volts, v.propulsion)
        fig = Figure(figsize=(7, 4.5), layout="constrained")
        ax = fig.subplots()
        ax.plot(uu * 100, ss.thrust, label="thrust (N)")
        ax.plot(uu * 100, ss.supply_current, label="supply current (A)")
        ax.plot(uu * 100, ss.omega * 60 / (2 * np.pi) / 1000, label="speed (krpm)")
        ax.set_xlabel("throttle (%)")
        ax.set_title(f"{v.name}: static thrust curve at {volts:.2f} V")
        ax.legend()
        ax.grid(alpha=0.3)
        Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot, dpi=110)
        print(f"wrote {args.plot}")
    return 0


def register(sub) -> None:
    p = sub.add_parser("airframes", help="table of the 15 seed airframes (and user files)",
                       description="List the seed airframes with shape, wheelbases, arm angles, masses and inertia.")
    p.add_argument("--airframe-file", action="append", metavar="F", help="also list this airframe YAML file")
    p.set_defaults(func=cmd_airframes)

    p = sub.add_parser("build", help="generate MuJoCo models (MJCF) into models/<NAME>/",
                       description="Generate drone.xml (with the hover keyframe) and scene.xml for airframes.")
    p.add_argument("names", nargs="*", metavar="NAME", help="seed airframe names (e.g. SY250)")
    p.add_argument("--all", action="store_true", help="all 15 seed airframes")
    p.add_argument("--airframe-file", action="append", metavar="F", help="an airframe YAML file of your own")
    p.add_argument("--out", metavar="DIR", help="write into DIR/<NAME>/ instead of models/<NAME>/")
    p.set_defaults(func=cmd_build)

    p = sub.add_parser("inspect", help="mass properties, motor layout, hover trim and mixer of an airframe",
                       description="Mass, COM, inertia (trimesh and as MuJoCo compiled it), motor positions, hover "
                                   "trim (solved on the full model) and the mixer.")
    p.add_argument("name", metavar="NAME|FILE")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_inspect)

    p = sub.add_parser("thrust-curve", help="static thrust, rpm and current against throttle",
                       description="Static bench curve of one motor + propeller of the airframe, supply held fixed.")
    p.add_argument("name", metavar="NAME|FILE")
    p.add_argument("--voltage", type=float, help="supply voltage, V (default: the full battery)")
    p.add_argument("--plot", metavar="F.png", help="also write a plot")
    p.set_defaults(func=cmd_thrust_curve)
