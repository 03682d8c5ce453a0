# Tune the fuzzy PID's following controller and its cruise gain on the standard suite's
# scenarios up to a minute long and on random approaches, braking leads and cut-ins;
# validate on other draws of the same families.
# Run: fuzzyacc tune examples/tune-fuzzy-pid.yaml --out out/tune-fuzzy-pid
controller: fuzzy-pid
profile: iso15622
parameters:                       # paths into the settings (acc.yaml), searched in [min, max]
  following.input_scale[0]: {min: 0.005, max: 0.3, log: true}
  following.input_scale[1]: {min: 0.001, max: 0.2, log: true}
  following.base_gains[0]: {min: 0.02, max: 3.0, log: true}
  following.base_gains[1]: {min: 0.0001, max: 0.03, log: true}
  following.base_gains[2]: {min: 0.03, max: 3.0, log: true}
  following.output_scale[0]: {min: 0.00005, max: 0.02, log: true}
  following.output_scale[2]: {min: 0.03, max: 1.0, log: true}
  following.integral_band: {min: 0.3, max: 100.0, log: true}
  following.derivative_filter: {min: 0.05, max: 1.0}
  cruise.base_gains[0]: {min: 0.2, max: 3.0, log: true}
train:
  scenarios: [standard]
  longest_s: 60                   # the drive cycles and long queues are left out
  random:
    - {sweep: tune/approaches.yaml, samples: 12, seed: 1}
    - {sweep: tune/braking-leads.yaml, samples: 12, seed: 1}
    - {sweep: tune/cut-ins.yaml, samples: 12, seed: 1}
validation:
  random:
    - {sweep: tune/approaches.yaml, samples: 12, seed: 2}
    - {sweep: tune/braking-leads.yaml, samples: 12, seed: 2}
    - {sweep: tune/cut-ins.yaml, samples: 12, seed: 2}
objectives:                       # weights; each term relative to the start's
  itae_spacing: 1.0
  rms_jerk: 1.0
  decel_over_need: 0.5
  inverse_ttc: 0.5
constraints:
  min_time_gap_s: 0.8
  cut_in_grace_s: 5.0
optimizer: {method: cma, population: 32, generations: 50, sigma: 0.25}
seed: 1
