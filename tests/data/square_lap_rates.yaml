# Rates profile of tests/data/square_lap_sticks.csv (scripts/record_square_sticks.py): Betaflight's
# defaults (actual 7/67/0) with the max rate raised to 800 deg/s on every axis, because the FPV pilot's
# lap asks up to ~730 deg/s of yaw rate in the turns, beyond the default 670 deg/s at full stick.
rates_type: actual
roll_srate: 80
pitch_srate: 80
yaw_srate: 80
