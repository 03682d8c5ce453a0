# Euro NCAP car-to-car rear (CCRs) as an ACC test: a stationary car ahead, the host stops behind it. Both start 4 s to collision apart.
# The target stands 0.9 m off the lane's centre (50 % overlap).
description: stationary car 33.3 m ahead, host at 30 km/h, 50 % overlap
duration_s: 25
host: {speed_kmh: 30, set_speed_kmh: 30, profile: iso15622}
road: {lanes: 1, lane_width_m: 3.5}
lead: {gap_m: 33.3, speed_kmh: 0, offset_m: 0.9}
