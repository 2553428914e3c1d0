# The paper's four driving scenarios (Part II, section "Driving Scenarios"), read by `mmps bench`.
# Every scenario expands to one closed-loop run per (controller, maneuver, horizon, plant, friction,
# level); see docs/benchmark.md. Paths are relative to this file. Plants: single-track (the model every
# controller is built from, tracking the references it generated: the "own-model" case) and
# high-fidelity (highfidelity.yaml, tracking the references generated on it: no controller's model).
mmps-scenarios: 1
spec: vehicle.yaml

# the controllers the paper keeps after the ideal case (it drops the S model and the MIQCP ones)
selected: &selected [NL-1, NL-5, R-RMP, R-BMP, T-RMP, T-BMP]

defaults:
  horizons: [10]
  maneuvers: [1, 2, 3, 4, 5]
  controllers: *selected
  steps: null          # null: the whole maneuver (2 s = 40 control steps)
  time_limit: 5.0      # seconds per control step given to the solver (the paper states none)

scenarios:
  ideal:
    description: the plant is the prediction model's nonlinear truth (road friction mu0); Np = 5, 10, ..., 30
    controllers: all   # the 14 controllers the spec declares
    horizons: [5, 10, 15, 20, 25, 30]
  offset:
    description: road friction offset, the plant's mu in 0.70, 0.75, ..., 1.00; the prediction model keeps mu0
    maneuvers: [2, 3, 5]
    plant: [single-track, high-fidelity]
    mu: [0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
  disturbance:
    description: the plant's road friction drops to mu = 0.4 during the second quarter of each maneuver
    plant: [single-track, high-fidelity]
    disturbance: {mu: 0.4, window: [0.25, 0.50]}   # fractions of the maneuver's duration
  limits:
    description: >-
      handling limits: mu = 0.85, maneuver 1 with its steering scaled so that the reference's peak
      acceleration magnitude sqrt(ax^2 + ay^2) runs from 0.5 g up to mu g (the paper's ticks in between)
    maneuvers: [1]
    plant: [single-track, high-fidelity]
    mu: [0.85]
    peak_acceleration: [4.905, 5.33, 6.19, 7.14, 8.21]   # m/s^2: 0.5 g, then the paper's ticks (mu g = 8.34)

# `mmps bench --quick`: a reduced but representative sweep, applied to every selected scenario
# (6 controllers x 2 maneuvers for ideal, x 2 plants for disturbance, 12 runs each for offset and
# limits: 60 runs)
quick:
  horizons: [10]
  maneuvers: [1, 2]    # intersected with the scenario's; the first of the scenario's if none is left
  controllers: *selected
  time_limit: 0.3      # the MILP/MIQCP solvers stop at it with their incumbent
  time_limits: {NL-1: 0.6, NL-5: 0.6}   # per start; shorter ones make the NLPs fall back at most steps
  scenarios:           # per-scenario replacements
    offset: {mu: [0.70]}                # the largest offset
    limits: {peak_acceleration: [8.21]} # the level closest to mu g
