# BEL constraint approximation fitted by `mmps fit specs/vehicle.yaml --model all --constraints all`
variables: [vx, vy, r, Fxf, Fxr, delta]
ellipsoids:
- center: [-4440.012392861862, -1132.2829311484977, -702.2679620352741, 71127.79094531908, 402711.16088606, -46.67407590468381]
  Q:
  - [3.0641274562526374e-06, 1.0640658422739273e-05, -4.29971009618262e-05, 4.25760941351645e-08, -6.951727319491903e-09, 0.00010514208120097404]
  - [1.0640658422739273e-05, 0.0002537462433210832, -0.0002731034346760827, 9.137572954750694e-09, 8.124288576044571e-08, -0.002353917402910097]
  - [-4.29971009618262e-05, -0.0002731034346760827, 0.0008946620033805945, -5.284581930874149e-08, 8.180203501855103e-08, -0.00208476821571432]
  - [4.25760941351645e-08, 9.137572954750694e-09, -5.284581930874149e-08, 2.8266487124486066e-09, -8.24015865352442e-11, 1.7385465833431463e-07]
  - [-6.951727319491903e-09, 8.124288576044571e-08, 8.180203501855103e-08, -8.24015865352442e-11, 2.4000209837666347e-10, -5.978652538024739e-07]
  - [0.00010514208120097404, -0.002353917402910097, -0.00208476821571432, 1.7385465833431463e-07, -5.978652538024739e-07, 0.07350468975834655]
fit:
  method: BEL (mmps.fit.constraints)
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
    domain: {coverage: 0.957642, false_feasible: 0.057984, n: 4000, feasible_share: 0.844}
    box: {coverage: 0.835717, false_feasible: 0.158688, n: 4000, feasible_share: 0.75175}
    trajectories: {coverage: 0.96834, false_feasible: 0.041502, n: 4000, feasible_share: 0.8765}
    near_boundary: {coverage: 0.9155, false_feasible: 0.461364, n: 4000, feasible_share: 0.51775}
    maneuvers: {coverage: 0.630986, false_feasible: 0.0, n: 355, feasible_share: 1.0}
    kind: BEL
    seconds: 1.62
    samples: 8000
    ellipsoids: 1
    binaries_per_step: 1
