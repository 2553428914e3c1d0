# BMP constraint approximation fitted by `mmps fit examples/cstr/cstr.yaml --model T --constraints RMP,BMP --constraint-modes BMP=3+2 --domain none --mirror none --samples 4000 --constraint-samples 3000 --test-samples 1000 --restarts 5`
variables: [C, T, Tc]
plus:
  A:
  - [0.2829356526348281, 0.004687029620356435, 0.00017166550773573206]
  - [-0.7423845545863065, -0.048788267435720706, 8.133328438821848e-05]
  - [0.2532406986933812, 0.0016175046644326984, -0.0026345999910186192]
  b: [-0.8768064944678284, 18.320680404259438, 0.9852888705891296]
minus:
  A:
  - [0.0, 0.0, 0.0]
  - [-0.7423811246929058, -0.04878814591139856, 8.145596490059023e-05]
  b: [0.0, 17.470107833547374]
lo: -3.0
hi: 1.0
fit:
  method: BMP (mmps.fit.constraints)
  settings:
    samples: 4000
    constraint_samples: 3000
    test_samples: 1000
    seed: 0
    restarts: 5
    constraint_restarts: 5
    modes: {}
    constraint_modes:
      RMP: [2, 1]
      BMP: [3, 2]
      REL: 2
      BEL: 2
    domain: null
    mirror: []
    constraint: G
    ff_target: 0.05
    trajectory_share: 0.5
    length: 40
    hold: 4
  report:
    domain: {coverage: 1.0, false_feasible: 0.079897, n: 1000, feasible_share: 0.714}
    box: {coverage: 1.0, false_feasible: 0.085979, n: 1000, feasible_share: 0.691}
    trajectories: {coverage: 1.0, false_feasible: 0.007136, n: 1000, feasible_share: 0.974}
    near_boundary: {coverage: 1.0, false_feasible: 0.44577, n: 1000, feasible_share: 0.511}
    kind: BMP
    seconds: 30.03
    samples: 3000
    modes: [3, 2]
    binaries_per_step: 5
