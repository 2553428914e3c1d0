# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name V --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3645052439871562e-05, 2.4604811604851346e-05, 0.0]
      b: [-0.031688961112522236]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 1.8055680485251e-06, 0.0]
      b: [-0.007628927738709274]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9310444991381996, -0.5274968415593211, 0.0, 0.0, 0.28421873970804185]
      b: [4.805007211149146e-06]
    minus:
      A:
      - [0.0, -0.010375386752926503, -0.06407681221283461, 0.0, 0.0, 0.0]
      b: [-4.805007211145046e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0007664854239078993, 0.006293280866835572, 0.6625289072519894, -5.247290152043295e-07, 7.710419124695945e-07, 1.9391222213847288]
      - [0.0007874597580500694, 0.027418126079594127, 0.7885924398846802, -6.406194213364588e-06, 1.2988117426171224e-06, -0.33180420103916053]
      b: [0.0005908348654108678, -0.1994716760286086]
    minus:
      A:
      - [-0.0007662549223644763, -0.00048572535177988046, 0.022290132229659053, -5.246925881996428e-07, 7.716802146469238e-07, -0.18365455194481473]
      - [0.0007866462254024609, -0.021611830314821032, -0.10375062186231725, -6.406561879367257e-06, 1.2964589653114992e-06, 2.0872548891649947]
      b: [0.0005829410905740726, -0.19943692555365108]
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
      vx: {rmse: 0.044156, max: 0.139764, rmse_pct: 0.098125, max_pct: 0.310587}
      vy: {rmse: 0.173446, max: 0.726405, rmse_pct: 0.86723, max_pct: 3.632025}
      r: {rmse: 0.059823, max: 0.217023, rmse_pct: 4.985283, max_pct: 18.085256}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.019672, max: 0.036967, rmse_pct: 0.043716, max_pct: 0.08215}
      vy: {rmse: 0.062514, max: 0.175416, rmse_pct: 0.312569, max_pct: 0.877081}
      r: {rmse: 0.011051, max: 0.02894, rmse_pct: 0.920936, max_pct: 2.411632}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.013308, max: 0.023027, rmse_pct: 0.029573, max_pct: 0.051172}
        vy: {rmse: 0.030091, max: 0.059219, rmse_pct: 0.150457, max_pct: 0.296095}
        r: {rmse: 0.005062, max: 0.009898, rmse_pct: 0.42182, max_pct: 0.824829}
        n: 71
      '2':
        vx: {rmse: 0.024545, max: 0.036967, rmse_pct: 0.054545, max_pct: 0.08215}
        vy: {rmse: 0.077255, max: 0.175416, rmse_pct: 0.386277, max_pct: 0.877081}
        r: {rmse: 0.009795, max: 0.02894, rmse_pct: 0.816262, max_pct: 2.411632}
        n: 71
      '3':
        vx: {rmse: 0.021062, max: 0.036967, rmse_pct: 0.046805, max_pct: 0.08215}
        vy: {rmse: 0.055042, max: 0.083062, rmse_pct: 0.275208, max_pct: 0.415309}
        r: {rmse: 0.014448, max: 0.023098, rmse_pct: 1.20397, max_pct: 1.924818}
        n: 71
      '4':
        vx: {rmse: 0.018451, max: 0.028603, rmse_pct: 0.041003, max_pct: 0.063562}
        vy: {rmse: 0.082032, max: 0.168131, rmse_pct: 0.41016, max_pct: 0.840654}
        r: {rmse: 0.010833, max: 0.018166, rmse_pct: 0.902716, max_pct: 1.513835}
        n: 71
      '5':
        vx: {rmse: 0.01927, max: 0.033628, rmse_pct: 0.042822, max_pct: 0.074729}
        vy: {rmse: 0.053918, max: 0.076968, rmse_pct: 0.269591, max_pct: 0.384842}
        r: {rmse: 0.012767, max: 0.022018, rmse_pct: 1.063937, max_pct: 1.834847}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.009834, loss_after: 0.006319, iterations: 133}
      held_out:
        one_step_fit:
          loss: 0.009739
          rmse_pct_j1: {vx: 0.06409, vy: 0.467762, r: 2.038274}
          rmse_pct_jH: {vx: 0.62052, vy: 3.178106, r: 5.259778}
          n: 8000
        tuned:
          loss: 0.006108
          rmse_pct_j1: {vx: 0.059609, vy: 0.435175, r: 1.678129}
          rmse_pct_jH: {vx: 0.574808, vy: 3.254883, r: 3.799739}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.004422
          rmse_pct_j1: {vx: 0.05094, vy: 0.380865, r: 0.951668}
          rmse_pct_jH: {vx: 0.481564, vy: 2.543355, r: 4.020027}
          n: 310
        tuned:
          loss: 0.002984
          rmse_pct_j1: {vx: 0.043403, vy: 0.328927, r: 0.931321}
          rmse_pct_jH: {vx: 0.406728, vy: 2.57405, r: 2.473102}
          n: 310
    grid: C
    seconds: 59.65
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
