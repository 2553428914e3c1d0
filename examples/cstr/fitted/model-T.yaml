# MMPS prediction model fitted on grid T by `mmps fit examples/cstr/cstr.yaml --model T --constraints RMP,BMP --constraint-modes BMP=3+2 --domain none --mirror none --samples 4000 --constraint-samples 3000 --test-samples 1000 --restarts 5`
outputs:
  C:
    variables: [C, T, Tc]
    plus:
      A:
      - [0.9455687527036821, -0.0003558469071720721, -1.8803602131896307e-05]
      - [0.8491031321861587, 0.0009543670999741018, 0.00016805375124810188]
      b: [0.1685844846859164, -0.33487178311671917]
    minus:
      A:
      - [0.0, 0.0, 0.0]
      - [0.08682852064288214, 0.0028278720031744637, 0.00017765191210693485]
      b: [0.0, -1.0769539929931582]
  T:
    variables: [C, T, Tc]
    plus:
      A:
      - [20.326164444599648, 0.663908212081227, 0.0626827358983783]
      - [37.67360372885736, 1.2300971826698879, 0.0991249058037602]
      b: [93.83436090514282, -122.05332552777577]
    minus:
      A:
      - [0.0, 0.0, 0.0]
      - [19.199026968577538, -0.26355908794008404, -0.038008295951982504]
      b: [0.0, 101.44107459371243]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: T
  settings:
    samples: 4000
    constraint_samples: 3000
    test_samples: 1000
    seed: 0
    restarts: 5
    constraint_restarts: 5
    modes: {}
    constraint_modes:
      RMP: [2, 1]
      BMP: [3, 2]
      REL: 2
      BEL: 2
    domain: null
    mirror: []
    constraint: G
    ff_target: 0.05
    trajectory_share: 0.5
    length: 40
    hold: 4
  report:
    held_out_T:
      C: {rmse: 0.001932, max: 0.027503, rmse_pct: 0.193205, max_pct: 2.750328}
      T: {rmse: 0.387078, max: 5.54467, rmse_pct: 0.483848, max_pct: 6.930838}
      n: 1000
    grid: T
    seconds: 19.45
    samples: 4000
    modes:
      C: [2, 2]
      T: [2, 2]
    binaries_per_step: 8
