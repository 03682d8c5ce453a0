# The paper's cut-in test (its Figure 20).
# The host cruises at its set speed of 80 km/h; at 5 s a car at 80 km/h cuts in 30 m
# ahead and keeps its speed. [chosen] the cut-in is instantaneous (the radar sees the
# car from the moment it is in lane).
description: FC, a car at 80 km/h cuts in 30 m ahead of the host cruising at 80 km/h
duration_s: 35
host: {speed_kmh: 80, set_speed_kmh: 80, policy: paper}
lead:
  gap_m: 30
  in_lane_s: [5, null]
  profile: {t_s: [0], speed_kmh: [80]}
reference:
  source: the paper, Figure 20 and text (reference/system.md)
  figure: 20
  figures:
    min_speed_kmh: 70.0
    time_of_min_speed_s: 11.3
    time_back_to_target_s: 30.06
    final_gap_m: 79.19
    max_accel: 0.31
    min_accel: -0.5
