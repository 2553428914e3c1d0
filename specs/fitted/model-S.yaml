# MMPS prediction model fitted on grid S by `mmps fit specs/vehicle.yaml --model all --constraints all`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9997140228644672, 0.0, 0.0, 2.4649564881441357e-05, 2.536544422589862e-05, 0.0]
      b: [-0.045352030230174506]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.022980001614230475, 0.85776362378127, -0.7466730655284035, 3.430269212726674e-06, -3.14387004096912e-07, 0.22548096828375833]
      - [0.0, 0.876717936277706, -1.4152404603681021, 0.0, 0.0, 0.021511137652709168]
      b: [0.5913596499111992, -5.243093297595665e-06]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.022979660433117933, 0.01895264001639007, -0.6685488777239501, 3.4307216391583887e-06, -3.155001631974976e-07, -0.20396117312521164]
      b: [0.0, 0.5913561541617198]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, -0.0009529743038130114, 0.6235354613124371, 0.0, 0.0, 1.7851302278690504]
      - [-0.00015149332127079363, 0.06246825188234633, 0.7369010399778795, -7.402664149189529e-06, 3.5563468929250274e-07, -0.09660420888628986]
      b: [-5.997856403629876e-06, -0.19654006908861185]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.0001515643736786239, -0.06342560025634741, -0.11336063652611866, -7.403420207208299e-06, 3.521042656501979e-07, 1.8816344279297672]
      b: [0.0, -0.19651586145705685]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: S
  settings:
    samples: 8000
    test_samples: 4000
    seed: 0
    restarts: 10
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
      vx: {rmse: 0.032035, max: 0.125694, rmse_pct: 0.071188, max_pct: 0.279319}
      vy: {rmse: 0.088369, max: 0.570785, rmse_pct: 0.441845, max_pct: 2.853925}
      r: {rmse: 0.040273, max: 0.269725, rmse_pct: 3.356091, max_pct: 22.477051}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.038003, max: 0.056433, rmse_pct: 0.084451, max_pct: 0.125407}
      vy: {rmse: 0.051479, max: 0.114273, rmse_pct: 0.257395, max_pct: 0.571363}
      r: {rmse: 0.015688, max: 0.053924, rmse_pct: 1.307366, max_pct: 4.49365}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.050116, max: 0.056433, rmse_pct: 0.11137, max_pct: 0.125407}
        vy: {rmse: 0.050523, max: 0.103077, rmse_pct: 0.252617, max_pct: 0.515384}
        r: {rmse: 0.007414, max: 0.015672, rmse_pct: 0.617851, max_pct: 1.305994}
        n: 71
      '2':
        vx: {rmse: 0.046694, max: 0.055438, rmse_pct: 0.103764, max_pct: 0.123195}
        vy: {rmse: 0.075616, max: 0.114273, rmse_pct: 0.37808, max_pct: 0.571363}
        r: {rmse: 0.015753, max: 0.042827, rmse_pct: 1.312788, max_pct: 3.568936}
        n: 71
      '3':
        vx: {rmse: 0.025544, max: 0.050749, rmse_pct: 0.056766, max_pct: 0.112776}
        vy: {rmse: 0.038132, max: 0.083509, rmse_pct: 0.190661, max_pct: 0.417544}
        r: {rmse: 0.016042, max: 0.041246, rmse_pct: 1.336805, max_pct: 3.437179}
        n: 71
      '4':
        vx: {rmse: 0.02988, max: 0.054158, rmse_pct: 0.066399, max_pct: 0.120351}
        vy: {rmse: 0.052446, max: 0.079005, rmse_pct: 0.26223, max_pct: 0.395023}
        r: {rmse: 0.023775, max: 0.053924, rmse_pct: 1.98124, max_pct: 4.49365}
        n: 71
      '5':
        vx: {rmse: 0.031365, max: 0.050599, rmse_pct: 0.069701, max_pct: 0.112443}
        vy: {rmse: 0.027846, max: 0.061401, rmse_pct: 0.13923, max_pct: 0.307005}
        r: {rmse: 0.010242, max: 0.018289, rmse_pct: 0.85353, max_pct: 1.524111}
        n: 71
    grid: S
    seconds: 22.43
    samples: 8000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [2, 2]
    binaries_per_step: 10
