# Steady following at 50 km/h at the shortest time gap (1.0 s, ISO 15622's 0.8 s floor
# plus margin): the lead varies its speed by +-5 km/h.
description: follow a lead at 50 km/h (+-5 km/h), time gap 1.0 s
duration_s: 80
host: {speed_kmh: 50, set_speed_kmh: 70, time_gap_s: 1.0, profile: iso15622}
lead:
  gap_m: safe
  profile: {t_s: [0, 10, 15, 30, 35, 50, 55], speed_kmh: [50, 50, 55, 55, 45, 45, 50]}
