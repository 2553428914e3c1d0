# RMP constraint approximation fitted by `mmps fit specs/vehicle.yaml --model all --constraints all`
variables: [vx, vy, r, Fxf, Fxr, delta]
plus:
  A:
  - [0.0005187392735702586, -0.00500206569416697, -0.008906519313016344, -1.8344166378536043e-05, -5.422550225115685e-07, 0.14853598422284295]
  - [0.000518739273570259, 0.005002065694166939, 0.008906519313016382, -1.8344166378535985e-05, -5.422550225115678e-07, -0.14853598422284156]
  b: [0.8609671524483509, 0.8609671524483514]
minus:
  A:
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  b: [0.0]
lo: 0.0
hi: 1.0
fit:
  method: RMP (mmps.fit.constraints)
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
    domain: {coverage: 0.953791, false_feasible: 0.05322, n: 4000, feasible_share: 0.844}
    box: {coverage: 0.882607, false_feasible: 0.178837, n: 4000, feasible_share: 0.75175}
    trajectories: {coverage: 0.964917, false_feasible: 0.030103, n: 4000, feasible_share: 0.8765}
    near_boundary: {coverage: 0.819894, false_feasible: 0.436255, n: 4000, feasible_share: 0.51775}
    maneuvers: {coverage: 1.0, false_feasible: 0.0, n: 355, feasible_share: 1.0}
    kind: RMP
    seconds: 1.44
    samples: 8000
    modes: [2, 1]
    binaries_per_step: 3
