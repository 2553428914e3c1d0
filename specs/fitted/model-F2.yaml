# member 2 of the MMPS model family F (vx in [27, 37)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3714895569042377e-05, 2.3631322142357912e-05, 0.0]
      b: [-0.02376193528383928]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.00442529387121643]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.838480154057029, -1.1110973068095866, 0.0, 0.0, 0.13577719688361467]
      b: [-3.572858178178473e-05]
    minus:
      A:
      - [0.0, 0.02462169465979496, 0.02820619699779709, 0.0, 0.0, 0.06682979952174722]
      b: [3.572858178176683e-05]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0009364113453693674, 0.10005499020186845, 0.8673597723081959, -7.716292604497231e-07, -8.366420780145261e-07, -2.297556255250725]
      - [-0.0006577232336638917, 0.06753656697830904, 0.7919574914511779, 6.834968246183492e-06, 4.6197471210402744e-07, 0.015032840967873601]
      b: [0.0450217201381699, 0.189312843537054]
    minus:
      A:
      - [-0.0009317359867445387, 0.01097320790171399, -0.02974081670416965, -7.7409906719997e-07, -8.370917928561832e-07, 0.1521554620011289]
      - [-0.0006576387725530952, 0.043493262217163056, 0.045718570533003926, 6.834665854693488e-06, 4.624579316896637e-07, -2.160351053837031]
      b: [0.044847988801487215, 0.18930879217425262]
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
      vx: {rmse: 0.049135, max: 0.127539, rmse_pct: 0.109189, max_pct: 0.283421}
      vy: {rmse: 0.12448, max: 0.685294, rmse_pct: 0.622401, max_pct: 3.426471}
      r: {rmse: 0.056174, max: 0.243984, rmse_pct: 4.681188, max_pct: 20.332019}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.014047, max: 0.028084, rmse_pct: 0.031216, max_pct: 0.062408}
      vy: {rmse: 0.020032, max: 0.046187, rmse_pct: 0.100162, max_pct: 0.230937}
      r: {rmse: 0.007223, max: 0.021739, rmse_pct: 0.601943, max_pct: 1.811571}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.009385, max: 0.010629, rmse_pct: 0.020856, max_pct: 0.023621}
        vy: {rmse: 0.017958, max: 0.03943, rmse_pct: 0.089791, max_pct: 0.197152}
        r: {rmse: 0.004915, max: 0.010897, rmse_pct: 0.40956, max_pct: 0.90808}
        n: 56
      '2':
        vx: {rmse: 0.016837, max: 0.028084, rmse_pct: 0.037415, max_pct: 0.062408}
        vy: {rmse: 0.021528, max: 0.046187, rmse_pct: 0.107639, max_pct: 0.230937}
        r: {rmse: 0.008618, max: 0.021739, rmse_pct: 0.718206, max_pct: 1.811571}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.005435, loss_after: 0.002612, iterations: 100}
      held_out:
        one_step_fit:
          loss: 0.005259
          rmse_pct_j1: {vx: 0.046654, vy: 0.221406, r: 1.562105}
          rmse_pct_jH: {vx: 0.457897, vy: 1.837189, r: 3.900833}
          n: 8000
        tuned:
          loss: 0.002682
          rmse_pct_j1: {vx: 0.041309, vy: 0.214186, r: 1.087981}
          rmse_pct_jH: {vx: 0.401511, vy: 1.496811, r: 3.665651}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001664
          rmse_pct_j1: {vx: 0.057145, vy: 0.162578, r: 0.79284}
          rmse_pct_jH: {vx: 0.595951, vy: 1.242786, r: 2.014055}
          n: 109
        tuned:
          loss: 0.000925
          rmse_pct_j1: {vx: 0.030441, vy: 0.108116, r: 0.649746}
          rmse_pct_jH: {vx: 0.284457, vy: 0.483124, r: 1.608258}
          n: 109
    grid: C
    seconds: 24.99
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
        vx: {rmse: 0.023057, max: 0.063522, rmse_pct: 0.051238, max_pct: 0.141161}
        vy: {rmse: 0.033186, max: 0.097546, rmse_pct: 0.165931, max_pct: 0.487731}
        r: {rmse: 0.009131, max: 0.02936, rmse_pct: 0.760889, max_pct: 2.446692}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001804
        rmse_pct_j1: {vx: 0.047984, vy: 0.155, r: 0.743698}
        rmse_pct_jH: {vx: 0.477264, vy: 1.288982, r: 2.310927}
        n: 310
