# Euro NCAP car-to-car rear (CCRs) as an ACC test: a stationary car ahead, the host stops behind it. Both start 4 s to collision apart.
description: stationary car 22.2 m ahead, host at 20 km/h, 100 % overlap
duration_s: 25
host: {speed_kmh: 20, set_speed_kmh: 20, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 22.2, speed_kmh: 0, offset_m: 0.0}
