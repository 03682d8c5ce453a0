# ACC upper-controller settings: saturation profiles and safe-distance policies.
# SI units (m, s, m/s, m/s^2, m/s^3).
saturation:
  paper:                 # the paper's saturation block: +-3 m/s^2
    a_min: -3.0
    a_max: 3.0
  iso15622:              # ISO 15622 limits, ISO 22179 jerk (standards-and-peers.md)
    a_min: -3.5
    a_max: 2.0
    jerk_low_speed: 5.0  # m/s^3 at and below speed_low
    jerk_high_speed: 2.5 # m/s^3 at and above speed_high
    speed_low: 5.0
    speed_high: 20.0
safe_distance:
  constant-time-gap:     # ISO 15622 style; 1.5 s lies in the selectable 1.5-2.2 s band
    standstill_gap: 3.0
    time_gap: 1.5
  variable-headway:      # headway grows when closing in or braking [est]
    standstill_gap: 3.0
    time_gap: 1.5
    closing_gain: 0.05   # s per m/s of closing speed
    braking_gain: 0.1    # s per m/s^2 of deceleration
    min_time_gap: 1.0
    max_time_gap: 2.5
  paper:                 # calibrated: 79 m behind a lead at 80 km/h = 3 m + 3.42 s * 22.2 m/s
    standstill_gap: 3.0
    time_gap: 3.42
# Fuzzy PIDs: K = K0 + scale * dK, dK from the fuzzy engine on the normalised universe
# [-3, 3]; inputs are mapped there by input_scale (quantisation gains), clipped at the
# ends. The paper gives none of these numbers: they were chosen by a random search over
# closed-loop runs of the paper's tests, stop and go and the standard suite
# (docs/control.md) [fit].
cruise:                  # CC: speed error e = v_set - v (m/s), its rate ec (m/s^2)
  engine: cc-liu
  input_scale: [0.3, 0.3]        # 10 m/s and 10 m/s^2 reach the universe's ends
  base_gains: [0.74, 0.37, 0.1]  # Kp (1/s), Ki (1/s^2), Kd (-)
  output_scale: [0.12, 0.07, 0.03]  # +-0.36, +-0.21, +-0.09 at the universe's ends
  integral_band: 1.0             # m/s: the integral acts near the set speed only
  command_limits: [-0.85, 1.6]   # m/s^2: cruise comfort limits (docs/control.md)
  derivative_filter: 0.1         # s: time constant of the measurement filter
following:               # FC: spacing deviation E2 = d - d_safe (m), Vr = v_lead - v (m/s)
  engine: fc-paper
  input_scale: [0.01813, 0.02713]  # 165 m and 111 m/s reach the universe's ends
  # string stable: with the derivative on the range rate a constant-time-gap loop
  # needs Kp h^2 + 2 Kd h >= 2 (docs/control.md); these hold it from a 1.0 s time gap
  # with the car's identified lag (fuzzyacc stability). The paper's structure, its
  # derivative on the error, cannot (it needs Kp h^2 >= 2): `--settings paper`.
  base_gains: [0.25, 0.0015, 0.9]  # Kp (1/s^2), Ki (1/s^3), Kd (1/s)
  derivative_on: range           # the derivative acts on the range rate Vr alone
  output_scale: [0.001068, 0.00007595, 0.3445]  # at the ends: Kp +-1.3 %, Ki +-15 %,
                                 # Kd +-115 % (clipped at 0): the schedule is mostly Kd
  integral_band: 5.0             # m: the integral acts near the safe distance only
  error_limits: [-4.0, .inf]     # m: P and I see a deficit of 4 m at most, so one left
                                 # by a cut-in is made up at about 1 m/s, not braked away
                                 # (the floor and the planner watch the threat); a surplus
                                 # as it is: far behind, the PID closes in at a closing
                                 # speed that falls with the gap
  derivative_filter: 0.3         # s: keeps the radar's range noise out of the rate
# bumpless transfer: the controller taking over starts from the applied command and the
# difference fades with this time constant (s) [est]
transfer_time_constant: 1.5
# stop and go: below stop_speed behind a lead slower than go_speed the car rolls to rest
# at the braking it has (at least rest_decel: a step to the holding command would jolt
# it in its last moment), then holds with hold_accel (brakes on: no creep on the
# converter's idle torque); the lead moving off
# faster than go_speed releases it [est]
standstill:
  stop_speed: 0.3        # m/s
  go_speed: 1.0          # m/s
  hold_accel: -1.5       # m/s^2
  rest_decel: 0.5        # m/s^2: until at rest, the braking it has, at least this
