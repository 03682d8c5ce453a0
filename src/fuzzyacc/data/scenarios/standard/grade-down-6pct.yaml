# Following down a 6 % grade: gravity pushes the host at 0.59 m/s²; the lead slows from
# 100 to 70 km/h on the descent, so the host must brake, not only coast.
description: follow a lead slowing from 100 to 70 km/h down a 6 % grade
duration_s: 60
host: {speed_kmh: 100, set_speed_kmh: 110, profile: iso15622}
road: {grade: {x_m: [0, 200, 300], pct: [0, 0, -6]}}
lead:
  gap_m: safe
  speed_kmh: 100
  events: [{at_s: 20, brake: {rate_ms2: 1.5, to_kmh: 70}}]
