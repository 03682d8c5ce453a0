# The lead (80 km/h) changes lane and reveals a stopped car 100 m ahead of the host:
# stopping in 97 m from 80 km/h needs 2.5 m/s², within authority.
description: the lead cuts out at 80 km/h and reveals a stopped car 100 m ahead
duration_s: 45
host: {speed_kmh: 80, set_speed_kmh: 80, profile: iso15622}
vehicles:
  - name: lead
    gap_m: safe
    speed_kmh: 80
    events: [{at_s: 20, cut_out: true}]
  - name: stopped
    gap_m: 544.4            # 100 m ahead of the host when the lead leaves at 20 s
    speed_kmh: 0
