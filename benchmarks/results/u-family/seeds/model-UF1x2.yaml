# member 2 of the MMPS model family UF1x (vx in [27, 37)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF1x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 1`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.4213449514806674e-05, 2.2690215853820577e-05, 0.0]
      b: [-0.015281034480887322]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.7315154290999997, -1.2665788090335974, 0.0, 0.0, 0.018676287844088]
      - [0.022596410389541206, 0.9136246592350551, -1.4279302439702488, 0.0, 4.064025041493283e-06, 0.03885110982454334]
      b: [-4.634989935482528e-05, -0.9905278480315713]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.022662028715509572, -0.18221624149278684, 0.1648028059857903, 0.0, 4.147577836375359e-06, -0.020654440066564764]
      b: [0.0, -0.9939208224131174]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.13768789447385443, 0.9113074873236082, 0.0, 0.0, -2.2347502490273485]
      - [0.01148725294491671, 0.10592697658369042, 0.6341037821714075, 7.4818081386875855e-06, 2.3624498245143107e-06, -0.3138983758061432]
      - [0.00046159902477678813, 0.08997685466938288, 0.8301792382765234, 5.3549430764727996e-06, 7.511366891488545e-07, -0.08997800475403653]
      - [0.0015689930160794274, 0.030911583013468465, 0.920716208489071, 6.065579888337682e-06, 2.6033595063624117e-06, -0.108617127646677]
      b: [1.610255738651924e-05, -0.38475176358571905, 0.1363229170972699, 0.03160824341513555]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.001582346043026903, 0.10664556978834762, -0.008974008115362244, 6.049128072536332e-06, 2.6139072916122786e-06, -2.125925936734817]
      - [0.0018520561026283476, 0.08855120711866572, -0.19277575072342293, 4.172415199082311e-07, -5.617306931692863e-07, -0.018279590547789663]
      - [0.0004619678486770504, 0.047752417973791296, 0.08126794191028906, 5.354341621456377e-06, 7.510836095846929e-07, -2.1448318063023533]
      b: [0.0, 0.03136305818851987, -0.19013261074141616, 0.13631098028030997]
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
      vx: {rmse: 0.049706, max: 0.124056, rmse_pct: 0.110458, max_pct: 0.27568}
      vy: {rmse: 0.132194, max: 0.414494, rmse_pct: 0.660968, max_pct: 2.072469}
      r: {rmse: 0.035747, max: 0.196666, rmse_pct: 2.978884, max_pct: 16.388812}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.015208, max: 0.028734, rmse_pct: 0.033795, max_pct: 0.063852}
      vy: {rmse: 0.011704, max: 0.038428, rmse_pct: 0.058519, max_pct: 0.192138}
      r: {rmse: 0.005805, max: 0.019684, rmse_pct: 0.483737, max_pct: 1.640314}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.007485, max: 0.00869, rmse_pct: 0.016634, max_pct: 0.019311}
        vy: {rmse: 0.008709, max: 0.015997, rmse_pct: 0.043545, max_pct: 0.079986}
        r: {rmse: 0.001287, max: 0.003926, rmse_pct: 0.107268, max_pct: 0.327148}
        n: 56
      '2':
        vx: {rmse: 0.019223, max: 0.028734, rmse_pct: 0.042717, max_pct: 0.063852}
        vy: {rmse: 0.013609, max: 0.038428, rmse_pct: 0.068044, max_pct: 0.192138}
        r: {rmse: 0.007679, max: 0.019684, rmse_pct: 0.639915, max_pct: 1.640314}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002955, loss_after: 0.001213, iterations: 259}
      held_out:
        one_step_fit:
          loss: 0.00278
          rmse_pct_j1: {vx: 0.048951, vy: 0.153952, r: 0.745166}
          rmse_pct_jH: {vx: 0.477335, vy: 1.45389, r: 3.461529}
          n: 8000
        tuned:
          loss: 0.001174
          rmse_pct_j1: {vx: 0.042618, vy: 0.151366, r: 0.608591}
          rmse_pct_jH: {vx: 0.412699, vy: 0.845361, r: 2.066368}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.002183
          rmse_pct_j1: {vx: 0.049611, vy: 0.083855, r: 0.493823}
          rmse_pct_jH: {vx: 0.50231, vy: 1.451253, r: 3.330869}
          n: 109
        tuned:
          loss: 0.001277
          rmse_pct_j1: {vx: 0.032915, vy: 0.063166, r: 0.522154}
          rmse_pct_jH: {vx: 0.313574, vy: 0.719444, r: 2.248569}
          n: 109
    grid: C
    seconds: 136.0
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
    member: 2
    band: [27.0, 37.0]
    window: [25.0, 39.0]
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
