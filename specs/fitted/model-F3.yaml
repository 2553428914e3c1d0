# member 3 of the MMPS model family F (vx in [37, 50)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3543272098785525e-05, 2.5369352522475695e-05, 0.0]
      b: [-0.030889626549086766]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.004938072540138744]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.897793411523726, -1.293067881025965, 0.0, 0.0, 0.22409589950266381]
      b: [-1.2882708464644704e-05]
    minus:
      A:
      - [0.0, -0.012807357801609414, -0.18162590236006582, 0.0, 0.0, -0.07965122751138864]
      b: [1.2882708464687428e-05]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.00071075327034835, 0.04680895842417574, 0.7921963831379304, 6.1012751698471375e-06, -4.1911929395037477e-07, 0.06562833928256072]
      - [0.00034009082629156764, 0.06578080541462444, 0.8631706119397532, 3.6238124393717414e-07, -9.169559340523134e-07, -2.2974291586934785]
      b: [0.131433651960747, 0.002042551464917848]
    minus:
      A:
      - [0.0003410928367166741, 0.01843948489184102, 0.03016371294171766, 3.6533049658291934e-07, -9.139746582880055e-07, 0.21726191095024291]
      - [0.0007109839538667161, 0.03740964531329345, 0.10114734201588027, 6.1010757873579174e-06, -4.1979886841466764e-07, -2.145792548701763]
      b: [0.0020062923938983478, 0.13142358816892677]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 0
    restarts: 10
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
    closed_loop_share: 0.5
    closed_loop_length: 10
    x_noise: 0.01
    u_spread: 0.15
    anchor_runs: file anchors-C.csv (800 rows)
    anchor_digest: d291776687196669
    band: null
    multistep: 10
    multistep_segments: 4000
  report:
    held_out_T:
      vx: {rmse: 0.040734, max: 0.125012, rmse_pct: 0.090519, max_pct: 0.277805}
      vy: {rmse: 0.158671, max: 0.54583, rmse_pct: 0.793357, max_pct: 2.729149}
      r: {rmse: 0.056677, max: 0.199055, rmse_pct: 4.723069, max_pct: 16.587953}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017348, max: 0.02695, rmse_pct: 0.038552, max_pct: 0.059889}
      vy: {rmse: 0.04185, max: 0.079352, rmse_pct: 0.20925, max_pct: 0.39676}
      r: {rmse: 0.012007, max: 0.027715, rmse_pct: 1.000616, max_pct: 2.309596}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.015429, max: 0.025947, rmse_pct: 0.034288, max_pct: 0.05766}
        vy: {rmse: 0.032547, max: 0.06729, rmse_pct: 0.162737, max_pct: 0.336448}
        r: {rmse: 0.005953, max: 0.012004, rmse_pct: 0.496061, max_pct: 1.000345}
        n: 15
      '4':
        vx: {rmse: 0.017727, max: 0.02695, rmse_pct: 0.039394, max_pct: 0.059889}
        vy: {rmse: 0.043562, max: 0.079352, rmse_pct: 0.217809, max_pct: 0.39676}
        r: {rmse: 0.012929, max: 0.027715, rmse_pct: 1.077391, max_pct: 2.309596}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.008911, loss_after: 0.005535, iterations: 69}
      held_out:
        one_step_fit:
          loss: 0.008663
          rmse_pct_j1: {vx: 0.052496, vy: 0.422838, r: 2.078602}
          rmse_pct_jH: {vx: 0.50072, vy: 3.425186, r: 4.213144}
          n: 8000
        tuned:
          loss: 0.005154
          rmse_pct_j1: {vx: 0.04683, vy: 0.32044, r: 1.722622}
          rmse_pct_jH: {vx: 0.45158, vy: 2.616125, r: 3.749217}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.005138
          rmse_pct_j1: {vx: 0.044702, vy: 0.279341, r: 1.530654}
          rmse_pct_jH: {vx: 0.382561, vy: 2.901689, r: 2.574894}
          n: 77
        tuned:
          loss: 0.002859
          rmse_pct_j1: {vx: 0.038751, vy: 0.216868, r: 1.018088}
          rmse_pct_jH: {vx: 0.360745, vy: 2.013663, r: 2.389211}
          n: 77
    grid: C
    seconds: 23.89
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
  family:
    name: F
    select: vx
    bands: [27.0, 37.0]
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.02283, max: 0.06295, rmse_pct: 0.050733, max_pct: 0.139889}
        vy: {rmse: 0.033248, max: 0.097753, rmse_pct: 0.16624, max_pct: 0.488767}
        r: {rmse: 0.00867, max: 0.027715, rmse_pct: 0.722512, max_pct: 2.309596}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001601
        rmse_pct_j1: {vx: 0.047606, vy: 0.155249, r: 0.699455}
        rmse_pct_jH: {vx: 0.468705, vy: 1.263871, r: 2.177867}
        n: 310
      held_out:
        horizon: 10
        loss: 0.00351
        rmse_pct_j1: {vx: 0.055015, vy: 0.291713, r: 1.569651}
        rmse_pct_jH: {vx: 0.538619, vy: 1.801295, r: 3.188562}
        n: 8000
