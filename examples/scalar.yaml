mmps: 1
name: scalar
description: >
  A scalar MMPS system x+ = max(0.5 x + u, 1.5 x - 1 + u) - max(0, 0.5 (x - 3)), continuous and
  piecewise affine (three regions: x <= 1, 1 <= x <= 3, x >= 3), unstable for 1 < x < 3 unless
  u acts. The discrete model is MMPS, so the loader also derives the exact hybrid model `exact`.

states:
  x: {bounds: [-5, 5], description: the state}
inputs:
  u: {bounds: [-1, 1], description: the input}

parameters:
  a_low: 0.5
  a_high: 1.5
  kink: "2*a_high - 2"          # = 1, the breakpoint where 0.5 x = 1.5 x - 1

model:
  kind: discrete
  equations:
    x: "max(a_low*x + u, a_high*x - kink + u) - max(0, 0.5*(x - 3))"

outputs:
  x_abs: "abs(x)"

hybrid:
  models:
    PWL:                      # the same function in mode-matrix form over z = (x, u)
      outputs:
        x:
          plus: {A: [[0.5, 1.0], [1.5, 1.0]], b: [0.0, -1.0]}
          minus: {A: [[0.0, 0.0], [0.5, 0.0]], b: [0.0, -1.5]}
  constraints:
    diamond:                  # |x| + 2 |u| <= 5: a union of polytopes written as an MMPS function in [0, 1]
      mmps: "(abs(x) + 2*abs(u))/5"
      lo: 0
      hi: 1
    ellipses:                 # two ellipses covering the diamond's main part
      variables: [x, u]
      ellipsoids:
        - {center: [2.0, 0.0], Q: [[0.111, 0.0], [0.0, 1.0]]}
        - {center: [-2.0, 0.0], Q: [[0.111, 0.0], [0.0, 1.0]]}

controllers:
  exact-diamond: {model: exact, constraints: [diamond], target: milp, solver: highs}   # names its back end (default: modebb)
  PWL-ellipses: {model: PWL, constraints: [ellipses], target: miqcp, solver: scip}
  NL-1: {model: nonlinear, constraints: [], target: nlp, starts: 1}

mpc:
  horizon: 3
  weights:
    states: {x: 1.0}
    inputs: {u: 0.1}
  reference: {csv: scalar-reference.csv}   # x_ref = 0 for steps 0..6, then 2 (the unstable equilibrium, u = 0)
  initial_state: {x: 2.5}
  steps: 10                                # the reference holds 14 rows: steps + horizon + 1
