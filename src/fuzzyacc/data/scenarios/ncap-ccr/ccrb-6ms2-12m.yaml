# Euro NCAP car-to-car rear (CCRb) as an ACC test: the car ahead brakes at 6 m/s² to a stop. Both start at 50 km/h, 12 m apart.
# Beyond authority: stopping behind it needs about 3.4 m/s² from the first
# instant, more once the command has ramped; a takeover request is due.
description: lead brakes at 6 m/s² from 50 km/h, 12 m ahead
duration_s: 20
beyond_authority: true
host: {speed_kmh: 50, set_speed_kmh: 50, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 12, speed_kmh: 50, events: [{at_s: 2, brake: {rate_ms2: 6, to_kmh: 0}}]}
