# The simulated FPV pilot (racemj.guidance.PilotParams). Units are in the key names.
# The pilot points the nose at the present target waypoint (eq 9), flies straight at it,
# and takes the next waypoint when closer than switch_radius_m (eq 8) or through its gate.
# Throttle management: speed rises at accel_m_s2 towards top_speed_m_s and is braked at
# brake_decel_m_s2 so that each waypoint is reached at its turn-entry speed
#   v_turn = sqrt(lateral_accel_limit * turn_excursion / (1 - cos(turn angle))),
# clipped to [min_turn_speed_m_s, top_speed_m_s]. The tilt limit is the controller's (gains max_tilt_deg).

switch_radius_m: 0.25            # eq 8 (the paper: 0.25 m)
top_speed_m_s: 30.0              # on straights; 5-inch racers reach 20-40 m/s, our straights are <= 50 m
accel_m_s2: 10.0                 # throttle-up rate of the speed command
brake_decel_m_s2: 10.0           # planned braking before a turn
lateral_accel_limit_m_s2: 6.0    # accepted in turns (about 31 deg of bank)
turn_excursion_m: 1.0            # accepted swing-wide past a waypoint
min_turn_speed_m_s: 2.0
yaw_rate_limit_deg_s: 360.0      # nose (yaw reference) slew limit
velocity_gain_per_s: 6.0         # acceleration command per m/s of velocity error
