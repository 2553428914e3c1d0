# MMPS prediction model fitted on grid S by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9996068761860526, 0.0, 0.0, 2.4348426589534413e-05, 2.532421788739463e-05, 0.0]
      b: [-0.04292072168888367]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9697775315594865, -0.46374118548819016, 0.0, 0.0, 0.20035433161776042]
      b: [7.078176748981454e-18]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0002080943419904635, 0.06434057827523619, 0.7344611198418906, 7.1771579705194195e-06, -2.5451822664585327e-08, -0.08273918353617497]
      - [0.0, 0.13164475485109972, 0.8641805745625515, 0.0, 0.0, -2.0189738357601295]
      b: [0.18951343582015368, 7.67159693148323e-07]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.00020813974814351844, 0.0672990226650856, 0.12972178238115, 7.1771262236344745e-06, -2.5436592287838042e-08, -1.9362367982180808]
      b: [0.0, 0.18951269167871249]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: S
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 0
    restarts: 20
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
  report:
    held_out_T:
      vx: {rmse: 0.032115, max: 0.127541, rmse_pct: 0.071366, max_pct: 0.283425}
      vy: {rmse: 0.184196, max: 0.811726, rmse_pct: 0.920978, max_pct: 4.058629}
      r: {rmse: 0.041187, max: 0.281344, rmse_pct: 3.432284, max_pct: 23.445353}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.038221, max: 0.05814, rmse_pct: 0.084936, max_pct: 0.129199}
      vy: {rmse: 0.071282, max: 0.192411, rmse_pct: 0.356408, max_pct: 0.962053}
      r: {rmse: 0.017828, max: 0.062872, rmse_pct: 1.485647, max_pct: 5.2393}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.049853, max: 0.05814, rmse_pct: 0.110784, max_pct: 0.129199}
        vy: {rmse: 0.03366, max: 0.066762, rmse_pct: 0.168301, max_pct: 0.333809}
        r: {rmse: 0.007552, max: 0.016017, rmse_pct: 0.629366, max_pct: 1.334791}
        n: 71
      '2':
        vx: {rmse: 0.046962, max: 0.056963, rmse_pct: 0.10436, max_pct: 0.126583}
        vy: {rmse: 0.082123, max: 0.192411, rmse_pct: 0.410617, max_pct: 0.962053}
        r: {rmse: 0.016222, max: 0.044097, rmse_pct: 1.351817, max_pct: 3.674753}
        n: 71
      '3':
        vx: {rmse: 0.025441, max: 0.05052, rmse_pct: 0.056535, max_pct: 0.112266}
        vy: {rmse: 0.088403, max: 0.107399, rmse_pct: 0.442013, max_pct: 0.536994}
        r: {rmse: 0.019728, max: 0.048146, rmse_pct: 1.643988, max_pct: 4.012207}
        n: 71
      '4':
        vx: {rmse: 0.031327, max: 0.056394, rmse_pct: 0.069617, max_pct: 0.12532}
        vy: {rmse: 0.054764, max: 0.104723, rmse_pct: 0.27382, max_pct: 0.523617}
        r: {rmse: 0.027648, max: 0.062872, rmse_pct: 2.304023, max_pct: 5.2393}
        n: 71
      '5':
        vx: {rmse: 0.031384, max: 0.050413, rmse_pct: 0.069743, max_pct: 0.11203}
        vy: {rmse: 0.081938, max: 0.098795, rmse_pct: 0.409692, max_pct: 0.493975}
        r: {rmse: 0.01074, max: 0.019603, rmse_pct: 0.894986, max_pct: 1.633608}
        n: 71
    grid: S
    seconds: 27.32
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
