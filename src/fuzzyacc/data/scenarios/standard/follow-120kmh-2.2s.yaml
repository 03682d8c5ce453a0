# Steady following on the motorway at the longest selectable time gap (2.2 s).
description: follow a lead at 120 km/h (+-10 km/h), time gap 2.2 s
duration_s: 80
host: {speed_kmh: 120, set_speed_kmh: 130, time_gap_s: 2.2, profile: iso15622}
lead:
  gap_m: safe
  profile: {t_s: [0, 10, 18, 30, 40, 50, 58], speed_kmh: [120, 120, 130, 130, 110, 110, 120]}
