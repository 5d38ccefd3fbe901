# A short closed triangle (about 24 m) for the optimiser tests: one lap takes ~3 s of simulated time.
name: opt_tiny
description: "Tiny test triangle for racemj optimize tests"
laps: 1
start: {position: [-3, 0, 2.0], yaw_deg: 0}
waypoints:
  - [0, 0, 2.0]
  - [10, 0, 2.0]
  - [5, 6, 2.0]
