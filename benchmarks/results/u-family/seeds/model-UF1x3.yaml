# member 3 of the MMPS model family UF1x (vx in [37, 50)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF1x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 1`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3289691953619677e-05, 2.4874209139877487e-05, 0.0]
      b: [-0.024894361579502627]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.018010915418475916, 0.9576050087121304, -1.692756645612365, 4.200782764939985e-06, 8.90052971484883e-06, -0.05593684313620745]
      - [0.0, 0.755647490096261, -1.3809551302863377, 0.0, 0.0, 0.0]
      b: [-0.9635994813351636, -6.894278024234539e-05]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.01809764915571157, -0.20240500623978946, 0.3136629321329024, 4.474308551282121e-06, 9.175585598181147e-06, 0.06419742449691129]
      b: [0.0, -0.9682856785937746]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, -0.08864284812793315, 0.8615103228086478, 0.0, 0.0, 2.0144227375160018]
      - [-0.0012021247969884014, 0.013783517509917163, 0.9115211830963342, -5.1053351505017695e-06, -1.7198906069566215e-06, -0.09072850312678449]
      - [0.0021066398653793654, -0.058176054604879214, 1.1471296598603464, -5.555404527630854e-06, -7.676162516845549e-07, -0.1393750838250577]
      - [-0.00014557558157065814, -0.025639768870962205, 0.814436482826847, -5.42096255354939e-07, -1.4086718101983664e-06, 2.0373690163627964]
      b: [-0.00032884606106680964, -0.020205367160086214, -0.2916652548355863, 0.0816637835712274]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.0011974655021165712, -0.10232857526448218, -0.050445872101757674, -5.101797579719976e-06, -1.7093323850010532e-06, 2.104953434776951]
      - [-0.00014137192047780604, -0.06278817885176546, 0.047195660743410424, -5.472628463534872e-07, -1.4042917359421505e-06, -0.02308727944856038]
      - [0.0022994538853725772, -0.04973599189551769, -0.024718961212068284, -6.183578000140231e-06, -2.8263659067395687e-07, 2.1955206616863108]
      b: [0.0, -0.02037432055315142, 0.08148027367671067, -0.2994502121018332]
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
      vx: {rmse: 0.040629, max: 0.121117, rmse_pct: 0.090287, max_pct: 0.269148}
      vy: {rmse: 0.086191, max: 0.407629, rmse_pct: 0.430955, max_pct: 2.038143}
      r: {rmse: 0.026024, max: 0.119628, rmse_pct: 2.168644, max_pct: 9.969027}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.017792, max: 0.028602, rmse_pct: 0.039538, max_pct: 0.063559}
      vy: {rmse: 0.01925, max: 0.046413, rmse_pct: 0.096248, max_pct: 0.232067}
      r: {rmse: 0.005413, max: 0.01371, rmse_pct: 0.451073, max_pct: 1.142496}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.013226, max: 0.024692, rmse_pct: 0.029391, max_pct: 0.054871}
        vy: {rmse: 0.010617, max: 0.014091, rmse_pct: 0.053083, max_pct: 0.070455}
        r: {rmse: 0.001386, max: 0.002009, rmse_pct: 0.115479, max_pct: 0.167421}
        n: 15
      '4':
        vx: {rmse: 0.018614, max: 0.028602, rmse_pct: 0.041364, max_pct: 0.063559}
        vy: {rmse: 0.020616, max: 0.046413, rmse_pct: 0.10308, max_pct: 0.232067}
        r: {rmse: 0.005923, max: 0.01371, rmse_pct: 0.493595, max_pct: 1.142496}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.003677, loss_after: 0.001811, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.003451
          rmse_pct_j1: {vx: 0.054128, vy: 0.148659, r: 0.805296}
          rmse_pct_jH: {vx: 0.510173, vy: 2.161698, r: 3.588842}
          n: 8000
        tuned:
          loss: 0.001835
          rmse_pct_j1: {vx: 0.047759, vy: 0.159999, r: 0.811663}
          rmse_pct_jH: {vx: 0.458142, vy: 1.216512, r: 2.401327}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001391
          rmse_pct_j1: {vx: 0.045122, vy: 0.108289, r: 0.519666}
          rmse_pct_jH: {vx: 0.385607, vy: 1.818334, r: 1.874244}
          n: 77
        tuned:
          loss: 0.00067
          rmse_pct_j1: {vx: 0.039427, vy: 0.101701, r: 0.474914}
          rmse_pct_jH: {vx: 0.37191, vy: 1.070253, r: 1.249687}
          n: 77
    grid: C
    seconds: 275.97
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
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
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
