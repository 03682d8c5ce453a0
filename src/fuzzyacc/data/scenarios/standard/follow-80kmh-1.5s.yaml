# Steady following at 80 km/h at the default time gap (1.5 s).
description: follow a lead at 80 km/h (+-8 km/h), time gap 1.5 s
duration_s: 80
host: {speed_kmh: 80, set_speed_kmh: 100, time_gap_s: 1.5, profile: iso15622}
lead:
  gap_m: safe
  profile: {t_s: [0, 10, 16, 30, 38, 50, 56], speed_kmh: [80, 80, 88, 88, 72, 72, 80]}
