"""The published Split-S benchmark problem, as published: uzh-rpg/rpg_time_optimal (Foehn et al., "Time-optimal
planning for quadrotor waypoint flight", Science Robotics 2021; reference/racing-limits.md). Its quadrotor
(CPC_QUAD) starts at rest at [-5, 4.5, 1.2] and passes within 0.3 m of each of the 7 gate centres of split_s once,
in order, ending at the last; z ≥ 0.5 m (its ``src/planner.py``). The plan is re-integrated by this suite's own
check (tests/test_plan_flyable.py)."""

from __future__ import annotations

import numpy as np
import pytest

from racemj.planning.model import load_planner_model
from racemj.planning.plan import BENCHMARK_GATE_SPHERE_M, benchmark_settings, node_convergence, plan_standing_start
from racemj.tracks import load_track
from test_plan_flyable import SAMPLING_SLACK, assert_flyable, fine_path

PUBLIC_SOLVER_S = {140: 8.10, 280: 7.07}
"""The public solver's own answers to this problem at 140 and 280 nodes (20 and 40 per gate), s, as the reviewer
measured them running rpg_time_optimal: quoted, for the README's comparison; not asserted against."""


def test_benchmark_settings_are_the_published_problem():
    s = benchmark_settings(nodes=20)
    assert s.gate_spheres == BENCHMARK_GATE_SPHERE_M == 0.3 and not s.obstacles and s.min_altitude == 0.5
    assert s.nodes * load_track("split_s").n_waypoints == 140  # the public solver's 20 nodes per gate


@pytest.mark.slow
def test_split_s_benchmark_standing_start_is_flyable_and_converged(tmp_path):
    m, track = load_planner_model("CPC_QUAD"), load_track("split_s")
    settings = benchmark_settings(nodes=20)
    r = plan_standing_start(m, track, settings=settings, cache_folder=tmp_path)
    s = r.summary
    assert s["segment"] == "standing" and len(s["leg_times_s"]) == track.n_waypoints and s["ok"]
    # this suite's own re-integration: floor, thrust, rates; and within 0.3 m of every gate centre, in order
    assert_flyable(m, track, r.trajectory, radius=m.radius, segment="standing", obstacles=False)
    xs, _ = fine_path(m, r.trajectory)
    p = xs[..., 0:3].reshape(-1, 3)
    start = 0
    for wp in range(track.n_waypoints):
        d = np.linalg.norm(p[start:] - track.waypoints_W[wp], axis=1)
        inside = np.nonzero(d <= BENCHMARK_GATE_SPHERE_M + SAMPLING_SLACK)[0]
        assert inside.size, f"gate {wp + 1}: closest {d.min():.3f} m, the sphere is {BENCHMARK_GATE_SPHERE_M} m"
        start += int(inside[0])
    # the full model cannot beat its point-mass relaxation (the same thrust ball, no attitude to turn)
    assert s["time_s"] >= s["stages"]["point_mass"]["time_s"] * (1 - 1e-3)
    # and the time is a property of the problem, not of the node count: 40 per gate (280 nodes) moves it < 0.5 %
    conv = node_convergence(m, track, r, settings, cache_folder=tmp_path)
    assert conv["converged"] and conv["doubled_check_ok"], conv
