# MMPS prediction model fitted on grid T by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.999959566612147, 0.0, 0.0, 2.4290626241850606e-05, 2.5129219624797304e-05, 0.0]
      b: [-0.05008958502255588]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9046506972902123, -0.5998528692844677, 0.0, 0.0, 0.27505100557883594]
      b: [-2.004614402626423e-18]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.0034594366962590645, 0.658322342192362, 0.0, 0.0, 1.6944689177536902]
      - [4.6188989151098126e-05, 0.05790088042022336, 0.7576862060800758, -6.889502620076542e-06, 1.777766024484289e-07, -0.11415767154800642]
      b: [-3.0645205908082113e-06, -0.20126357388221608]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [4.6587990123284285e-05, -0.054440387033953215, -0.09936058452000258, -6.886739886589738e-06, 1.799943872227388e-07, 1.808707060938809]
      b: [0.0, -0.20129836156730657]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: T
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
      vx: {rmse: 0.031864, max: 0.117768, rmse_pct: 0.070809, max_pct: 0.261706}
      vy: {rmse: 0.163793, max: 0.609537, rmse_pct: 0.818963, max_pct: 3.047684}
      r: {rmse: 0.03883, max: 0.227763, rmse_pct: 3.235813, max_pct: 18.980258}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.034985, max: 0.052762, rmse_pct: 0.077744, max_pct: 0.117249}
      vy: {rmse: 0.076267, max: 0.218391, rmse_pct: 0.381334, max_pct: 1.091956}
      r: {rmse: 0.012606, max: 0.039858, rmse_pct: 1.050464, max_pct: 3.321478}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.044647, max: 0.051557, rmse_pct: 0.099216, max_pct: 0.11457}
        vy: {rmse: 0.024601, max: 0.047268, rmse_pct: 0.123004, max_pct: 0.236341}
        r: {rmse: 0.006899, max: 0.014481, rmse_pct: 0.574949, max_pct: 1.206779}
        n: 71
      '2':
        vx: {rmse: 0.042416, max: 0.052762, rmse_pct: 0.094258, max_pct: 0.117249}
        vy: {rmse: 0.064297, max: 0.140294, rmse_pct: 0.321485, max_pct: 0.701471}
        r: {rmse: 0.014325, max: 0.03923, rmse_pct: 1.193761, max_pct: 3.26916}
        n: 71
      '3':
        vx: {rmse: 0.026273, max: 0.052095, rmse_pct: 0.058384, max_pct: 0.115767}
        vy: {rmse: 0.074029, max: 0.132458, rmse_pct: 0.370144, max_pct: 0.662292}
        r: {rmse: 0.009039, max: 0.025439, rmse_pct: 0.753227, max_pct: 2.119944}
        n: 71
      '4':
        vx: {rmse: 0.024896, max: 0.048201, rmse_pct: 0.055323, max_pct: 0.107114}
        vy: {rmse: 0.117872, max: 0.218391, rmse_pct: 0.589362, max_pct: 1.091956}
        r: {rmse: 0.019906, max: 0.039858, rmse_pct: 1.658823, max_pct: 3.321478}
        n: 71
      '5':
        vx: {rmse: 0.031892, max: 0.051485, rmse_pct: 0.070871, max_pct: 0.114411}
        vy: {rmse: 0.070495, max: 0.116452, rmse_pct: 0.352477, max_pct: 0.582262}
        r: {rmse: 0.007984, max: 0.013643, rmse_pct: 0.665357, max_pct: 1.136888}
        n: 71
    grid: T
    seconds: 22.81
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
