# member 2 of the MMPS model family F (vx in [27, 37)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.231299063649668e-05, 2.388316266939511e-05, 0.0]
      b: [-0.02894212164334225]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.003757855348760762]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.8395199218865526, -1.1042162400342865, 0.0, 0.0, 0.13067906434028337]
      b: [-4.072383534497401e-06]
    minus:
      A:
      - [0.0, 0.0237204646776629, 0.03036571669942881, 0.0, 0.0, 0.06861530881386334]
      b: [4.072383534458496e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0008807084239150355, 0.06754104343616223, 0.7895388879507544, 7.724301885478215e-06, 1.111801295030557e-06, 0.003084631079915474]
      - [-0.0008551234464394193, 0.10136769255608143, 0.8699924291280925, -3.956651554587136e-07, -1.636071927281983e-06, -2.2608062415389707]
      b: [0.2036096463009763, 0.04056320683046956]
    minus:
      A:
      - [-0.0008553084632877847, 0.008698709158696801, -0.02401857161884862, -3.9672879449766113e-07, -1.638240684353247e-06, 0.15928859843520748]
      - [-0.0008774871798116477, 0.04253207713588735, 0.05643674283659059, 7.724513523882198e-06, 1.1111853669879633e-06, -2.1045290560559975]
      b: [0.04056898809544469, 0.20350072715174577]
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
      vx: {rmse: 0.047448, max: 0.126006, rmse_pct: 0.10544, max_pct: 0.280013}
      vy: {rmse: 0.123559, max: 0.679079, rmse_pct: 0.617797, max_pct: 3.395395}
      r: {rmse: 0.055943, max: 0.248276, rmse_pct: 4.661938, max_pct: 20.689678}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.013127, max: 0.032672, rmse_pct: 0.029171, max_pct: 0.072604}
      vy: {rmse: 0.02003, max: 0.048034, rmse_pct: 0.100149, max_pct: 0.240168}
      r: {rmse: 0.005517, max: 0.014403, rmse_pct: 0.459783, max_pct: 1.200262}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.008343, max: 0.009568, rmse_pct: 0.018541, max_pct: 0.021263}
        vy: {rmse: 0.018307, max: 0.040061, rmse_pct: 0.091533, max_pct: 0.200307}
        r: {rmse: 0.003457, max: 0.007399, rmse_pct: 0.288061, max_pct: 0.616545}
        n: 56
      '2':
        vx: {rmse: 0.015916, max: 0.032672, rmse_pct: 0.035369, max_pct: 0.072604}
        vy: {rmse: 0.021291, max: 0.048034, rmse_pct: 0.106454, max_pct: 0.240168}
        r: {rmse: 0.00671, max: 0.014403, rmse_pct: 0.559187, max_pct: 1.200262}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.00517, loss_after: 0.002451, iterations: 91}
      held_out:
        one_step_fit:
          loss: 0.00514
          rmse_pct_j1: {vx: 0.049189, vy: 0.218416, r: 1.453925}
          rmse_pct_jH: {vx: 0.474044, vy: 1.834652, r: 3.774718}
          n: 8000
        tuned:
          loss: 0.002472
          rmse_pct_j1: {vx: 0.044811, vy: 0.211993, r: 1.120718}
          rmse_pct_jH: {vx: 0.423687, vy: 1.37019, r: 3.28025}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.000974
          rmse_pct_j1: {vx: 0.047488, vy: 0.161328, r: 0.648184}
          rmse_pct_jH: {vx: 0.482599, vy: 1.062685, r: 1.396613}
          n: 109
        tuned:
          loss: 0.000412
          rmse_pct_j1: {vx: 0.028704, vy: 0.108102, r: 0.496296}
          rmse_pct_jH: {vx: 0.253539, vy: 0.396794, r: 1.011808}
          n: 109
    grid: C
    seconds: 25.03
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
    member: 2
    band: [27.0, 37.0]
    window: [25.0, 39.0]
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
