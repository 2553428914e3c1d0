# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name V0 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.28374088439511e-05, 2.2784375424658206e-05, 0.0]
      b: [-0.025193106747180418]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9414143477320036, -0.4634469398843198, 0.0, 0.0, 0.2793310185817363]
      b: [-5.837429317530542e-06]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.006727791721235741, 0.6392800201922066, 0.0, 0.0, 2.1283132454025258]
      - [0.0015463754866372216, 0.02790901673650439, 0.7666044480547317, -5.88040683213438e-06, 5.121754779366922e-07, -0.14809755651617423]
      b: [-5.508508114190897e-06, -0.19969363743970192]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0015509098849547027, -0.02116432956957837, -0.12724876877505495, -5.868741049147275e-06, 5.157204824918098e-07, 2.276501228756038]
      b: [0.0, -0.19984989032421305]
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
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.044793, max: 0.140147, rmse_pct: 0.099541, max_pct: 0.311438}
      vy: {rmse: 0.173326, max: 0.726493, rmse_pct: 0.86663, max_pct: 3.632466}
      r: {rmse: 0.059887, max: 0.217102, rmse_pct: 4.990578, max_pct: 18.09184}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.019161, max: 0.038175, rmse_pct: 0.04258, max_pct: 0.084833}
      vy: {rmse: 0.062545, max: 0.175318, rmse_pct: 0.312726, max_pct: 0.876589}
      r: {rmse: 0.011085, max: 0.028923, rmse_pct: 0.923753, max_pct: 2.41022}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.01062, max: 0.024155, rmse_pct: 0.0236, max_pct: 0.053677}
        vy: {rmse: 0.030069, max: 0.059187, rmse_pct: 0.150345, max_pct: 0.295933}
        r: {rmse: 0.005061, max: 0.009883, rmse_pct: 0.421724, max_pct: 0.823575}
        n: 71
      '2':
        vx: {rmse: 0.022527, max: 0.038175, rmse_pct: 0.05006, max_pct: 0.084833}
        vy: {rmse: 0.077175, max: 0.175318, rmse_pct: 0.385873, max_pct: 0.876589}
        r: {rmse: 0.009799, max: 0.028923, rmse_pct: 0.816554, max_pct: 2.41022}
        n: 71
      '3':
        vx: {rmse: 0.021129, max: 0.038175, rmse_pct: 0.046953, max_pct: 0.084833}
        vy: {rmse: 0.055414, max: 0.083506, rmse_pct: 0.27707, max_pct: 0.41753}
        r: {rmse: 0.014498, max: 0.023211, rmse_pct: 1.208181, max_pct: 1.934231}
        n: 71
      '4':
        vx: {rmse: 0.019201, max: 0.029363, rmse_pct: 0.04267, max_pct: 0.065251}
        vy: {rmse: 0.081776, max: 0.167738, rmse_pct: 0.40888, max_pct: 0.83869}
        r: {rmse: 0.010827, max: 0.018162, rmse_pct: 0.902224, max_pct: 1.513522}
        n: 71
      '5':
        vx: {rmse: 0.02001, max: 0.034818, rmse_pct: 0.044466, max_pct: 0.077373}
        vy: {rmse: 0.054234, max: 0.077334, rmse_pct: 0.271172, max_pct: 0.386668}
        r: {rmse: 0.012859, max: 0.022173, rmse_pct: 1.07158, max_pct: 1.847758}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.009834, loss_after: 0.006319, iterations: 126}
      held_out:
        one_step_fit:
          loss: 0.00974
          rmse_pct_j1: {vx: 0.06409, vy: 0.467762, r: 2.038302}
          rmse_pct_jH: {vx: 0.62052, vy: 3.178142, r: 5.259876}
          n: 8000
        tuned:
          loss: 0.006107
          rmse_pct_j1: {vx: 0.059369, vy: 0.435157, r: 1.680061}
          rmse_pct_jH: {vx: 0.572769, vy: 3.253735, r: 3.803928}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.004422
          rmse_pct_j1: {vx: 0.05094, vy: 0.380865, r: 0.951702}
          rmse_pct_jH: {vx: 0.481564, vy: 2.543305, r: 4.020297}
          n: 310
        tuned:
          loss: 0.002992
          rmse_pct_j1: {vx: 0.042543, vy: 0.329111, r: 0.933839}
          rmse_pct_jH: {vx: 0.392744, vy: 2.577627, r: 2.473443}
          n: 310
    grid: C
    seconds: 41.62
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
