site_name: fuzzyacc
site_description: Design, simulate and evaluate fuzzy-PID adaptive cruise control
docs_dir: docs
site_dir: out/site
nav:
  - Home: index.md
  - Scenario files: scenarios.md
  - The ACC: control.md
  - The standard suite: suite.md
  - Peers: peers.md
  - Recorded traffic: traffic.md
  - Sweeps: sweeps.md
  - Tuning: tuning.md
  - The vehicle: vehicle.md
  - The fuzzy engine: fuzzy.md
  - FMI: fmi.md
  - Architecture: architecture.md
  - Performance: performance.md
  - API reference: api.md
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            heading_level: 3
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
