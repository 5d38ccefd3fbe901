# racemj track file. Units: metres and degrees, in keys that say so; world frame ENU (x east,
# y north, z up); yaw is measured from +x towards +y (counter-clockwise seen from above).
#
#   name:          short name (default: the file name without .yaml)
#   description:   one line for people
#   laps:          laps to fly, an integer >= 1 (default 1)
#   start:         {position: [x, y, z], yaw_deg}; default: 3 m back from waypoint 1 along the
#                  segment last -> first, at waypoint 1's altitude, facing waypoint 1. z >= 0
#                  (z = 0 starts on the ground); the runner takes off from here.
#   waypoints:     [[x, y, z], ...] gate centres, flown in order as a closed circuit (after the
#                  last comes the first); at least 3; altitude z > 0; consecutive points
#                  (the last and the first too) at least 0.5 m apart in the top view.
#                  Waypoints are numbered from 1, as in the paper.
#   gate_defaults: {width_m, height_m, pole_radius_m} for every gate below
#                  (default 2.0 m clear width, 1.8 m height, 0.05 m pole radius)
#   gates:         'none' (default), 'all' (a gate at every waypoint), or a list of
#                  {waypoint: number 1..N, yaw_deg, width_m, height_m, pole_radius_m, pole_height_m}.
#                  yaw_deg is the flight direction through the gate (default: the bisector of
#                  the arrival and departure directions); width_m is the clear opening between
#                  the two side poles, height_m the opening's height about the waypoint;
#                  pole_height_m defaults to the top of the opening.
# Checks: unknown keys are rejected; every pole must stand more than pole radius + 0.3 m
# (top view) from every flight segment.

name: e
description: "Outline of a capital E (20 m x 24 m, 4 m strokes, three arms); 8 left and 4 right 90 deg turns (144 m)"
laps: 1
start: {position: [17, 0, 2.0], yaw_deg: 0}
waypoints:
  - [20, 0, 2.0]  # 1
  - [20, 4, 2.0]  # 2
  - [4, 4, 2.0]  # 3
  - [4, 10, 2.0]  # 4
  - [16, 10, 2.0]  # 5
  - [16, 14, 2.0]  # 6
  - [4, 14, 2.0]  # 7
  - [4, 20, 2.0]  # 8
  - [20, 20, 2.0]  # 9
  - [20, 24, 2.0]  # 10
  - [0, 24, 2.0]  # 11
  - [0, 0, 2.0]  # 12
gate_defaults: {width_m: 2.0, height_m: 1.8, pole_radius_m: 0.05}
gates: all
