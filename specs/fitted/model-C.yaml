# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --restarts 10 --closed-loop-noise 0.01,0.15`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0005670565792033, 0.0, 0.0, 2.5560382654296944e-05, 2.600469956875553e-05, 0.0]
      b: [-0.05260722224377014]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9199792808513394, -0.5957309754884652, 0.0, 0.0, 0.2928350378464603]
      b: [9.277670525301967e-18]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.004911475220881768, 0.6850195968125722, 0.0, 0.0, 1.7858123559924046]
      - [-6.54872432561903e-06, 0.05431907202082135, 0.7523285448163233, -6.790845683825395e-06, 1.9337983413042367e-06, -0.1139257356750296]
      b: [1.376988428603268e-07, -0.1955897147295832]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-6.801872514069312e-06, -0.04940917817315084, -0.06732228902302309, -6.791278307592427e-06, 1.932846561795041e-06, 1.899761291552711]
      b: [0.0, -0.19558364270977283]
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
  report:
    held_out_T:
      vx: {rmse: 0.033755, max: 0.109946, rmse_pct: 0.07501, max_pct: 0.244325}
      vy: {rmse: 0.164414, max: 0.617984, rmse_pct: 0.822072, max_pct: 3.089921}
      r: {rmse: 0.039311, max: 0.213333, rmse_pct: 3.275928, max_pct: 17.77776}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.023972, max: 0.039286, rmse_pct: 0.053272, max_pct: 0.087302}
      vy: {rmse: 0.072914, max: 0.183529, rmse_pct: 0.364571, max_pct: 0.917647}
      r: {rmse: 0.011964, max: 0.034199, rmse_pct: 0.997038, max_pct: 2.849912}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.033115, max: 0.03716, rmse_pct: 0.073589, max_pct: 0.082579}
        vy: {rmse: 0.02639, max: 0.051294, rmse_pct: 0.131948, max_pct: 0.256468}
        r: {rmse: 0.005994, max: 0.012016, rmse_pct: 0.499464, max_pct: 1.001335}
        n: 71
      '2':
        vx: {rmse: 0.025109, max: 0.032857, rmse_pct: 0.055799, max_pct: 0.073016}
        vy: {rmse: 0.065556, max: 0.1512, rmse_pct: 0.327779, max_pct: 0.756002}
        r: {rmse: 0.011626, max: 0.034199, rmse_pct: 0.968871, max_pct: 2.849912}
        n: 71
      '3':
        vx: {rmse: 0.022101, max: 0.039286, rmse_pct: 0.049113, max_pct: 0.087302}
        vy: {rmse: 0.081896, max: 0.132501, rmse_pct: 0.409481, max_pct: 0.662505}
        r: {rmse: 0.012637, max: 0.033519, rmse_pct: 1.053122, max_pct: 2.793211}
        n: 71
      '4':
        vx: {rmse: 0.013854, max: 0.02427, rmse_pct: 0.030787, max_pct: 0.053933}
        vy: {rmse: 0.09365, max: 0.183529, rmse_pct: 0.468248, max_pct: 0.917647}
        r: {rmse: 0.018645, max: 0.033862, rmse_pct: 1.553728, max_pct: 2.821794}
        n: 71
      '5':
        vx: {rmse: 0.021585, max: 0.039221, rmse_pct: 0.047966, max_pct: 0.087159}
        vy: {rmse: 0.078174, max: 0.117202, rmse_pct: 0.390872, max_pct: 0.58601}
        r: {rmse: 0.006108, max: 0.011709, rmse_pct: 0.509024, max_pct: 0.975773}
        n: 71
    grid: C
    seconds: 118.88
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
