# The lead (80 km/h) changes lane at 20 s and reveals a slower car at 50 km/h, then
# 120 m ahead of the host: the host slows to follow it.
description: the lead cuts out and reveals a car at 50 km/h
duration_s: 60
host: {speed_kmh: 80, set_speed_kmh: 100, profile: iso15622}
vehicles:
  - name: lead
    gap_m: safe
    speed_kmh: 80
    events: [{at_s: 20, cut_out: true}]
  - name: slower
    gap_m: 287              # 120 m ahead of the host when the lead leaves at 20 s
    speed_kmh: 50
