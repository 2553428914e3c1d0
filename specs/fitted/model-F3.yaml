# member 3 of the MMPS model family F (vx in [37, 50)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.547629894456642e-05, 2.4706341963805194e-05, 0.0]
      b: [-0.026365785953105403]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.004251081366380019]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.898108856979879, -1.2883048383530458, 0.0, 0.0, 0.2215846415472706]
      b: [-1.7239722784873893e-06]
    minus:
      A:
      - [0.0, -0.012957410384575178, -0.1823940497781389, 0.0, 0.0, -0.07921310973341854]
      b: [1.7239722785063954e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0005011646297775484, 0.00870032959182177, 0.7308456903733336, -1.269121427564501e-07, 3.588493660384057e-07, 2.053102935148314]
      - [-0.0005567294734766893, 0.028364966561539497, 0.809485720583841, -5.171262490110929e-06, 8.266559888133522e-07, -0.343248224978407]
      b: [0.0028156470759469307, -0.1339033502498692]
    minus:
      A:
      - [-0.000500198168180309, 0.00022927438910256182, 0.03850122352862898, -1.275885757892146e-07, 3.579807020981051e-07, -0.20452932858228812]
      - [-0.0005573236485300439, -0.01943535856216047, -0.04009346627905539, -5.173755996034182e-06, 8.312672997833931e-07, 2.191753150112618]
      b: [0.0027770008373061337, -0.13387931108258247]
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
      vx: {rmse: 0.040276, max: 0.126783, rmse_pct: 0.089503, max_pct: 0.28174}
      vy: {rmse: 0.159142, max: 0.543058, rmse_pct: 0.795708, max_pct: 2.715289}
      r: {rmse: 0.056296, max: 0.197491, rmse_pct: 4.691369, max_pct: 16.457551}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017045, max: 0.026256, rmse_pct: 0.037877, max_pct: 0.058346}
      vy: {rmse: 0.041792, max: 0.079251, rmse_pct: 0.20896, max_pct: 0.396255}
      r: {rmse: 0.012069, max: 0.02936, rmse_pct: 1.005751, max_pct: 2.446692}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.019613, max: 0.022173, rmse_pct: 0.043584, max_pct: 0.049273}
        vy: {rmse: 0.032282, max: 0.066959, rmse_pct: 0.16141, max_pct: 0.334797}
        r: {rmse: 0.006948, max: 0.013575, rmse_pct: 0.57904, max_pct: 1.13125}
        n: 15
      '4':
        vx: {rmse: 0.016451, max: 0.026256, rmse_pct: 0.036558, max_pct: 0.058346}
        vy: {rmse: 0.043536, max: 0.079251, rmse_pct: 0.217681, max_pct: 0.396255}
        r: {rmse: 0.012893, max: 0.02936, rmse_pct: 1.074432, max_pct: 2.446692}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.009484, loss_after: 0.00588, iterations: 81}
      held_out:
        one_step_fit:
          loss: 0.009235
          rmse_pct_j1: {vx: 0.050995, vy: 0.43715, r: 2.200326}
          rmse_pct_jH: {vx: 0.487262, vy: 3.462166, r: 4.283778}
          n: 8000
        tuned:
          loss: 0.005514
          rmse_pct_j1: {vx: 0.047059, vy: 0.33088, r: 1.770386}
          rmse_pct_jH: {vx: 0.453506, vy: 2.677908, r: 3.914465}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.005545
          rmse_pct_j1: {vx: 0.0446, vy: 0.278413, r: 1.573844}
          rmse_pct_jH: {vx: 0.399174, vy: 2.978058, r: 2.677538}
          n: 77
        tuned:
          loss: 0.002952
          rmse_pct_j1: {vx: 0.038171, vy: 0.216603, r: 1.021604}
          rmse_pct_jH: {vx: 0.365689, vy: 2.052998, r: 2.431466}
          n: 77
    grid: C
    seconds: 23.28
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
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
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
