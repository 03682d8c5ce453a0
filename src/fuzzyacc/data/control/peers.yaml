# Peer controllers' parameters (reference/standards-and-peers.md).
#
# SUMO's "ACC" car-following model: Milanes & Shladover (2014) as SUMO's MSCFModel_ACC
# implements it. Spacing error e = gap - time_gap * v - d0, relative speed dv = v_lead - v.
sumo-acc:
  time_gap: 1.0               # s (SUMO's tau default)
  speed_gain: 0.4             # 1/s: speed control, a = k (v_set - v)
  speed_control_gap: 120.0    # m: above, speed control
  gap_control_gap: 100.0      # m: below, gap control; between, the previous mode holds
  # gap control, three regimes: (dv gain 1/s, e gain 1/s^2)
  settled: [0.07, 0.23]       # |e| < settled_gap and |v - v_set| < settled_speed
  too_close: [0.23, 0.8]      # e < 0
  closing: [0.8, 0.04]        # otherwise: closing the gap
  settled_gap: 0.2            # m
  settled_speed: 0.1          # m/s
  # dynamic gap margin d0 = max(0, min(margin_scale / v - margin_offset, margin_max)),
  # added to tau v since SUMO 1.x (Xiao, Wang, Schakel, van Arem 2018, eq. 5)
  margin_scale: 75.0          # m^2/s
  margin_offset: 5.0          # m
  margin_max: 2.0             # m
# The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000), the usual human-like
# reference; Treiber and Kesting's textbook values for a car on a motorway.
idm:
  time_gap: 1.5               # s, T
  standstill_gap: 2.0         # m, s0
  max_accel: 1.0              # m/s^2, a
  comfort_decel: 1.5          # m/s^2, b
  exponent: 4.0               # delta
# An MPC in the manner of openpilot's longitudinal planner (commaai/openpilot,
# long_mpc.py and longitudinal_planner.py; reference/standards-and-peers.md).
mpc:
  horizon: 10.0               # s
  nodes: 12                   # intervals, at t_i = horizon (i / nodes)^2
  time_gap: 1.45              # s, T_FOLLOW (1.25 aggressive, 1.75 relaxed)
  stop_distance: 6.0          # m, STOP_DISTANCE
  comfort_brake: 2.5          # m/s^2, COMFORT_BRAKE (desired distance v^2 / 2b + T v + stop)
  gap_cost: 3.0               # X_EGO_OBSTACLE_COST, on the distance error / (v + 10)
  gap_scale_speed: 10.0       # m/s, that 10
  jerk_cost: 5.0              # J_EGO_COST
  accel_change_cost: 200.0    # A_CHANGE_COST, against the previous plan ...
  accel_change_fade: [0.0, 1.0, 2.0]  # s: ... in full to 1 s, none from 2 s
  danger_cost: 100.0          # DANGER_ZONE_COST, on the slack of the danger zone
  danger_factor: 0.75         # LEAD_DANGER_FACTOR: the danger zone's share of the distance
  lead_accel_decay: 1.5       # 1/s^2: the lead's acceleration decays as exp(-k t^2 / 2)
  lead_accel_time_constant: 0.5  # s: our filter of the lead's acceleration [est]
  cruise_min_accel: -1.2      # m/s^2: the set speed's virtual obstacle is reachable ...
  cruise_max_accel: 1.6       # m/s^2: ... within these limits
  cruise_limit_margin: 1.05   # openpilot's 1.05 on them
  # the planner's acceleration cap against speed: (m/s, m/s^2)
  accel_cap: [[0.0, 10.0, 25.0, 40.0], [1.6, 1.2, 0.8, 0.6]]
  solver:                     # OSQP, warm-started; the fixed iteration budget of a real time
    eps_abs: 1.0e-4           # controller, failures counted
    eps_rel: 1.0e-4
    max_iter: 400
