# Euro NCAP car-to-car rear (CCRb) as an ACC test: the car ahead brakes at 2 m/s² to a stop. Both start at 50 km/h, 12 m apart.
description: lead brakes at 2 m/s² from 50 km/h, 12 m ahead
duration_s: 20
host: {speed_kmh: 50, set_speed_kmh: 50, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 12, speed_kmh: 50, events: [{at_s: 2, brake: {rate_ms2: 2, to_kmh: 0}}]}
