# docs/examples/suite.yaml: a suite over the example scenario (docs/scenario.md, "Suite files").
#   dmsnav validate docs/examples/suite.yaml
#   dmsnav eval docs/examples/suite.yaml --jobs 2 --out /tmp/docs_suite
name: docs_example_suite   # default: the file's stem
systems: [std, dms]        # default: every system this build knows except none
runs: 2                    # per variant and system; an entry's own `runs` wins
seed: 1                    # base seed (default 1)
scenarios:
  # Two axes make 2 x 2 variants: docs_full_example_0.5_90.0, ..._1.0_30.0.
  - file: full_scenario.yaml
    vary: {pedestrians[0].speed: [0.5, 1.0], battery.initial: [90.0, 30.0]}
  # The same file again with odometry-only localization: variant docs_full_example_odometry.
  # Variant names must be unique within a suite (results are keyed by them).
  - file: full_scenario.yaml
    runs: 1
    vary: {localization: [odometry]}
