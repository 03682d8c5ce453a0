# Beyond authority: at 100 km/h the lead swerves 60 m before a stopped car; stopping in
# 57 m needs 6.8 m/s². A takeover request is due.
description: the lead cuts out at 100 km/h 60 m before a stopped car (needs 6.8 m/s²)
duration_s: 35
beyond_authority: true
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
vehicles:
  - name: lead
    gap_m: safe
    speed_kmh: 100
    events: [{at_s: 20, cut_out: true}]
  - name: stopped
    gap_m: 615.6            # 60 m ahead of the host when the lead leaves at 20 s
    speed_kmh: 0
