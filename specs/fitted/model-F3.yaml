# member 3 of the MMPS model family F (vx in [40, 50)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=28,40 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 3.177649967154426e-05, 2.793532058590542e-05, 0.0]
      b: [-0.023311903931687153]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.0027851704819183386]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.8984238391666308, -1.4304363286771924, 0.0, 0.0, -0.039033873465629886]
      b: [1.4128031159491217e-05]
    minus:
      A:
      - [0.0, -0.012328634113395675, -0.23690828834980376, 0.0, 0.0, 0.1664000689535301]
      b: [-1.4128031159452024e-05]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.00015016857570910423, 0.062156877902591855, 0.9055562378154387, -1.3294386219940225e-06, -4.7546435081500684e-07, -2.089931969412833]
      - [-0.0005940473215841998, 0.041068955226824876, 0.7896745082382954, 5.918717895844303e-06, 3.7643868849736277e-07, 0.11617402097450018]
      b: [0.027662854743887497, 0.15985169977649707]
    minus:
      A:
      - [0.00010502110089809754, 0.018542619222238793, -0.01961411152166154, -1.2878359559274003e-06, -4.965278496049398e-07, 0.029957654357014776]
      - [-0.0005809799902315884, 0.039610701465320045, 0.0959719657143587, 5.898236068895354e-06, 3.829617380292414e-07, -2.176262985030702]
      b: [0.029537179697149835, 0.15929726069068165]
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
    anchor_runs: NL-1,T-BMP on maneuvers 1,2,3,4,5 at mu mu0,0.7
    band: null
    multistep: 10
    multistep_segments: 4000
  report:
    held_out_T:
      vx: {rmse: 0.036, max: 0.132674, rmse_pct: 0.079999, max_pct: 0.294832}
      vy: {rmse: 0.174718, max: 0.563625, rmse_pct: 0.873592, max_pct: 2.818123}
      r: {rmse: 0.060457, max: 0.171617, rmse_pct: 5.038071, max_pct: 14.301405}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.010989, max: 0.016951, rmse_pct: 0.02442, max_pct: 0.037669}
      vy: {rmse: 0.054391, max: 0.114884, rmse_pct: 0.271956, max_pct: 0.574418}
      r: {rmse: 0.010047, max: 0.020973, rmse_pct: 0.837234, max_pct: 1.747788}
      n: 52
    maneuvers:
      '4':
        vx: {rmse: 0.010989, max: 0.016951, rmse_pct: 0.02442, max_pct: 0.037669}
        vy: {rmse: 0.054391, max: 0.114884, rmse_pct: 0.271956, max_pct: 0.574418}
        r: {rmse: 0.010047, max: 0.020973, rmse_pct: 0.837234, max_pct: 1.747788}
        n: 52
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.010322, loss_after: 0.005226, iterations: 170}
      held_out:
        one_step_fit:
          loss: 0.009929
          rmse_pct_j1: {vx: 0.044756, vy: 0.330474, r: 2.274067}
          rmse_pct_jH: {vx: 0.432627, vy: 3.377125, r: 4.695236}
          n: 8000
        tuned:
          loss: 0.004918
          rmse_pct_j1: {vx: 0.039712, vy: 0.250957, r: 1.657328}
          rmse_pct_jH: {vx: 0.395463, vy: 2.50633, r: 3.923015}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.006864
          rmse_pct_j1: {vx: 0.033976, vy: 0.33356, r: 1.609799}
          rmse_pct_jH: {vx: 0.281085, vy: 3.797204, r: 2.878139}
          n: 52
        tuned:
          loss: 0.002482
          rmse_pct_j1: {vx: 0.02442, vy: 0.271956, r: 0.837234}
          rmse_pct_jH: {vx: 0.206014, vy: 2.600787, r: 1.692617}
          n: 52
    grid: C
    seconds: 32.53
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
  family:
    name: F
    select: vx
    bands: [28.0, 40.0]
    member: 3
    band: [40.0, 50.0]
    window: [38.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.028389, max: 0.084946, rmse_pct: 0.063087, max_pct: 0.188768}
        vy: {rmse: 0.041033, max: 0.128482, rmse_pct: 0.205166, max_pct: 0.64241}
        r: {rmse: 0.009618, max: 0.026515, rmse_pct: 0.801515, max_pct: 2.209584}
        n: 355
      rows_per_member: [142, 161, 52]
      multistep:
        horizon: 10
        loss: 0.002055
        rmse_pct_j1: {vx: 0.055712, vy: 0.202207, r: 0.796679}
        rmse_pct_jH: {vx: 0.555269, vy: 1.7135, r: 2.273297}
        n: 310
