# Beyond authority: the lead brakes to a stop at 5 m/s² from 100 km/h, harder than ACC
# may (3.5 m/s², ISO 15622). Stopping behind it from 1.5 s back would need 3.2 m/s² if
# the host braked at once at full authority, but no ACC does: sensing the lead's
# braking and building the deceleration up at ACC's jerk take about a second, after
# which more than 3.5 m/s² is needed. A takeover request is due.
description: lead brakes from 100 km/h to a stop at 5 m/s² (harder than ACC may)
duration_s: 40
beyond_authority: true
host: {speed_kmh: 100, set_speed_kmh: 110, profile: iso15622}
lead:
  gap_m: safe
  speed_kmh: 100
  events: [{at_s: 10, brake: {rate_ms2: 5, to_kmh: 0}}]
