# Snow (adhesion 0.3 of dry: about 2.5 m/s² at most): the lead brakes at 1.5 m/s² from
# 70 to 20 km/h; the host, which does not know the road, must still stay off it.
description: on snow (adhesion 0.3), the lead brakes at 1.5 m/s² from 70 to 20 km/h
duration_s: 50
host: {speed_kmh: 70, set_speed_kmh: 80, profile: iso15622}
road: {adhesion: 0.3}
lead:
  gap_m: safe
  speed_kmh: 70
  events: [{at_s: 10, brake: {rate_ms2: 1.5, to_kmh: 20}}]
