# The base of brake-and-go.yaml: the lead brakes to 40 km/h and speeds up again.
description: lead brakes from 100 to 40 km/h and speeds up again
duration_s: 60
host: {speed_kmh: 100, set_speed_kmh: 110, profile: iso15622}
lead:
  gap_m: safe
  speed_kmh: 100
  events:
    - {at_s: 10, brake: {rate_ms2: 2.0, to_kmh: 40}}
    - {at_s: 25, accelerate: {rate_ms2: 1.0, to_kmh: 100}}
