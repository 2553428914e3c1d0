# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --restarts 10 --closed-loop-noise 0.01,0.15 --anchors-file specs/fitted/anchors-C.csv`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0005317288480784, 0.0, 0.0, 2.4442197849173365e-05, 2.6410379653376658e-05, 0.0]
      b: [-0.054636696081776105]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9206691123852747, -0.5915736537721508, 0.0, 0.0, 0.28921921920262395]
      b: [-1.2860440317276218e-18]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.00580539133887332, 0.6848435535112019, 0.0, 0.0, 1.7555034905639872]
      - [2.079255001300385e-05, 0.05455471478990278, 0.7527824930450455, -6.929841714520313e-06, 2.068502574364614e-06, -0.1212854045485751]
      b: [1.014525983045173e-06, -0.19888348180678686]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [2.0573087167129124e-05, -0.048746254848947, -0.06796518905223178, -6.932335981615833e-06, 2.069490260680448e-06, 1.876700271550308]
      b: [0.0, -0.19885235834547244]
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
    multistep: 0
    multistep_segments: 4000
  report:
    held_out_T:
      vx: {rmse: 0.033584, max: 0.107457, rmse_pct: 0.074632, max_pct: 0.238793}
      vy: {rmse: 0.164493, max: 0.621506, rmse_pct: 0.822465, max_pct: 3.107531}
      r: {rmse: 0.039328, max: 0.213876, rmse_pct: 3.277332, max_pct: 17.823011}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.022964, max: 0.040359, rmse_pct: 0.051032, max_pct: 0.089687}
      vy: {rmse: 0.072568, max: 0.182618, rmse_pct: 0.362842, max_pct: 0.913091}
      r: {rmse: 0.011708, max: 0.034289, rmse_pct: 0.97564, max_pct: 2.8574}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.031042, max: 0.034795, rmse_pct: 0.068981, max_pct: 0.077323}
        vy: {rmse: 0.026492, max: 0.051522, rmse_pct: 0.132458, max_pct: 0.257612}
        r: {rmse: 0.005951, max: 0.012103, rmse_pct: 0.495903, max_pct: 1.008588}
        n: 71
      '2':
        vx: {rmse: 0.021797, max: 0.030878, rmse_pct: 0.048438, max_pct: 0.068617}
        vy: {rmse: 0.06587, max: 0.151898, rmse_pct: 0.329351, max_pct: 0.759492}
        r: {rmse: 0.011658, max: 0.034289, rmse_pct: 0.971484, max_pct: 2.8574}
        n: 71
      '3':
        vx: {rmse: 0.022079, max: 0.039923, rmse_pct: 0.049065, max_pct: 0.088717}
        vy: {rmse: 0.081306, max: 0.131239, rmse_pct: 0.406529, max_pct: 0.656195}
        r: {rmse: 0.011725, max: 0.032809, rmse_pct: 0.97711, max_pct: 2.734119}
        n: 71
      '4':
        vx: {rmse: 0.01479, max: 0.027837, rmse_pct: 0.032867, max_pct: 0.061861}
        vy: {rmse: 0.093028, max: 0.182618, rmse_pct: 0.465139, max_pct: 0.913091}
        r: {rmse: 0.018794, max: 0.033217, rmse_pct: 1.566172, max_pct: 2.768085}
        n: 71
      '5':
        vx: {rmse: 0.022178, max: 0.040359, rmse_pct: 0.049285, max_pct: 0.089687}
        vy: {rmse: 0.077623, max: 0.116153, rmse_pct: 0.388117, max_pct: 0.580763}
        r: {rmse: 0.00483, max: 0.009999, rmse_pct: 0.402527, max_pct: 0.83324}
        n: 71
    grid: C
    seconds: 24.73
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
