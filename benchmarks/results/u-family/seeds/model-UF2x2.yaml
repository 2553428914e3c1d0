# member 2 of the MMPS model family UF2x (vx in [27, 37)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF2x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 2`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.5349321634183477e-05, 2.2578257811634417e-05, 0.0]
      b: [-0.012395245118110283]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.7301336832816601, -1.2887350385727436, 0.0, 0.0, 0.04327472710842777]
      - [0.03188498713769101, 0.9080818231234197, -1.4869417589405254, -2.824160261838683e-06, 2.894707891295249e-06, 0.04656393294332079]
      b: [-0.004847662860296207, -1.3278673718632064]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.020240485116939644, -0.19903948398390078, 0.15536273016055877, -9.921708292363116e-07, 4.188999384804568e-06, 0.025374587445924125]
      b: [0.0, -0.939726721717759]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.001771313163253708, 0.042081595738477584, 0.9894314214656431, -2.0898037997426893e-06, -4.0961118243302566e-07, -1.2878432601238592]
      - [-0.000987234038237873, -0.05383133257482789, 1.050480202846114, 4.136034713373953e-06, 2.555624095438021e-06, 0.1191003301406557]
      - [-0.0030688368527738274, 0.05640072868798697, 1.0335651466649876, -7.960377073420876e-07, 5.997720909749922e-08, -2.080361037674571]
      - [-0.0019646716251797707, 0.005190257609653918, 0.9557660086394761, 2.9211595024172136e-06, -9.154220881475247e-08, 0.13381676539728893]
      b: [0.24627923535807, 0.23917095368052185, 0.22502162826819638, 0.3429516019851965]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.000657069720230922, 0.025922779975055182, 0.1025831360730972, 2.237194033655787e-06, 1.043868785770765e-06, -1.9698927266380477]
      - [-0.0020089149013277773, -0.08423469082043511, 0.12678850281179188, -1.7975887383484926e-06, -2.6425997736575685e-07, 0.21897480201178937]
      - [-0.001983454188171205, -0.034824593873541566, 0.20512258533573394, 2.7156186432086736e-06, 0.0, -1.9714013188013866]
      b: [0.0, 0.22668588078232701, 0.19254133600733236, 0.3438087985891542]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 2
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
      vx: {rmse: 0.050576, max: 0.133964, rmse_pct: 0.112392, max_pct: 0.297697}
      vy: {rmse: 0.130759, max: 0.538804, rmse_pct: 0.653795, max_pct: 2.694018}
      r: {rmse: 0.030239, max: 0.226011, rmse_pct: 2.519891, max_pct: 18.834226}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017451, max: 0.02894, rmse_pct: 0.038781, max_pct: 0.064311}
      vy: {rmse: 0.012009, max: 0.035426, rmse_pct: 0.060045, max_pct: 0.177132}
      r: {rmse: 0.004804, max: 0.019668, rmse_pct: 0.40034, max_pct: 1.639025}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.010183, max: 0.011439, rmse_pct: 0.022628, max_pct: 0.02542}
        vy: {rmse: 0.00749, max: 0.012937, rmse_pct: 0.037448, max_pct: 0.064684}
        r: {rmse: 0.001867, max: 0.003639, rmse_pct: 0.155599, max_pct: 0.303258}
        n: 56
      '2':
        vx: {rmse: 0.021517, max: 0.02894, rmse_pct: 0.047815, max_pct: 0.064311}
        vy: {rmse: 0.014619, max: 0.035426, rmse_pct: 0.073095, max_pct: 0.177132}
        r: {rmse: 0.006207, max: 0.019668, rmse_pct: 0.517289, max_pct: 1.639025}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.00283, loss_after: 0.000923, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002893
          rmse_pct_j1: {vx: 0.049812, vy: 0.151736, r: 0.746481}
          rmse_pct_jH: {vx: 0.47686, vy: 1.491105, r: 3.562806}
          n: 8000
        tuned:
          loss: 0.000932
          rmse_pct_j1: {vx: 0.046893, vy: 0.150183, r: 0.546156}
          rmse_pct_jH: {vx: 0.4463, vy: 0.765538, r: 1.809201}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.002531
          rmse_pct_j1: {vx: 0.048897, vy: 0.082567, r: 0.511884}
          rmse_pct_jH: {vx: 0.496137, vy: 1.519704, r: 3.645542}
          n: 109
        tuned:
          loss: 0.000881
          rmse_pct_j1: {vx: 0.037693, vy: 0.064055, r: 0.429278}
          rmse_pct_jH: {vx: 0.370617, vy: 0.638953, r: 1.887107}
          n: 109
    grid: C
    seconds: 165.86
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UF2x
    select: vx
    bands: [27.0, 37.0]
    member: 2
    band: [27.0, 37.0]
    window: [25.0, 39.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.02186, max: 0.062466, rmse_pct: 0.048578, max_pct: 0.138813}
        vy: {rmse: 0.013961, max: 0.046437, rmse_pct: 0.069804, max_pct: 0.232184}
        r: {rmse: 0.006175, max: 0.019668, rmse_pct: 0.51459, max_pct: 1.639025}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001347
        rmse_pct_j1: {vx: 0.04464, vy: 0.072853, r: 0.52695}
        rmse_pct_jH: {vx: 0.448738, vy: 0.863556, r: 2.320902}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001253
        rmse_pct_j1: {vx: 0.054076, vy: 0.128068, r: 0.705804}
        rmse_pct_jH: {vx: 0.51812, vy: 0.946782, r: 1.971982}
        n: 8000
