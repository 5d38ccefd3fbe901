"""Gains for every airframe: the registry's designed gains, or a design on first use, cached per user.

Seed airframes carry their tuned gains in ``models/<NAME>/gains.yaml``. A user airframe file gets its
own on first use: :func:`ensure_gains` runs the control design (:func:`racemj.analysis.design.design_airframe`,
the same search as ``racemj design``) and caches the result in the per-user cache
(:func:`racemj.sim.models.user_gains_path`, keyed by the vehicle's content), never inside the package.
"""

from __future__ import annotations

import sys
import time

from ..control.gains import CascadeGains, save_gains
from ..sim.models import gains_for, saved_gains, user_gains_path
from ..vehicle import Vehicle


def ensure_gains(vehicle: Vehicle, *, quiet: bool = False) -> CascadeGains:
    """The vehicle's designed gains, designing and caching them first if a user airframe has none.

    Args:
        vehicle: the airframe and propulsion.
        quiet: no notice on stderr while designing.
    """
    gains = saved_gains(vehicle)
    if gains is not None or vehicle.is_seed:
        return gains if gains is not None else gains_for(vehicle)
    from .design import GAINS_HEADER, design_airframe
    from .requirements import load_requirements

    path = user_gains_path(vehicle)
    if not quiet:
        print(f"racemj: designing gains for {vehicle.name} (first use; cached in {path})", file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    req = load_requirements()
    result = design_airframe(vehicle, req)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_gains(result.gains, path, header=GAINS_HEADER.format(name=vehicle.name, req=req))
    if not quiet:
        print(f"racemj: gains designed in {time.perf_counter() - t0:.1f} s", file=sys.stderr, flush=True)
    return result.gains
