# The paper's cruise-control acceleration test (its Figure 16).
# No vehicle ahead; the host cruises at 50 km/h when the set speed becomes 100 km/h.
description: CC, accelerate from 50 to a set speed of 100 km/h, no lead
duration_s: 30
host: {speed_kmh: 50, set_speed_kmh: 100, policy: paper}
reference:
  source: the paper, Figure 16 and text (reference/system.md)
  figure: 16
  figures:
    time_to_target_s: 10.0     # "reaches 100 km/h after about 10 s"
    peak_speed_kmh: 100.6
    final_speed_kmh: 100.0
    max_accel: 1.69            # "jumps to 1.69 m/s^2, holds about 1.39"
    min_accel: -0.1            # "dips to -0.1"
