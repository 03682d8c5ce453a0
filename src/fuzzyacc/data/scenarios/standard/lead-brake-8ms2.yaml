# Beyond authority: the lead brakes at 8 m/s² (an emergency stop) from 100 km/h; staying
# off it needs 4.2 m/s², more than ACC may command: a takeover request is due.
description: lead brakes from 100 km/h to a stop at 8 m/s² (needs 4.2 m/s²)
duration_s: 30
beyond_authority: true
host: {speed_kmh: 100, set_speed_kmh: 110, profile: iso15622}
lead:
  gap_m: safe
  speed_kmh: 100
  events: [{at_s: 10, brake: {rate_ms2: 8, to_kmh: 0}}]
