# Stop and go in a queue: the lead stops three times at 1.5-2.5 m/s² and pulls away
# again; the host stops 2-5 m behind, holds, and follows it off.
description: three stops and starts behind a lead in a queue (30 km/h)
duration_s: 120
host: {speed_kmh: 30, set_speed_kmh: 50, profile: iso15622}
lead:
  gap_m: safe
  speed_kmh: 30
  events:
    - {at_s: 10, brake: {rate_ms2: 1.5, to_kmh: 0}}
    - {at_s: 25, accelerate: {rate_ms2: 1.0, to_kmh: 35}}
    - {at_s: 45, brake: {rate_ms2: 2.5, to_kmh: 0}}
    - {at_s: 55, accelerate: {rate_ms2: 1.5, to_kmh: 20}}
    - {at_s: 70, brake: {rate_ms2: 2.0, to_kmh: 0}}
    - {at_s: 90, accelerate: {rate_ms2: 1.2, to_kmh: 40}}
