# A tune in seconds: the fuzzy PID's following gains and jerk on a cut-in, a braking
# lead and two random cut-ins; a few candidates for a few generations.
# Run: fuzzyacc tune examples/tune-quick.yaml --out out/tune-quick
# (examples/tune-fuzzy-pid.yaml is the full one: 61 scenarios, 1,600 candidates.)
controller: fuzzy-pid
profile: iso15622
parameters:
  following.base_gains[0]: {min: 0.02, max: 0.3, log: true}
  following.base_gains[2]: {min: 0.1, max: 1.0, log: true}
  floor_jerk: {min: 1.5, max: 3.5}
train:
  scenarios: [cut-in-short-slower, lead-brake-2ms2]
  random:
    - {sweep: tune/cut-ins.yaml, samples: 2, seed: 1}
validation:
  scenarios: [approach-slower-100-to-60]
objectives: {itae_spacing: 1.0, rms_jerk: 1.0}
optimizer: {population: 6, generations: 4}
seed: 1
