# MMPS prediction model fitted on grid T by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9998356968922333, 0.0, 0.0, 2.4034079351225214e-05, 2.5419392432983257e-05, 0.0]
      b: [-0.046967909094210364]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9091518262053742, -0.584235566113681, 0.0, 0.0, 0.2844318779362743]
      b: [2.1288843760999567e-17]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.00015969423693529955, 0.0573636841637381, 0.7566307627609155, -7.950385753149982e-06, 4.3133250777248063e-07, -0.124411494338979]
      - [0.0, 0.010503161084496586, 0.6573510723763443, 0.0, 0.0, 1.6475198723053215]
      b: [-0.20790325207238175, 1.812344384278187e-06]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.00015905965963150547, -0.046858351976460856, -0.09926862077885268, -7.949044373049634e-06, 4.308353416656424e-07, 1.7718977772723838]
      b: [0.0, -0.20786873254621027]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: T
  settings:
    samples: 8000
    test_samples: 4000
    seed: 0
    restarts: 10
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
    held_out_T:
      vx: {rmse: 0.031858, max: 0.121268, rmse_pct: 0.070796, max_pct: 0.269485}
      vy: {rmse: 0.163948, max: 0.596661, rmse_pct: 0.81974, max_pct: 2.983303}
      r: {rmse: 0.039063, max: 0.219082, rmse_pct: 3.255224, max_pct: 18.256812}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.034417, max: 0.053353, rmse_pct: 0.076482, max_pct: 0.118563}
      vy: {rmse: 0.074262, max: 0.211956, rmse_pct: 0.371311, max_pct: 1.059779}
      r: {rmse: 0.015082, max: 0.039965, rmse_pct: 1.25683, max_pct: 3.330439}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.044609, max: 0.053353, rmse_pct: 0.099131, max_pct: 0.118563}
        vy: {rmse: 0.025288, max: 0.048779, rmse_pct: 0.126438, max_pct: 0.243894}
        r: {rmse: 0.00734, max: 0.015213, rmse_pct: 0.611677, max_pct: 1.267781}
        n: 71
      '2':
        vx: {rmse: 0.041162, max: 0.052525, rmse_pct: 0.091471, max_pct: 0.116722}
        vy: {rmse: 0.065813, max: 0.144694, rmse_pct: 0.329066, max_pct: 0.723471}
        r: {rmse: 0.015891, max: 0.036651, rmse_pct: 1.32425, max_pct: 3.054278}
        n: 71
      '3':
        vx: {rmse: 0.024988, max: 0.049829, rmse_pct: 0.055529, max_pct: 0.110732}
        vy: {rmse: 0.071385, max: 0.126068, rmse_pct: 0.356924, max_pct: 0.630338}
        r: {rmse: 0.012484, max: 0.023502, rmse_pct: 1.04031, max_pct: 1.958506}
        n: 71
      '4':
        vx: {rmse: 0.02633, max: 0.050474, rmse_pct: 0.058512, max_pct: 0.112164}
        vy: {rmse: 0.113379, max: 0.211956, rmse_pct: 0.566896, max_pct: 1.059779}
        r: {rmse: 0.020483, max: 0.039965, rmse_pct: 1.706913, max_pct: 3.330439}
        n: 71
      '5':
        vx: {rmse: 0.030343, max: 0.049649, rmse_pct: 0.067429, max_pct: 0.110331}
        vy: {rmse: 0.068212, max: 0.111358, rmse_pct: 0.341062, max_pct: 0.556791}
        r: {rmse: 0.015985, max: 0.022246, rmse_pct: 1.332113, max_pct: 1.853845}
        n: 71
    grid: T
    seconds: 5.52
    samples: 8000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
