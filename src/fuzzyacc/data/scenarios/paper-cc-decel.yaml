# The paper's cruise-control deceleration test (its Figure 17).
# No vehicle ahead; the host cruises at 100 km/h when the set speed becomes 80 km/h.
description: CC, decelerate from 100 to a set speed of 80 km/h, no lead
duration_s: 30
host: {speed_kmh: 100, set_speed_kmh: 80, policy: paper}
reference:
  source: the paper, Figure 17 and text (reference/system.md)
  figure: 17
  figures:
    time_to_target_s: 6.7      # "deceleration phase 6.7 s"
    min_speed_kmh: 79.6
    final_speed_kmh: 80.0
    min_accel: -0.88           # "about -0.88 then -0.86; never below -1 m/s^2"
    max_accel: 0.15            # "after 6.7 s up to +0.15 (at 7 s)"
