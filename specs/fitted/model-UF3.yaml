# member 3 of the MMPS model family UF (vx in [37, 50)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-C.csv --seed 0`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.295210579330123e-05, 2.436519251892127e-05, 0.0]
      b: [-0.026098185553978345]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 1.1330096198321054, -2.1947349307826105, 0.0, 0.0, -0.4266954339428809]
      - [-0.016740113720990036, 0.9618071299679795, -1.8010570848699499, -1.1397831129387823e-06, -4.261555133734648e-06, -0.11352458517065096]
      b: [0.02915544944656116, 0.9509100001880499]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.016227712804310766, 0.17398518237576152, -0.48042797215630784, -1.2120712405015626e-06, -4.323682521299114e-06, -0.3153917318306093]
      b: [0.0, 0.9326923176547426]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0005940434507709653, 0.07011635614713867, 0.802493218684185, 4.367912711318672e-06, 1.0272485303009239e-06, 0.3749212063889157]
      - [0.00015491337092137035, 0.10479594426086603, 0.8790263532164566, 0.0, 6.017982082706096e-08, -1.5135421354809577]
      - [0.00040335626279107737, 0.008287553047477102, 0.9532378531620482, 3.578892137165053e-06, 8.928003467357422e-07, 0.09218068920537867]
      - [0.002374919616873886, 0.09811039570000757, 0.8946514042259446, -5.705037174878619e-06, 0.0, -2.2080290726905454]
      b: [0.08903805945957638, 0.0014105243066609944, 0.009463067820427625, -0.1977946741878435]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0005681078202954138, 0.037505857646212094, 0.07467080688084898, 4.3140184697814104e-06, 1.0160943583122015e-06, -1.9470685889735555]
      - [0.0006811122998808262, 0.09588426829023285, -0.07065315799984323, 3.7356874648035623e-06, 9.510242749604658e-07, -1.6307348612036645]
      - [-0.0008253590536829755, 0.018653231458281648, -0.03373729128697997, -3.331281410322782e-06, 3.7233425339106e-07, 0.6053888929092915]
      b: [0.0, 0.08987919815539323, 0.0066506795263717305, -0.053893439984807064]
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
      vx: {rmse: 0.041729, max: 0.13069, rmse_pct: 0.09273, max_pct: 0.290422}
      vy: {rmse: 0.078055, max: 0.388941, rmse_pct: 0.390276, max_pct: 1.944707}
      r: {rmse: 0.030328, max: 0.128178, rmse_pct: 2.52735, max_pct: 10.681522}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.01772, max: 0.028189, rmse_pct: 0.039378, max_pct: 0.062642}
      vy: {rmse: 0.017118, max: 0.045555, rmse_pct: 0.085588, max_pct: 0.227773}
      r: {rmse: 0.003483, max: 0.007742, rmse_pct: 0.290272, max_pct: 0.645142}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.012882, max: 0.025692, rmse_pct: 0.028627, max_pct: 0.057093}
        vy: {rmse: 0.012923, max: 0.022842, rmse_pct: 0.064616, max_pct: 0.114211}
        r: {rmse: 0.002922, max: 0.005065, rmse_pct: 0.243513, max_pct: 0.42212}
        n: 15
      '4':
        vx: {rmse: 0.018582, max: 0.028189, rmse_pct: 0.041293, max_pct: 0.062642}
        vy: {rmse: 0.017878, max: 0.045555, rmse_pct: 0.089391, max_pct: 0.227773}
        r: {rmse: 0.003591, max: 0.007742, rmse_pct: 0.299218, max_pct: 0.645142}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.003208, loss_after: 0.000906, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.003204
          rmse_pct_j1: {vx: 0.052496, vy: 0.1514, r: 0.76467}
          rmse_pct_jH: {vx: 0.50072, vy: 2.102684, r: 3.401126}
          n: 8000
        tuned:
          loss: 0.000859
          rmse_pct_j1: {vx: 0.047143, vy: 0.133468, r: 0.508013}
          rmse_pct_jH: {vx: 0.451626, vy: 0.979301, r: 1.710904}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.000698
          rmse_pct_j1: {vx: 0.044702, vy: 0.110206, r: 0.487053}
          rmse_pct_jH: {vx: 0.382561, vy: 0.858242, r: 1.468179}
          n: 77
        tuned:
          loss: 0.000466
          rmse_pct_j1: {vx: 0.039357, vy: 0.089462, r: 0.301917}
          rmse_pct_jH: {vx: 0.367547, vy: 0.550252, r: 1.408134}
          n: 77
    grid: C
    seconds: 143.78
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
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.020581, max: 0.061555, rmse_pct: 0.045736, max_pct: 0.13679}
        vy: {rmse: 0.012233, max: 0.045555, rmse_pct: 0.061167, max_pct: 0.227773}
        r: {rmse: 0.004329, max: 0.019283, rmse_pct: 0.360747, max_pct: 1.606945}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.000675
        rmse_pct_j1: {vx: 0.041795, vy: 0.063172, r: 0.37912}
        rmse_pct_jH: {vx: 0.41705, vy: 0.567168, r: 1.61856}
        n: 310
      held_out:
        horizon: 10
        loss: 0.00098
        rmse_pct_j1: {vx: 0.05448, vy: 0.125351, r: 0.58468}
        rmse_pct_jH: {vx: 0.518063, vy: 0.881174, r: 1.736812}
        n: 8000
