# member 1 of the MMPS model family F (vx in [5, 28)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=28,40 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9931541587866822, 0.0, 0.0, 2.4794157955616726e-05, 2.1087294656994757e-05, 0.0]
      b: [0.12336982510495785]
    minus:
      A:
      - [0.006179453815828592, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.1250514538981611]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9079985147048422, -0.35226419645970297, 0.0, 0.0, 0.213755262044898]
      b: [-2.5443553513486367e-06]
    minus:
      A:
      - [0.0, -0.01662153148790949, -0.0924211693599173, 0.0, 0.0, 0.08667046048759781]
      b: [2.544355351397689e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.002309160245327793, 0.03119402933482289, 0.8350266418150607, -7.435439564120552e-06, 5.457014475563691e-07, -0.1980079014075817]
      - [-0.0029356009089155613, -0.012168806738540285, 0.6235615477651952, 5.578099977047204e-07, 0.0, 1.9280821494148856]
      b: [-0.2156906364920543, 0.03228805324883631]
    minus:
      A:
      - [-0.002932288321146679, 0.0020011420653087814, 0.014818963042537511, 5.487033569055623e-07, 0.0, -0.08537350718988017]
      - [0.002297903055108668, -0.04134280514833978, -0.1966031074898854, -7.426501915305664e-06, 5.990431604814926e-07, 2.040727870753862]
      b: [0.032219905573426876, -0.21571159781468333]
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
      vx: {rmse: 0.102965, max: 0.280131, rmse_pct: 0.22881, max_pct: 0.622513}
      vy: {rmse: 0.141431, max: 0.787199, rmse_pct: 0.707156, max_pct: 3.935997}
      r: {rmse: 0.067353, max: 0.235584, rmse_pct: 5.612714, max_pct: 19.631959}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.030576, max: 0.06189, rmse_pct: 0.067947, max_pct: 0.137533}
      vy: {rmse: 0.036644, max: 0.097711, rmse_pct: 0.183222, max_pct: 0.488554}
      r: {rmse: 0.008559, max: 0.025133, rmse_pct: 0.713255, max_pct: 2.094415}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.018298, max: 0.024162, rmse_pct: 0.040662, max_pct: 0.053694}
        vy: {rmse: 0.042931, max: 0.097711, rmse_pct: 0.214656, max_pct: 0.488554}
        r: {rmse: 0.010503, max: 0.025133, rmse_pct: 0.875231, max_pct: 2.094415}
        n: 71
      '5':
        vx: {rmse: 0.039179, max: 0.06189, rmse_pct: 0.087064, max_pct: 0.137533}
        vy: {rmse: 0.029026, max: 0.054232, rmse_pct: 0.145131, max_pct: 0.271161}
        r: {rmse: 0.006017, max: 0.015262, rmse_pct: 0.501434, max_pct: 1.271796}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.00673, loss_after: 0.002631, iterations: 175}
      held_out:
        one_step_fit:
          loss: 0.006403
          rmse_pct_j1: {vx: 0.072819, vy: 0.340865, r: 2.05097}
          rmse_pct_jH: {vx: 0.708559, vy: 1.570181, r: 4.201527}
          n: 8000
        tuned:
          loss: 0.002572
          rmse_pct_j1: {vx: 0.065601, vy: 0.335515, r: 1.463572}
          rmse_pct_jH: {vx: 0.649362, vy: 1.280008, r: 2.532431}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001499
          rmse_pct_j1: {vx: 0.043471, vy: 0.189151, r: 0.784033}
          rmse_pct_jH: {vx: 0.394372, vy: 1.408487, r: 1.740341}
          n: 124
        tuned:
          loss: 0.001874
          rmse_pct_j1: {vx: 0.062335, vy: 0.14408, r: 0.604013}
          rmse_pct_jH: {vx: 0.63169, vy: 1.154366, r: 2.730447}
          n: 124
    grid: C
    seconds: 43.16
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
  family:
    name: F
    select: vx
    bands: [28.0, 40.0]
    member: 1
    band: [5.0, 28.0]
    window: [5.0, 30.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.028389, max: 0.084946, rmse_pct: 0.063087, max_pct: 0.188768}
        vy: {rmse: 0.041033, max: 0.128482, rmse_pct: 0.205166, max_pct: 0.64241}
        r: {rmse: 0.009618, max: 0.026515, rmse_pct: 0.801515, max_pct: 2.209584}
        n: 355
      rows_per_member: [142, 161, 52]
      multistep:
        horizon: 10
        loss: 0.002055
        rmse_pct_j1: {vx: 0.055712, vy: 0.202207, r: 0.796679}
        rmse_pct_jH: {vx: 0.555269, vy: 1.7135, r: 2.273297}
        n: 310
