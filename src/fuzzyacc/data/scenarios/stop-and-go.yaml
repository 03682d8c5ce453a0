# Stop and go: the lead, at 50 km/h, brakes at 2 m/s^2 to a stop (6.94 s), stands for
# 15 s, and pulls away at 1.5 m/s^2 back to 50 km/h. The host starts settled behind it
# (at the safe distance) with a set speed of 60 km/h. It must stop 2-5 m behind the
# lead, hold there without creeping, and follow it off.
description: lead brakes at 2 m/s^2 from 50 km/h to a stop, stands 15 s, pulls away
duration_s: 60
host: {speed_kmh: 50, set_speed_kmh: 60}
lead:
  gap_m: safe
  profile:
    t_s:       [0, 5, 11.944, 26.944, 36.204]
    speed_kmh: [50, 50, 0, 0, 50]
