# MMPS prediction model fitted on grid R by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9993626006538758, 0.0, 0.0, 2.406837285965009e-05, 2.5620716202820952e-05, 0.0]
      b: [-0.009678733937221767]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9398214396751515, -1.3121426164428602, 0.0, 0.0, 0.11752424732945607]
      b: [-7.956528319495794e-18]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0029015667780822674, -0.013403722666889334, 0.9936820938944009, -1.678805244698213e-07, -1.1250190276769446e-08, 0.23490777161178567]
      - [-1.4761241899629485e-06, 0.0676459227404861, 0.8187812500768151, 2.5849872076866207e-08, 0.0, 0.38392439777727366]
      b: [-0.10722171647188106, 0.00010989856601404348]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.002903075485630194, 0.08105293712103374, -0.17494761157000807, -1.3095630076883423e-07, -6.723368336292838e-09, 0.14901271493650162]
      b: [0.0, -0.10710708058737736]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: R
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
      vx: {rmse: 0.042016, max: 0.126058, rmse_pct: 0.09337, max_pct: 0.28013}
      vy: {rmse: 0.292993, max: 0.777436, rmse_pct: 1.464966, max_pct: 3.88718}
      r: {rmse: 0.072731, max: 0.201859, rmse_pct: 6.060915, max_pct: 16.821549}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.020523, max: 0.043384, rmse_pct: 0.045607, max_pct: 0.096409}
      vy: {rmse: 0.235325, max: 0.469756, rmse_pct: 1.176624, max_pct: 2.348782}
      r: {rmse: 0.091439, max: 0.174412, rmse_pct: 7.619876, max_pct: 14.534297}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.02376, max: 0.034487, rmse_pct: 0.052801, max_pct: 0.076637}
        vy: {rmse: 0.060967, max: 0.119973, rmse_pct: 0.304834, max_pct: 0.599867}
        r: {rmse: 0.023545, max: 0.045411, rmse_pct: 1.962098, max_pct: 3.78428}
        n: 71
      '2':
        vx: {rmse: 0.020809, max: 0.030788, rmse_pct: 0.046241, max_pct: 0.068417}
        vy: {rmse: 0.10784, max: 0.184322, rmse_pct: 0.539198, max_pct: 0.92161}
        r: {rmse: 0.056736, max: 0.103955, rmse_pct: 4.727966, max_pct: 8.662951}
        n: 71
      '3':
        vx: {rmse: 0.024432, max: 0.043384, rmse_pct: 0.054293, max_pct: 0.096409}
        vy: {rmse: 0.374373, max: 0.469756, rmse_pct: 1.871864, max_pct: 2.348782}
        r: {rmse: 0.106042, max: 0.133187, rmse_pct: 8.836796, max_pct: 11.098933}
        n: 71
      '4':
        vx: {rmse: 0.016568, max: 0.033793, rmse_pct: 0.036817, max_pct: 0.075095}
        vy: {rmse: 0.112192, max: 0.162064, rmse_pct: 0.560958, max_pct: 0.810321}
        r: {rmse: 0.131573, max: 0.174412, rmse_pct: 10.964428, max_pct: 14.534297}
        n: 71
      '5':
        vx: {rmse: 0.015396, max: 0.02079, rmse_pct: 0.034213, max_pct: 0.046201}
        vy: {rmse: 0.329849, max: 0.418266, rmse_pct: 1.649246, max_pct: 2.091329}
        r: {rmse: 0.097342, max: 0.142504, rmse_pct: 8.111806, max_pct: 11.875318}
        n: 71
    grid: R
    seconds: 33.59
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
