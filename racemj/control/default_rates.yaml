# racemj default rates profile: Betaflight 4.x defaults, with Betaflight's own CLI names and units.
# Sources (betaflight/betaflight src/main): fc/controlrate_profile.c (actual 7/67/0, rate limits 1998),
# pg/motor.c (dshot_idle_value 550 = 5.5 %), TPA 65 % from 1350 us in tpa_mode D (only D attenuated).
# airmode: Betaflight switches it with a mode or a feature; racers fly with it on, so it is on here.
rates_type: actual
roll_rc_rate: 7       # centre sensitivity / 10: 70 deg/s
pitch_rc_rate: 7
yaw_rc_rate: 7
roll_srate: 67        # max rate / 10: 670 deg/s
pitch_srate: 67
yaw_srate: 67
roll_expo: 0          # expo x 100
pitch_expo: 0
yaw_expo: 0
roll_rate_limit: 1998 # setpoint limit, deg/s
pitch_rate_limit: 1998
yaw_rate_limit: 1998
airmode: true
dshot_idle_value: 550 # 0.01 % of the motor range: 5.5 %
tpa_mode: D
tpa_rate: 65          # % attenuation at full throttle
tpa_breakpoint: 1350  # us
