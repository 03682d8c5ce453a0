# Your controller settings, merged over the shipped ones (src/fuzzyacc/data/control/
# acc.yaml, explained in docs/control.md): here a smaller spacing gain and no integral
# for the following controller (FC), whose fuzzy tables then schedule around them
# (still string stable from a 1.0 s time gap: fuzzyacc stability --settings this file).
# Run: fuzzyacc run examples/my-scenario.yaml --settings examples/gentle-settings.yaml
following: {base_gains: [0.2, 0.0, 0.9]}
