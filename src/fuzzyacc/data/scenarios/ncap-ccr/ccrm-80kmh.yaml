# Euro NCAP car-to-car rear (CCRm) as an ACC test: a car at 20 km/h ahead, the host settles behind it. Both start 4 s to collision apart.
description: car at 20 km/h 66.7 m ahead, host at 80 km/h, 100 % overlap
duration_s: 30
host: {speed_kmh: 80, set_speed_kmh: 80, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 66.7, speed_kmh: 20, offset_m: 0.0}
