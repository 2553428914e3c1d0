# The higher-fidelity claims run (issue 13): the offset, disturbance and limits scenarios of
# scenarios.yaml on the high-fidelity plant only (highfidelity.yaml, references maneuvers-hf/), with
# the NL baselines, the paper's selected MILP controllers, one S-model MILP and one MIQCP controller.
# Run: mmps bench --scenarios-file specs/scenarios-hf.yaml --scenario offset disturbance limits
#      --workers 1 --out bench-results/hf   (docs/benchmark.md, "The higher-fidelity claims run")
mmps-scenarios: 1
spec: vehicle.yaml

defaults:
  horizons: [10]
  maneuvers: [1, 2, 3, 4, 5]
  controllers: [NL-1, NL-5, NL-RTI, T-BMP, T-RMP, R-BMP, S-BMP, T-BEL]
  plant: [high-fidelity]
  steps: null
  time_limit: 5.0

scenarios:
  offset:
    description: road friction offset, the plant's mu in 0.70, 0.75, ..., 1.00; the prediction model keeps mu0
    maneuvers: [2, 3, 5]
    mu: [0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
  disturbance:
    description: the plant's road friction drops to mu = 0.4 during the second quarter of each maneuver
    disturbance: {mu: 0.4, window: [0.25, 0.50]}
  limits:
    description: >-
      handling limits: mu = 0.85, maneuver 1 with its steering scaled so that the reference's peak
      acceleration magnitude sqrt(ax^2 + ay^2) runs from 0.5 g up to mu g
    maneuvers: [1]
    controllers: [NL-1, NL-5, NL-RTI, T-BMP, T-RMP, R-BMP, R-RMP, S-BMP, T-BEL]   # R-RMP: the limits claims name it
    mu: [0.85]
    peak_acceleration: [4.905, 5.33, 6.19, 7.14, 8.21]
