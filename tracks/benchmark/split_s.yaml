# racemj track file (schema: tracks/square.yaml's header). A published time-optimal planning
# benchmark, for `racemj optimal`; the paper's FPV pilot does not fly it (its eq-8 switch measures
# top-view distance and cannot tell the stacked gates 4 and 5 apart), so it lives in
# tracks/benchmark/ and is not among the five swept tracks.
#
# Gate centres and start: uzh-rpg/rpg_time_optimal `tracks/track.yaml` (Foehn et al., Science
# Robotics 2021), via reference/racing-limits.md. Openings: 2.4 m square as in FSC-Lab/TOGT-Planner
# `race_uzh_7g_multiprisma.yaml` (which also mixes triangle, pentagon, hexagon and ball gates; we use
# rectangles throughout). The openings may not reach below the ground: gate 2 (centre 1.0 m up) is
# 2.0 m high and gate 5 (0.8 m up) 1.6 m high, each from the ground up; the others are 2.4 m.
#
# Yaw (the flight direction through a gate): the default, the bisector of the arrival and
# departure directions, for gates 1, 2, 3, 6, 7. Gates 4 and 5 stand one above the other in the
# same frame and are flown in opposite directions (the split-S: through 4 heading west, half a loop
# down, back through 5 heading east); their neighbours give no top-view direction, so their yaws
# are given: 180 deg and 0 deg, TOGT's orientations of those two gates (the arrival at gate 4 from
# gate 3 is 188 deg, the departure from gate 5 to gate 6 is 29 deg).

name: split_s
description: "Split-S benchmark (Foehn et al. 2021; TOGT-Planner): 7 gates, 4 above 5, 2.4 m openings (71 m gate-to-gate polygon)"
laps: 2
start: {position: [-5.0, 4.5, 1.2], yaw_deg: 0}
waypoints:
  - [-1.1, -1.6, 3.6]   # 1
  - [9.2, 6.6, 1.0]     # 2
  - [9.2, -4.0, 1.2]    # 3
  - [-4.5, -6.0, 3.5]   # 4
  - [-4.5, -6.0, 0.8]   # 5, directly below 4
  - [4.75, -0.9, 1.2]   # 6
  - [-2.8, 6.8, 1.2]    # 7
gate_defaults: {width_m: 2.4, height_m: 2.4, pole_radius_m: 0.05}
gates:
  - {waypoint: 1}
  - {waypoint: 2, height_m: 2.0}
  - {waypoint: 3}
  - {waypoint: 4, yaw_deg: 180}
  - {waypoint: 5, yaw_deg: 0, height_m: 1.6}
  - {waypoint: 6}
  - {waypoint: 7}
