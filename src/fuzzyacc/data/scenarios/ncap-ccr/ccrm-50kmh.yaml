# Euro NCAP car-to-car rear (CCRm) as an ACC test: a car at 20 km/h ahead, the host settles behind it. Both start 4 s to collision apart.
description: car at 20 km/h 33.3 m ahead, host at 50 km/h, 100 % overlap
duration_s: 30
host: {speed_kmh: 50, set_speed_kmh: 50, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 33.3, speed_kmh: 20, offset_m: 0.0}
