# MMPS prediction model fitted on grid R by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9993698495376666, 0.0, 0.0, 2.425131746546682e-05, 2.54796061922309e-05, 0.0]
      b: [-0.012339169979415407]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9396473520415292, -1.3297177039463528, 0.0, 0.0, 0.10896878912824712]
      b: [3.43242428241085e-17]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0028926415205969974, -0.014015263408916788, 0.993149367578947, 6.229192907773094e-08, 4.4033529776930285e-08, 0.23546179986988103]
      - [0.0, -0.09255317091088487, 1.1548985042093254, 0.0, 0.0, 0.08738068812181779]
      b: [0.10998095671241624, 0.00022363947027947723]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0028920149716641546, -0.07856821952140706, 0.1618066612019927, 6.782848415491491e-08, 4.130031247172493e-08, -0.14824251177208822]
      b: [0.0, 0.11002145037144101]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: R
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
      vx: {rmse: 0.040225, max: 0.1238, rmse_pct: 0.089388, max_pct: 0.275112}
      vy: {rmse: 0.298354, max: 0.789491, rmse_pct: 1.491768, max_pct: 3.947454}
      r: {rmse: 0.072963, max: 0.207698, rmse_pct: 6.080262, max_pct: 17.308195}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.021766, max: 0.040194, rmse_pct: 0.048368, max_pct: 0.089321}
      vy: {rmse: 0.239777, max: 0.478156, rmse_pct: 1.198887, max_pct: 2.390782}
      r: {rmse: 0.087223, max: 0.172401, rmse_pct: 7.268558, max_pct: 14.366748}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.026991, max: 0.03681, rmse_pct: 0.059981, max_pct: 0.081799}
        vy: {rmse: 0.062063, max: 0.122072, rmse_pct: 0.310315, max_pct: 0.61036}
        r: {rmse: 0.021937, max: 0.042204, rmse_pct: 1.828056, max_pct: 3.516991}
        n: 71
      '2':
        vx: {rmse: 0.024392, max: 0.0339, rmse_pct: 0.054204, max_pct: 0.075333}
        vy: {rmse: 0.109884, max: 0.186385, rmse_pct: 0.54942, max_pct: 0.931927}
        r: {rmse: 0.052929, max: 0.096951, rmse_pct: 4.410785, max_pct: 8.079253}
        n: 71
      '3':
        vx: {rmse: 0.022732, max: 0.040194, rmse_pct: 0.050515, max_pct: 0.089321}
        vy: {rmse: 0.381357, max: 0.478156, rmse_pct: 1.906783, max_pct: 2.390782}
        r: {rmse: 0.102821, max: 0.132902, rmse_pct: 8.56842, max_pct: 11.075176}
        n: 71
      '4':
        vx: {rmse: 0.017181, max: 0.036137, rmse_pct: 0.038181, max_pct: 0.080305}
        vy: {rmse: 0.11552, max: 0.165146, rmse_pct: 0.5776, max_pct: 0.82573}
        r: {rmse: 0.126364, max: 0.172401, rmse_pct: 10.530333, max_pct: 14.366748}
        n: 71
      '5':
        vx: {rmse: 0.015273, max: 0.023852, rmse_pct: 0.033941, max_pct: 0.053004}
        vy: {rmse: 0.335801, max: 0.425722, rmse_pct: 1.679004, max_pct: 2.128609}
        r: {rmse: 0.090643, max: 0.133283, rmse_pct: 7.553618, max_pct: 11.106884}
        n: 71
    grid: R
    seconds: 3.76
    samples: 8000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