# closing in, the command is never above the constant deceleration that removes the
# closing speed before the gap falls to the standstill gap, -Vr^2 / (2 (d - d0)): the
# kinematic floor production ACCs keep under their comfort controller [est]
kinematic_floor: true
lead_accel_time_constant: 0.5  # s: filter of the lead's estimated acceleration [est]
# the floor is the lower of two needs, the lead's braking and the closing speed's own;
# each rises by these per m/s of opening speed and per m of gap beyond the safe
# distance, so it acts only on a real threat and never switches on with a jump; for the
# closing need the gap surplus counts only while barely closing (its share falls as
# exp(-closing speed / floor_closing_speed)): a long gap closed fast still brakes [est]
floor_relaxation: [1.0, 0.2]   # 1/s, 1/s^2
floor_closing_speed: 2.0       # m/s
# the floor binds at once (it is not faded in like a change of controller) but pulls the
# command down at most this fast: ISO 15622's comfort jerk at speed, so no step in the
# command exceeds it; a need beyond what the profile may command, or behind a lead
# braking harder than that, comes on at the profile's own jerk limit (faster at low
# speed) [est]
floor_jerk: 2.5                # m/s^3
# a third need, behind a lead that brakes harder than this (beyond gentle service
# braking: it may be stopping): the deceleration that stops the host at the standstill
# gap behind where the lead will stop. It binds when the host comes in fast on a lead
# braking to a stop (a gap closed at speed, US06's last stop); below the threshold the
# lead's own braking (relaxed as above) is the need, as in steady following [est]
floor_lead_braking: 1.0        # m/s^2
# the first need, the lead's braking (relaxed); false leaves it out [est]
floor_lead_need: true
# the third need counts only for a lead that would stop within this at its braking: one
# further from its stop may well stop braking first (a brake pulse), and braking for a
# stop it will not make is what a platoon then amplifies (docs/traffic.md) [est]
floor_stop_horizon: 5.0        # s
# target track: a target the radar loses (a dropout, a glint) is held this long, its
# range extrapolated with its last range rate, before the ACC goes back to cruise, as
# production radars track targets through short losses [est]
target_hold: 0.5               # s
# a range this far from where the track expects it (last range plus range rate times the
# step) is another vehicle (a cut-in ahead of the target, a cut-out revealing one
# further on): the ACC takes it as a new target, as when one appears, so its filters
# and the lead's estimated acceleration start afresh rather than from a jump [est]
target_jump: 3.0               # m
# fuzzy evaluation in the closed loop: 0 evaluates the engines exactly (exact centroids)
# at every step; N >= 2 interpolates their outputs bilinearly on an N x N table over the
# input universes instead, about a fifth faster for large batches (docs/control.md#time).
# At 241 points the paper's tests with the paper's structure (--settings paper) stay
# within 0.005 km/h and 0.003 m/s^2 of exact evaluation, with these defaults within
# 0.02 km/h (tests/sim/test_gain_table.py); results are always reported from exact
# evaluation.
gain_table: 0
# approach planner: an approach from afar (a slower or stopped vehicle seen far ahead, a
# lead braking to a stop) is a large deviation the PID, tuned for following, answers
# with its derivative's kick; the planner instead holds the constant deceleration that
# ends the approach margin m beyond the safe distance at the lead's speed (or behind
# where a braking lead will stop), recomputed every step, and the PID takes over from
# its command near the end (bumpless) [est]
approach:
  enabled: true
  margin: 1.0            # m
  engage: 0.3            # m/s^2: takes over when the approach needs at least this ...
  release: 0.1           # m/s^2: ... and hands back to the PID below this
  min_room: 10.0         # m: from this far from its end only (not in steady following)
  lead_braking: 0.5      # m/s^2: a lead braking harder is planned for as stopping ...
  stop_horizon: 10.0     # s: ... once it would stop within this at its braking
  braking_margin: 0.5    # m/s^2: behind such a lead, its speed plan needs at most its braking plus this
  soft_speed: 4.17       # m/s (15 km/h): below it a stop ends at soft_decel at most
  soft_decel: 0.8        # m/s^2: easing off linearly in speed to this at the end
  jerk: 2.5              # m/s^3: the plan's command moves at most this fast
