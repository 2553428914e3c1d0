# member 3 of the MMPS model family UF2x (vx in [37, 50)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF2x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 2`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3155864629615383e-05, 2.4952425663876506e-05, 0.0]
      b: [-0.026610853334507648]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.016830144140964547, 0.9523606388303267, -1.6717781254043285, -2.3799082502677348e-06, -5.542204869249689e-06, -0.04939697719594372]
      - [0.0, 1.1550975628312106, -1.956232237398219, 0.0, 0.0, -0.09662203768756294]
      b: [0.8995042438775097, -0.0003086283888017302]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.01682508866428426, 0.20275609088976426, -0.2835230401400203, -2.3961767150354517e-06, -5.514463921059503e-06, -0.04666339381984064]
      b: [0.0, 0.8992466662009729]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0010501074314179495, 0.04614685023928572, 0.815814983545751, 3.021859359571529e-06, 5.03455977088156e-06, 1.393146444016332]
      - [4.2355160733988114e-05, 0.0843207588919868, 0.9077272587858994, -1.380860758651738e-06, 4.5214291731995655e-06, -0.7183036884037968]
      - [0.0010916968862855557, -0.015099209023591366, 0.8619576455949399, 3.4474973384536746e-06, 5.762303436166331e-06, 1.3690348273510895]
      - [0.0025947434050992723, 0.019262810528085754, 1.027821795808655, -3.959671738014626e-06, 4.526667951563085e-06, -0.7546452235031552]
      b: [0.047972743342138045, -0.05438482648430782, -0.02655725180009332, -0.3178405410560428]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0010892869210907775, 0.07011893962519454, -0.002793542016505959, 3.409826118706547e-06, 5.767344410653634e-06, -0.6296324733099152]
      - [0.001048202150580687, 0.00860761905985138, 0.044079902158212336, 3.0236005161845447e-06, 5.0348476729419385e-06, -0.6530063642131294]
      - [4.493740351369705e-05, -0.029367466711715157, -0.047439902125926796, -1.3644279641696038e-06, 4.507238799416179e-06, 1.4586780824001113]
      b: [0.0, -0.027107764903826853, 0.048057841719841614, -0.05441408262449187]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 2
    restarts: 10
    constraint_restarts: 5
    modes:
      vy: [2, 2]
      r: [4, 4]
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
    multistep: 10
    multistep_segments: 4000
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.040675, max: 0.123157, rmse_pct: 0.090388, max_pct: 0.273682}
      vy: {rmse: 0.081172, max: 0.363819, rmse_pct: 0.405862, max_pct: 1.819093}
      r: {rmse: 0.027407, max: 0.27568, rmse_pct: 2.283952, max_pct: 22.973355}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017454, max: 0.027199, rmse_pct: 0.038786, max_pct: 0.060442}
      vy: {rmse: 0.021144, max: 0.046437, rmse_pct: 0.105721, max_pct: 0.232184}
      r: {rmse: 0.005708, max: 0.013836, rmse_pct: 0.475706, max_pct: 1.15296}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.014364, max: 0.02644, rmse_pct: 0.031919, max_pct: 0.058755}
        vy: {rmse: 0.009488, max: 0.01176, rmse_pct: 0.047439, max_pct: 0.0588}
        r: {rmse: 0.001409, max: 0.002051, rmse_pct: 0.117427, max_pct: 0.170905}
        n: 15
      '4':
        vx: {rmse: 0.018039, max: 0.027199, rmse_pct: 0.040086, max_pct: 0.060442}
        vy: {rmse: 0.022859, max: 0.046437, rmse_pct: 0.114293, max_pct: 0.232184}
        r: {rmse: 0.006249, max: 0.013836, rmse_pct: 0.520761, max_pct: 1.15296}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.003914, loss_after: 0.001887, iterations: 189}
      held_out:
        one_step_fit:
          loss: 0.003959
          rmse_pct_j1: {vx: 0.053595, vy: 0.148112, r: 0.894799}
          rmse_pct_jH: {vx: 0.509046, vy: 2.29382, r: 3.773181}
          n: 8000
        tuned:
          loss: 0.001933
          rmse_pct_j1: {vx: 0.046778, vy: 0.159118, r: 0.839742}
          rmse_pct_jH: {vx: 0.444491, vy: 1.27936, r: 2.461972}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.003446
          rmse_pct_j1: {vx: 0.045988, vy: 0.109749, r: 0.572759}
          rmse_pct_jH: {vx: 0.3899, vy: 2.799526, r: 3.445927}
          n: 77
        tuned:
          loss: 0.000768
          rmse_pct_j1: {vx: 0.038949, vy: 0.111066, r: 0.497794}
          rmse_pct_jH: {vx: 0.361014, vy: 1.211648, r: 1.279879}
          n: 77
    grid: C
    seconds: 114.09
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UF2x
    select: vx
    bands: [27.0, 37.0]
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.02186, max: 0.062466, rmse_pct: 0.048578, max_pct: 0.138813}
        vy: {rmse: 0.013961, max: 0.046437, rmse_pct: 0.069804, max_pct: 0.232184}
        r: {rmse: 0.006175, max: 0.019668, rmse_pct: 0.51459, max_pct: 1.639025}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001347
        rmse_pct_j1: {vx: 0.04464, vy: 0.072853, r: 0.52695}
        rmse_pct_jH: {vx: 0.448738, vy: 0.863556, r: 2.320902}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001253
        rmse_pct_j1: {vx: 0.054076, vy: 0.128068, r: 0.705804}
        rmse_pct_jH: {vx: 0.51812, vy: 0.946782, r: 1.971982}
        n: 8000
