# BMP constraint approximation fitted by `mmps fit specs/vehicle.yaml --model all --constraints all`
variables: [vx, vy, r, Fxf, Fxr, delta]
plus:
  A:
  - [0.00024026027839013417, -0.0022984208609533583, -0.002987729722420935, -1.3128138122602393e-05, -2.9719493670040513e-07, 0.06275699196807888]
  - [0.0002400482018209821, 0.00229753852927894, 0.0029964139834158052, -1.3125448403065657e-05, -2.97748256926713e-07, -0.0627726431875177]
  b: [0.917085972272667, 0.9170991297408798]
minus:
  A:
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  b: [0.0]
lo: 0.0
hi: 1.0
fit:
  method: BMP (mmps.fit.constraints)
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 0
    restarts: 20
    constraint_restarts: 5
    modes: {}
    constraint_modes:
      RMP: [2, 1]
      BMP: [2, 1]
      REL: 2
      BEL: 2
    domain: beta_r<=1.5
    mirror: null
    constraint: G
    ff_target: 0.05
    trajectory_share: 0.5
    length: 40
    hold: 4
  report:
    domain: {coverage: 0.977192, false_feasible: 0.052828, n: 4000, feasible_share: 0.844}
    box: {coverage: 0.930163, false_feasible: 0.181206, n: 4000, feasible_share: 0.75175}
    trajectories: {coverage: 0.983457, false_feasible: 0.030371, n: 4000, feasible_share: 0.8765}
    near_boundary: {coverage: 0.899565, false_feasible: 0.446524, n: 4000, feasible_share: 0.51775}
    maneuvers: {coverage: 1.0, false_feasible: 0.0, n: 355, feasible_share: 1.0}
    kind: BMP
    seconds: 7.1
    samples: 8000
    modes: [2, 1]
    binaries_per_step: 3
