# The paper's following test (its Figure 19).
# The lead goes from 30 to 90 km/h in three stages, reaching 90 within 45 s, then slows
# to 70 km/h and holds. Choices the paper leaves open [chosen]: the stage timing (ramps
# 5-15 s, 20-30 s, 35-45 s; down 55-60 s); the set speed (120 km/h, above every lead
# speed, so the FC is in charge throughout); the initial gap (the safe distance at
# 30 km/h: the host starts settled behind the lead).
description: FC, follow a lead accelerating 30 -> 90 km/h in three stages, then to 70
duration_s: 70
host: {speed_kmh: 30, set_speed_kmh: 120, policy: paper}
lead:
  gap_m: safe
  profile:
    t_s:       [0, 5, 15, 20, 30, 35, 45, 55, 65, 70]
    speed_kmh: [30, 30, 50, 50, 70, 70, 90, 90, 70, 70]
reference:
  source: the paper, Figure 19 and text (reference/system.md)
  figure: 19
  figures:
    lead_lag_s: 5.0            # "host reaches 90 km/h about 5 s after the lead"
    max_accel: 1.786
    min_accel: -0.581
