# MMPS prediction model fitted on grid C by `mmps fit vehicle.yaml --model C --name U1 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-U1.csv --seed 3`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9992907548944746, 0.0, 0.0, 2.146236056063033e-05, 2.2200670041549955e-05, 0.0]
      b: [-3.7527081301743856e-05]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.8777223810364166, -1.7397923986776618, 0.0, 0.0, 0.023078420726032865]
      - [-0.019101200487283546, 0.867739465780826, -1.0246939210951957, -5.421896752015804e-06, 0.0, 0.08744897499282508]
      b: [-0.006004487835179778, 0.6613961449494774]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.018608498028660016, -0.0020134271352003127, -0.746544189669594, -1.8773409955687843e-06, 0.0, -0.06529245503514348]
      b: [0.0, 0.6541449680809759]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.007700951816057439, 0.10682126470973284, 0.7189756051543612, -3.7752771721136408e-06, -6.514715075714637e-07, -0.8912727473089419]
      - [0.007520050822661726, -0.015003135290781263, 0.7024186896997415, 5.347462847449443e-07, -1.1655845680683807e-07, 1.3139233271867832]
      - [0.009036387653263598, 0.050489164828164686, 0.5702361491227299, 2.7090264337723643e-06, -5.071204494610916e-07, 1.335140445259584]
      - [0.01263238288450763, 0.028803016753567716, 0.7869491801334383, -5.638660644585318e-06, 1.063784376229209e-06, -0.9124225464444299]
      b: [-0.22597430752728978, -0.15034207903998545, -0.1085552239788895, -0.49139502372005744]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.007974559025870215, 0.08864427566297423, -0.19356064392462768, 1.4350518940436087e-06, 1.1182969397004349e-07, -0.8063559975045975]
      - [0.007239962800358365, -0.03639475495928776, -0.21340037484218302, -5.441413624094889e-06, -9.244879388501606e-07, 1.406578900020362]
      - [0.009203450018146181, 0.025419333783634295, -0.08212391416597446, 2.6264677219295825e-06, -6.083475844834166e-07, -0.8271996214640949]
      b: [0.0, -0.16049630687629995, -0.2230767846953564, -0.11455648916091332]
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
    anchor_runs: file anchors-U1.csv (1360 rows)
    anchor_digest: dfb0d992f69d45fa
    band: null
    multistep: 10
    multistep_segments: 4000
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.051577, max: 0.127291, rmse_pct: 0.114616, max_pct: 0.282868}
      vy: {rmse: 0.112968, max: 0.428541, rmse_pct: 0.564839, max_pct: 2.142706}
      r: {rmse: 0.039207, max: 0.212008, rmse_pct: 3.267214, max_pct: 17.667363}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017179, max: 0.040761, rmse_pct: 0.038175, max_pct: 0.090581}
      vy: {rmse: 0.041713, max: 0.109342, rmse_pct: 0.208563, max_pct: 0.546712}
      r: {rmse: 0.009012, max: 0.022302, rmse_pct: 0.751014, max_pct: 1.858514}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.004448, max: 0.026263, rmse_pct: 0.009884, max_pct: 0.058362}
        vy: {rmse: 0.027377, max: 0.055705, rmse_pct: 0.136884, max_pct: 0.278527}
        r: {rmse: 0.003486, max: 0.008491, rmse_pct: 0.290475, max_pct: 0.707547}
        n: 71
      '2':
        vx: {rmse: 0.020114, max: 0.040761, rmse_pct: 0.044698, max_pct: 0.090581}
        vy: {rmse: 0.036369, max: 0.105189, rmse_pct: 0.181844, max_pct: 0.525947}
        r: {rmse: 0.007147, max: 0.016589, rmse_pct: 0.595608, max_pct: 1.382397}
        n: 71
      '3':
        vx: {rmse: 0.020433, max: 0.034175, rmse_pct: 0.045406, max_pct: 0.075944}
        vy: {rmse: 0.047889, max: 0.103133, rmse_pct: 0.239443, max_pct: 0.515663}
        r: {rmse: 0.008994, max: 0.016544, rmse_pct: 0.74946, max_pct: 1.37866}
        n: 71
      '4':
        vx: {rmse: 0.020106, max: 0.027784, rmse_pct: 0.044681, max_pct: 0.061743}
        vy: {rmse: 0.058991, max: 0.109342, rmse_pct: 0.294955, max_pct: 0.546712}
        r: {rmse: 0.008207, max: 0.019237, rmse_pct: 0.68394, max_pct: 1.603114}
        n: 71
      '5':
        vx: {rmse: 0.015147, max: 0.025839, rmse_pct: 0.033659, max_pct: 0.057421}
        vy: {rmse: 0.029228, max: 0.055211, rmse_pct: 0.146139, max_pct: 0.276056}
        r: {rmse: 0.013951, max: 0.022302, rmse_pct: 1.162549, max_pct: 1.858514}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.005167, loss_after: 0.002983, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.005106
          rmse_pct_j1: {vx: 0.064716, vy: 0.3461, r: 1.041448}
          rmse_pct_jH: {vx: 0.630803, vy: 1.684561, r: 4.31242}
          n: 8000
        tuned:
          loss: 0.002896
          rmse_pct_j1: {vx: 0.059778, vy: 0.311163, r: 1.046943}
          rmse_pct_jH: {vx: 0.581195, vy: 1.478064, r: 3.007566}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.008975
          rmse_pct_j1: {vx: 0.0506, vy: 0.267816, r: 1.169864}
          rmse_pct_jH: {vx: 0.483481, vy: 1.781361, r: 6.359056}
          n: 310
        tuned:
          loss: 0.003106
          rmse_pct_j1: {vx: 0.037291, vy: 0.204915, r: 0.772296}
          rmse_pct_jH: {vx: 0.342762, vy: 1.038747, r: 3.593986}
          n: 310
    grid: C
    seconds: 166.61
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
