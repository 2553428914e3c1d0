# member 3 of the MMPS model family UG (vx in [37, 50)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name UG --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-UG.csv --seed 0 --out /tmp/s14/ugfit`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.2527160712074467e-05, 2.481401974764237e-05, 0.0]
      b: [-0.026745860883070256]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.7782732358975774, -1.4701624256559074, 0.0, 0.0, 0.5961549263946576]
      - [0.017274640971023027, 0.9466519498557172, -1.7401489758820028, 0.0, 2.8533048215531518e-06, -0.17672767152995708]
      b: [-0.0023272633799231255, -0.9269915262421946]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.015875952061193733, -0.1757866847790366, 0.2596516887264781, -1.2285633274953555e-06, 8.893593495837916e-07, 0.7937441857154531]
      b: [0.0, -0.8866189666928472]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0008929969219598165, 0.11017555410774167, 0.8845159932294249, -5.002864295629006e-07, -2.1890772292634402e-07, -1.7934889436445125]
      - [0.002545363406199032, 0.012122386738128772, 1.2022291779164562, -1.1547782407580847e-05, -2.2562798400271733e-06, -2.7366184108435543]
      - [0.0003447040829914772, 0.008238188688506025, 0.9506820949368744, 3.1374315278297924e-06, 2.55212882159285e-07, 0.21774407496016054]
      - [0.0008488369001061984, 0.06794419431329816, 0.7930185682763876, 3.4264066182469643e-06, 0.0, 0.4186188660840005]
      b: [0.004284954767990648, -0.7601326314344562, 0.004316678500597056, 0.07304307309615544]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-6.786474075491564e-05, 0.09998290803984171, -0.06474594163376267, 3.11055252011857e-06, 1.1867601577573608e-07, -1.7482141695052202]
      - [0.00039382711949545023, -0.0018934441694205269, -0.04802833977934785, -3.387765805143626e-06, 6.384911536688385e-07, 0.5410537221871793]
      - [0.0007094768944370769, 0.03717340685662902, 0.0481545725514032, 3.4971383867041034e-06, 0.0, -1.7815990622184874]
      b: [0.0, 0.016676210311308448, -0.08740491728767151, 0.07854357011735423]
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
    anchor_runs: file anchors-UG.csv (1920 rows)
    anchor_digest: e1749932ec74ef86
    band: null
    multistep: 10
    multistep_segments: 4000
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.041922, max: 0.129193, rmse_pct: 0.09316, max_pct: 0.287095}
      vy: {rmse: 0.099727, max: 0.387815, rmse_pct: 0.498633, max_pct: 1.939073}
      r: {rmse: 0.026776, max: 0.254041, rmse_pct: 2.231373, max_pct: 21.170091}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017949, max: 0.028537, rmse_pct: 0.039886, max_pct: 0.063416}
      vy: {rmse: 0.024629, max: 0.040359, rmse_pct: 0.123146, max_pct: 0.201795}
      r: {rmse: 0.002988, max: 0.007656, rmse_pct: 0.249034, max_pct: 0.637981}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.0121, max: 0.026519, rmse_pct: 0.026888, max_pct: 0.058932}
        vy: {rmse: 0.017318, max: 0.028129, rmse_pct: 0.086588, max_pct: 0.140647}
        r: {rmse: 0.003251, max: 0.005811, rmse_pct: 0.270906, max_pct: 0.484262}
        n: 15
      '4':
        vx: {rmse: 0.018955, max: 0.028537, rmse_pct: 0.042122, max_pct: 0.063416}
        vy: {rmse: 0.025911, max: 0.040359, rmse_pct: 0.129556, max_pct: 0.201795}
        r: {rmse: 0.00293, max: 0.007656, rmse_pct: 0.244162, max_pct: 0.637981}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002959, loss_after: 0.001734, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002844
          rmse_pct_j1: {vx: 0.053662, vy: 0.147164, r: 0.744271}
          rmse_pct_jH: {vx: 0.520309, vy: 1.967215, r: 3.276234}
          n: 8000
        tuned:
          loss: 0.001675
          rmse_pct_j1: {vx: 0.045031, vy: 0.128143, r: 0.653696}
          rmse_pct_jH: {vx: 0.451895, vy: 1.361603, r: 2.367062}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.0005
          rmse_pct_j1: {vx: 0.044673, vy: 0.109292, r: 0.344624}
          rmse_pct_jH: {vx: 0.383955, vy: 0.812345, r: 1.32977}
          n: 77
        tuned:
          loss: 0.000327
          rmse_pct_j1: {vx: 0.039834, vy: 0.124543, r: 0.2604}
          rmse_pct_jH: {vx: 0.370907, vy: 1.035453, r: 0.669393}
          n: 77
    grid: C
    seconds: 85.3
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UG
    select: vx
    bands: [27.0, 37.0]
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.013685, max: 0.028537, rmse_pct: 0.030412, max_pct: 0.063416}
        vy: {rmse: 0.017729, max: 0.060982, rmse_pct: 0.088646, max_pct: 0.304908}
        r: {rmse: 0.003616, max: 0.018741, rmse_pct: 0.301355, max_pct: 1.561727}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.000398
        rmse_pct_j1: {vx: 0.029792, vy: 0.089238, r: 0.319143}
        rmse_pct_jH: {vx: 0.280833, vy: 0.639092, r: 1.12363}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001058
        rmse_pct_j1: {vx: 0.043677, vy: 0.13813, r: 0.56684}
        rmse_pct_jH: {vx: 0.427435, vy: 0.996044, r: 1.829509}
        n: 8000
