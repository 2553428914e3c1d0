# member 1 of the MMPS model family F (vx in [5, 27)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9930662256154255, 0.0, 0.0, 2.4699620706953418e-05, 2.1098288725082813e-05, 0.0]
      b: [0.1250160831388486]
    minus:
      A:
      - [0.00625972843151697, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.12657677178992946]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9095620029559536, -0.3442726974729982, 0.0, 0.0, 0.21721022166848616]
      b: [-3.569994930890422e-06]
    minus:
      A:
      - [0.0, -0.015015430336899005, -0.08430870072934377, 0.0, 0.0, 0.09007163181863558]
      b: [3.5699949308762316e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0022571130884614507, 0.06637682168036738, 0.7345196687698943, 7.3031785986380025e-06, -6.157510534688962e-07, -0.019709100898877445]
      - [0.0030339489699393995, 0.10965939123664095, 0.9463996192380312, -6.081497551965551e-07, 0.0, -2.145274050097845]
      b: [0.21615463080771052, -0.03280610996713606]
    minus:
      A:
      - [0.003039542296510727, 0.03730953609084396, -0.08610854281835768, -6.714551107117895e-07, 0.0, 0.09274924274221229]
      - [-0.002262879853277668, 0.0805479679672232, 0.12568433043026508, 7.341241084628782e-06, -6.178092588296405e-07, -2.0328141307713516]
      b: [-0.03293248615290819, 0.21629653204903312]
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
      vx: {rmse: 0.103102, max: 0.294424, rmse_pct: 0.229115, max_pct: 0.654275}
      vy: {rmse: 0.135761, max: 0.816193, rmse_pct: 0.678806, max_pct: 4.080967}
      r: {rmse: 0.064535, max: 0.220877, rmse_pct: 5.377886, max_pct: 18.406386}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.031091, max: 0.06295, rmse_pct: 0.069091, max_pct: 0.139889}
      vy: {rmse: 0.036661, max: 0.097753, rmse_pct: 0.183306, max_pct: 0.488767}
      r: {rmse: 0.008566, max: 0.025249, rmse_pct: 0.71387, max_pct: 2.104045}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.018743, max: 0.024894, rmse_pct: 0.041651, max_pct: 0.055319}
        vy: {rmse: 0.04295, max: 0.097753, rmse_pct: 0.214752, max_pct: 0.488767}
        r: {rmse: 0.010535, max: 0.025249, rmse_pct: 0.877957, max_pct: 2.104045}
        n: 71
      '5':
        vx: {rmse: 0.039774, max: 0.06295, rmse_pct: 0.088387, max_pct: 0.139889}
        vy: {rmse: 0.029041, max: 0.054261, rmse_pct: 0.145203, max_pct: 0.271307}
        r: {rmse: 0.005981, max: 0.015283, rmse_pct: 0.49841, max_pct: 1.273602}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.006677, loss_after: 0.002629, iterations: 184}
      held_out:
        one_step_fit:
          loss: 0.006359
          rmse_pct_j1: {vx: 0.072753, vy: 0.338145, r: 2.054884}
          rmse_pct_jH: {vx: 0.707896, vy: 1.534714, r: 4.209748}
          n: 8000
        tuned:
          loss: 0.00257
          rmse_pct_j1: {vx: 0.065649, vy: 0.335442, r: 1.462257}
          rmse_pct_jH: {vx: 0.650576, vy: 1.278689, r: 2.534184}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001505
          rmse_pct_j1: {vx: 0.043328, vy: 0.18118, r: 0.778759}
          rmse_pct_jH: {vx: 0.393302, vy: 1.356743, r: 1.85412}
          n: 124
        tuned:
          loss: 0.001865
          rmse_pct_j1: {vx: 0.063317, vy: 0.144146, r: 0.602448}
          rmse_pct_jH: {vx: 0.64179, vy: 1.156331, r: 2.722711}
          n: 124
    grid: C
    seconds: 48.98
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
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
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
