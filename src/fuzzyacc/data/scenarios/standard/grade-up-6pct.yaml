# Following up a 6 % grade: the road climbs from 200 m on; the lead holds 80 km/h then
# slows to 60 km/h on the climb.
description: follow a lead at 80 km/h up a 6 % grade
duration_s: 60
host: {speed_kmh: 80, set_speed_kmh: 100, profile: iso15622}
road: {grade: {x_m: [0, 200, 300], pct: [0, 0, 6]}}
lead:
  gap_m: safe
  speed_kmh: 80
  events: [{at_s: 30, brake: {rate_ms2: 1.0, to_kmh: 60}}]
