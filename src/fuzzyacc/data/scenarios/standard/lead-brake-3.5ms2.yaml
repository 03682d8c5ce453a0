# The lead brakes to a stop at 3.5 m/s² from 100 km/h, the host following at 1.5 s.
# Stopping behind where the lead stops needs 2.49 m/s² at the start: within authority.
description: lead brakes from 100 km/h to a stop at 3.5 m/s²
duration_s: 40
host: {speed_kmh: 100, set_speed_kmh: 110, profile: iso15622}
lead:
  gap_m: safe
  speed_kmh: 100
  events: [{at_s: 10, brake: {rate_ms2: 3.5, to_kmh: 0}}]
