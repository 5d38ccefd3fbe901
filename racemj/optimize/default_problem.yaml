# racemj optimisation problem (racemj optimize --problem FILE). Units are in the key names.
# Every key is optional except `variables`; unknown keys are refused with the file and key named.
#
# variables: a [min, max] range or one fixed value per design variable (see racemj/optimize/encoding.py for
#   the rules that turn them into an airframe YAML: the shape rules of racemj/airframe/spec.py hold by
#   construction, KV scales the motor winding, the capacity and cells set the battery's mass and size).
#   shape is a list of shapes to choose from (SY, NSY, HS).
# objectives: any subset of lap_time (s, over the tracks: lap_time_mode mean or worst), energy_per_lap (Wh),
#   mass (all-up, kg), peak_current (largest per-motor current on any track, A), effort (largest
#   |commanded motor voltage - hover voltage| on any leg of any track, V: the paper's Table 13). All minimised.
# pilot: auto (= envelope: each candidate flown at its own envelope, racemj.guidance.envelope), envelope, limit or paper.
name: default
variables:
  shape: [SY, NSY, HS]
  wheelbase_front_mm: [200, 300]   # W_a (SPEC §2); the racing limit is 300 mm
  wheelbase_rear_mm: [200, 300]    # W_b
  alpha_deg: [60, 85]              # NSY: alpha = beta; HS: beta = 90; SY ignores it (90/90)
  arm_width_mm: [8, 20]
  arm_thickness_mm: [3, 6]
  prop_diameter_in: [3.0, 6.0]
  prop_pitch_ratio: [0.6, 1.0]     # pitch / diameter (a 5 x 4.3 in prop is 0.86)
  kv_rpm_per_v: [1500, 3500]
  cells: [3, 6]                    # integer
  capacity_mah: [650, 2200]
objectives: [lap_time, energy_per_lap, mass]
lap_time_mode: mean
tracks: [square, e, i]
laps: 1
pilot: auto
constraints:
  thrust_to_weight_min: 2.0        # static full throttle at the sagged pack voltage, soc below
  thrust_to_weight_soc: 0.5
  pack_c_rate_max: 100.0           # static full-throttle pack current / capacity (fresh racing packs: 75-120 C)
  gate_misses_max: 0
optimizer:
  pop: 40
  gen: 25
