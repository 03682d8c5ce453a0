# Your controller settings, merged over the shipped ones (src/fuzzyacc/data/control/
# acc.yaml, explained in docs/control.md): here smaller base gains for the following
# controller (FC), whose fuzzy tables then schedule around them.
# Run: fuzzyacc run examples/my-scenario.yaml --settings examples/gentle-settings.yaml
following: {base_gains: [0.03, 0.0, 0.3]}
