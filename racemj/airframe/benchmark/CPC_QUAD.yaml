# The quadrotor of the time-optimal planning benchmark (uzh-rpg/rpg_time_optimal `quads/quad.yaml`,
# Foehn et al., Science Robotics 2021), as quoted in reference/racing-limits.md. A planner model
# only (racemj.planning.quad_model_from_file): it has no geometry or propulsion to simulate.
# Rate limits are as published: 15 rad/s roll/pitch and 0.3 rad/s yaw (the yaw limit is that
# small in the reference; it keeps the heading nearly fixed).
# Not in the reference, our assumptions: rotor_tau_s 0.03 s (the 20-40 ms of real 5-inch motors,
# SPEC section 3), no body drag and a zero minimum thrust (the reference model has neither).
name: CPC_QUAD
mass_kg: 0.85
arm_length_m: 0.15               # X layout: motors at +-45 deg and +-135 deg from the nose
inertia_diag_kg_m2: [1.0e-3, 1.0e-3, 1.7e-3]
thrust_to_weight: 3.3            # per-rotor limit 3.3 m g / 4
thrust_min_n: 0.0
k_q_over_k_t_m: 0.05
rotor_tau_s: 0.03
cda_m2: [0.0, 0.0, 0.0]
rate_max_rad_s: [15.0, 15.0, 0.3]
source: "rpg_time_optimal quads/quad.yaml (via reference/racing-limits.md)"
