# The metrics' human names and units, for tables, reports and figures. Each key is a
# figure of fuzzyacc.metrics.suite.score (or of a comparison's table); `unit` is empty
# for a count, a ratio or a yes/no.
scenario: {label: Scenario, unit: ""}
controller: {label: Controller, unit: ""}
profile: {label: Profile, unit: ""}
status: {label: Status, unit: ""}
beyond_authority: {label: Beyond authority, unit: ""}
safety_pass: {label: Safety passed, unit: ""}
iso_pass: {label: ISO 15622 passed, unit: ""}
iso_ok: {label: ISO 15622 passed, unit: ""}
iso_decel_ok: {label: ISO deceleration passed, unit: ""}
iso_accel_ok: {label: ISO acceleration passed, unit: ""}
iso_jerk_ok: {label: ISO jerk passed, unit: ""}
collision: {label: Collision, unit: ""}
collision_s: {label: Collision at, unit: s}
impact_speed_kmh: {label: Closing speed at impact, unit: km/h}
overlap_m: {label: Overlap that would have followed, unit: m}
takeover_request_s: {label: Takeover request at, unit: s}
takeover_requests: {label: Takeover requests, unit: ""}
takeover_request_count: {label: Takeover requests, unit: ""}
peak_speed_kmh: {label: Peak speed, unit: km/h}
min_speed_kmh: {label: Least speed, unit: km/h}
final_speed_kmh: {label: Final speed, unit: km/h}
time_to_target_s: {label: Time to set speed, unit: s}
time_of_min_speed_s: {label: Time of least speed, unit: s}
time_back_to_target_s: {label: Time back to set speed, unit: s}
max_accel: {label: Peak acceleration, unit: m/s²}
min_accel: {label: Peak deceleration, unit: m/s²}
rms_accel: {label: RMS acceleration, unit: m/s²}
max_jerk: {label: Peak jerk, unit: m/s³}
rms_jerk: {label: RMS jerk, unit: m/s³}
min_decel_2s: {label: Least 2 s-mean acceleration, unit: m/s²}
max_jerk_over_limit: {label: Peak command jerk over ISO limit, unit: ""}
min_gap_m: {label: Least gap, unit: m}
final_gap_m: {label: Final gap, unit: m}
min_time_gap_s: {label: Least time gap, unit: s}
min_ttc_s: {label: Least time to collision, unit: s}
time_gap_below_s: {label: Time under 0.8 s time gap, unit: s}
max_required_decel: {label: Peak required deceleration, unit: m/s²}
rms_spacing_error_m: {label: RMS spacing error, unit: m}
rms_speed_error_kmh: {label: RMS speed error, unit: km/h}
settling_time_s: {label: Settling time, unit: s}
overshoot: {label: Overshoot, unit: ""}
step_cost_us: {label: Step cost, unit: µs}
scenarios: {label: Scenarios, unit: ""}
collisions: {label: Collisions, unit: ""}
won_safety: {label: Safety metrics won, unit: ""}
won_comfort: {label: Comfort metrics won, unit: ""}
won_tracking: {label: Tracking metrics won, unit: ""}
