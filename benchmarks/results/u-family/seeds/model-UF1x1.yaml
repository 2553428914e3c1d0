# member 1 of the MMPS model family UF1x (vx in [5, 27)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF1x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 1`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9865328761665751, 0.0, 0.0, 4.2308547506024556e-05, 0.0, 0.0]
      b: [0.3669386577127107]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.019841140846658292, 0.9443026823774239, -0.8818898364305943, 1.7502156597658407e-05, -1.1714374000306136e-05, 0.0]
      - [0.0033813498446084076, 1.227874876371546, -1.1635518494571229, 0.0, 0.0, -1.4585933312664225]
      b: [0.7568177268874794, -0.07631850059653411]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.01775080276872575, 0.2885036700923948, -0.2535456762087937, 1.660736142866292e-05, -1.0207156397388788e-05, -1.4590502321286087]
      b: [0.0, 0.710846412718493]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.00021077197458789338, 0.14088180691067856, 0.737976257191671, -6.829970517198668e-07, 2.1598636184186797e-06, -0.9388365079487483]
      - [-0.00301092180688644, 0.07575695103105931, 0.5636334108111232, 1.1444773770450398e-05, -6.169162226385614e-07, 1.1517623226095206]
      - [-0.002086480149234114, -0.006819468176477356, 0.735709722947792, 3.3813521371765562e-06, 0.0, 1.0755367695154052]
      - [0.00426676147200803, 0.10661365704742595, 0.37649904324589967, 6.504234360439744e-07, -2.66776505158574e-06, 0.44536903557652713]
      b: [-0.053585635733884376, 0.1523427462293808, 0.06312366944500482, -0.11646156800654106]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.0015429298921649302, -0.028266920719630544, -0.1978044576562168, -1.7198595906946464e-06, -1.2029520105132365e-06, 1.1642724534594973]
      - [-0.0033827288494301003, 0.037912394770963094, -0.049259912043823205, 1.2504889181749678e-05, -7.060669144899248e-07, -0.9211095439822905]
      - [-0.000675441757712615, 0.11870077830983713, -0.1951293046146259, 3.95124133883365e-06, 2.9497184969598362e-06, -0.8474299798870919]
      b: [0.0, -0.01755193129830633, 0.16008332795515753, 0.028694185131466966]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 1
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
      vx: {rmse: 0.168687, max: 0.455205, rmse_pct: 0.374859, max_pct: 1.011568}
      vy: {rmse: 0.175014, max: 0.843215, rmse_pct: 0.875069, max_pct: 4.216074}
      r: {rmse: 0.041056, max: 0.257603, rmse_pct: 3.421313, max_pct: 21.466906}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.027043, max: 0.060068, rmse_pct: 0.060095, max_pct: 0.133485}
      vy: {rmse: 0.013216, max: 0.046648, rmse_pct: 0.066079, max_pct: 0.233242}
      r: {rmse: 0.005581, max: 0.012138, rmse_pct: 0.465078, max_pct: 1.011506}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.015091, max: 0.021489, rmse_pct: 0.033537, max_pct: 0.047753}
        vy: {rmse: 0.013231, max: 0.046648, rmse_pct: 0.066154, max_pct: 0.233242}
        r: {rmse: 0.00585, max: 0.012138, rmse_pct: 0.487487, max_pct: 1.011506}
        n: 71
      '5':
        vx: {rmse: 0.035141, max: 0.060068, rmse_pct: 0.078091, max_pct: 0.133485}
        vy: {rmse: 0.013201, max: 0.032465, rmse_pct: 0.066004, max_pct: 0.162324}
        r: {rmse: 0.005298, max: 0.009865, rmse_pct: 0.441534, max_pct: 0.822065}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002037, loss_after: 0.000923, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002015
          rmse_pct_j1: {vx: 0.072712, vy: 0.23486, r: 0.823422}
          rmse_pct_jH: {vx: 0.710699, vy: 0.949522, r: 2.580091}
          n: 8000
        tuned:
          loss: 0.000926
          rmse_pct_j1: {vx: 0.064583, vy: 0.097158, r: 0.665014}
          rmse_pct_jH: {vx: 0.604845, vy: 0.607636, r: 1.634534}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.005543
          rmse_pct_j1: {vx: 0.043851, vy: 0.098562, r: 0.871572}
          rmse_pct_jH: {vx: 0.397251, vy: 1.470134, r: 4.902107}
          n: 124
        tuned:
          loss: 0.001058
          rmse_pct_j1: {vx: 0.053413, vy: 0.068804, r: 0.441473}
          rmse_pct_jH: {vx: 0.548796, vy: 0.639961, r: 2.109738}
          n: 124
    grid: C
    seconds: 214.82
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UF1x
    select: vx
    bands: [27.0, 37.0]
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.021259, max: 0.060068, rmse_pct: 0.047243, max_pct: 0.133485}
        vy: {rmse: 0.014444, max: 0.046648, rmse_pct: 0.072221, max_pct: 0.233242}
        r: {rmse: 0.005622, max: 0.019684, rmse_pct: 0.468533, max_pct: 1.640314}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001038
        rmse_pct_j1: {vx: 0.043683, vy: 0.076587, r: 0.479423}
        rmse_pct_jH: {vx: 0.435202, vy: 0.793932, r: 1.986476}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001315
        rmse_pct_j1: {vx: 0.055066, vy: 0.136051, r: 0.715175}
        rmse_pct_jH: {vx: 0.521533, vy: 0.959786, r: 1.99219}
        n: 8000
