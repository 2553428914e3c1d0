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
      - [0.0, 0.9653515807262625, -0.48397592396040884, 0.0, 0.0, 0.20057192833483484]
      b: [1.6732479396244514e-17]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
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
      vy: {rmse: 0.18123, max: 0.791778, rmse_pct: 0.906151, max_pct: 3.958892}
      r: {rmse: 0.040273, max: 0.269725, rmse_pct: 3.356091, max_pct: 22.477051}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.038003, max: 0.056433, rmse_pct: 0.084451, max_pct: 0.125407}
      vy: {rmse: 0.071972, max: 0.187919, rmse_pct: 0.35986, max_pct: 0.939593}
      r: {rmse: 0.015688, max: 0.053924, rmse_pct: 1.307366, max_pct: 4.49365}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.050116, max: 0.056433, rmse_pct: 0.11137, max_pct: 0.125407}
        vy: {rmse: 0.033011, max: 0.065332, rmse_pct: 0.165055, max_pct: 0.326659}
        r: {rmse: 0.007414, max: 0.015672, rmse_pct: 0.617851, max_pct: 1.305994}
        n: 71
      '2':
        vx: {rmse: 0.046694, max: 0.055438, rmse_pct: 0.103764, max_pct: 0.123195}
        vy: {rmse: 0.080028, max: 0.187919, rmse_pct: 0.400138, max_pct: 0.939593}
        r: {rmse: 0.015753, max: 0.042827, rmse_pct: 1.312788, max_pct: 3.568936}
        n: 71
      '3':
        vx: {rmse: 0.025544, max: 0.050749, rmse_pct: 0.056766, max_pct: 0.112776}
        vy: {rmse: 0.091157, max: 0.112374, rmse_pct: 0.455786, max_pct: 0.56187}
        r: {rmse: 0.016042, max: 0.041246, rmse_pct: 1.336805, max_pct: 3.437179}
        n: 71
      '4':
        vx: {rmse: 0.02988, max: 0.054158, rmse_pct: 0.066399, max_pct: 0.120351}
        vy: {rmse: 0.054304, max: 0.107741, rmse_pct: 0.271521, max_pct: 0.538706}
        r: {rmse: 0.023775, max: 0.053924, rmse_pct: 1.98124, max_pct: 4.49365}
        n: 71
      '5':
        vx: {rmse: 0.031365, max: 0.050599, rmse_pct: 0.069701, max_pct: 0.112443}
        vy: {rmse: 0.08454, max: 0.102555, rmse_pct: 0.422702, max_pct: 0.512777}
        r: {rmse: 0.010242, max: 0.018289, rmse_pct: 0.85353, max_pct: 1.524111}
        n: 71
    grid: S
    seconds: 5.03
    samples: 8000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
