# member 1 of the MMPS model family UF (vx in [5, 27)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 3`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9841952395124139, 0.0, 0.0, 3.950595169130477e-05, 1.924979809765482e-05, 0.0]
      b: [0.3261618086414748]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.01935456459101825, 0.9388836997584593, -0.8159731605545628, 1.5795546286864073e-05, 0.0, 0.03566875478838351]
      - [0.0, 1.2340547431418631, -1.115622782755933, 0.0, 0.0, -1.2629972675299388]
      b: [0.6557729814777741, -0.023956949596001226]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.017530272584972945, 0.29018237115446777, -0.25453090214635665, 1.3866943456925213e-05, 0.0, -1.2625015931527266]
      b: [0.0, 0.6206361461816827]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0016136149082630706, 0.02177145715929362, 0.9170984954594542, 5.7303447872216185e-06, 0.0, -0.09408749202572389]
      - [0.0, 0.17087849200252417, 0.8962495299333757, 0.0, 0.0, -2.0409625949050945]
      - [0.0, 0.14631944229935628, 0.6028645095228753, -2.0633001377681612e-06, -3.1070623284403114e-06, -0.9237236590489134]
      - [-0.0015471878750566764, 0.10932641479098984, 0.7664544471815932, 1.4421905731019327e-05, -9.731955553555952e-07, -0.011807235453304346]
      b: [0.11706810914843309, -0.0002617151293133875, 0.027035494857200085, 0.17886149982245877]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.0017741258236492494, 0.06167321715940763, 0.1453952457669493, 1.4696359756479536e-05, -9.92839435666834e-07, -2.0467714763079594]
      - [-0.0009342021255354927, 0.14921611825650816, -0.04959711153642843, 5.689005948331477e-06, -3.221918310442846e-07, -1.9501145363803694]
      - [-0.00021059792720795137, 0.0337435319734066, 0.30866535959724173, 4.239558207643996e-06, -1.6243562260104828e-06, -1.3375664804131893]
      b: [0.0, 0.18336003542296772, 0.09229877725296945, 0.04002208035148831]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 3
    restarts: 10
    constraint_restarts: 5
    modes:
      vy: [2, 2]
      r: [4, 4]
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
    closed_loop_share: 0.5
    closed_loop_length: 10
    x_noise: 0.01
    u_spread: 0.15
    anchor_runs: file anchors-C.csv (800 rows)
    anchor_digest: d291776687196669
    band: null
    multistep: 10
    multistep_segments: 4000
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.110805, max: 0.353383, rmse_pct: 0.246233, max_pct: 0.785295}
      vy: {rmse: 0.148899, max: 0.735047, rmse_pct: 0.744493, max_pct: 3.675235}
      r: {rmse: 0.039533, max: 0.213744, rmse_pct: 3.294406, max_pct: 17.811992}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.026425, max: 0.064166, rmse_pct: 0.058723, max_pct: 0.14259}
      vy: {rmse: 0.011743, max: 0.039416, rmse_pct: 0.058716, max_pct: 0.197079}
      r: {rmse: 0.006864, max: 0.014276, rmse_pct: 0.571977, max_pct: 1.189689}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.012793, max: 0.022042, rmse_pct: 0.028429, max_pct: 0.048983}
        vy: {rmse: 0.012967, max: 0.039416, rmse_pct: 0.064836, max_pct: 0.197079}
        r: {rmse: 0.00652, max: 0.013607, rmse_pct: 0.543311, max_pct: 1.133946}
        n: 71
      '5':
        vx: {rmse: 0.035113, max: 0.064166, rmse_pct: 0.078029, max_pct: 0.14259}
        vy: {rmse: 0.010376, max: 0.024715, rmse_pct: 0.051879, max_pct: 0.123576}
        r: {rmse: 0.007191, max: 0.014276, rmse_pct: 0.599274, max_pct: 1.189689}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002273, loss_after: 0.000873, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002287
          rmse_pct_j1: {vx: 0.073086, vy: 0.233968, r: 0.832433}
          rmse_pct_jH: {vx: 0.710646, vy: 0.964237, r: 2.839763}
          n: 8000
        tuned:
          loss: 0.000933
          rmse_pct_j1: {vx: 0.064272, vy: 0.105369, r: 0.678343}
          rmse_pct_jH: {vx: 0.605062, vy: 0.593915, r: 1.668729}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.006063
          rmse_pct_j1: {vx: 0.043944, vy: 0.090738, r: 0.857372}
          rmse_pct_jH: {vx: 0.396919, vy: 1.550957, r: 5.192659}
          n: 124
        tuned:
          loss: 0.001538
          rmse_pct_j1: {vx: 0.05015, vy: 0.057213, r: 0.563715}
          rmse_pct_jH: {vx: 0.525091, vy: 0.640053, r: 2.539852}
          n: 124
    grid: C
    seconds: 171.45
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UF
    select: vx
    bands: [27.0, 37.0]
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.02077, max: 0.064166, rmse_pct: 0.046156, max_pct: 0.14259}
        vy: {rmse: 0.013773, max: 0.047151, rmse_pct: 0.068865, max_pct: 0.235754}
        r: {rmse: 0.005795, max: 0.019739, rmse_pct: 0.482884, max_pct: 1.644948}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001124
        rmse_pct_j1: {vx: 0.041766, vy: 0.071575, r: 0.493112}
        rmse_pct_jH: {vx: 0.417861, vy: 0.78166, r: 2.106959}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001252
        rmse_pct_j1: {vx: 0.054053, vy: 0.130027, r: 0.665663}
        rmse_pct_jH: {vx: 0.511303, vy: 0.982102, r: 1.998133}
        n: 8000
