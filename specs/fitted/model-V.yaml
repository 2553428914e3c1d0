# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name V --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.5325218879104107e-05, 2.4115893552571238e-05, 0.0]
      b: [-0.02810667376102098]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 1.4576169738424946e-06, 0.0]
      b: [-0.005873645874937203]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9291007947523287, -0.544978032753695, 0.0, 0.0, 0.2972527856605832]
      b: [1.6411622663404738e-06]
    minus:
      A:
      - [0.0, -0.008790863805032781, -0.055855903045926726, 0.0, 0.0, 0.0]
      b: [-1.6411622663482559e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0007600482903045412, 0.00586454971339952, 0.6685290721266088, -3.883684796518841e-07, 5.307632681214797e-07, 1.9863990849931326]
      - [0.000752330566276288, 0.026401488812135103, 0.8002963979994622, -6.11733411719454e-06, 1.4270658018556595e-06, -0.3324895997783087]
      b: [-0.0012385357777826608, -0.1939469152949387]
    minus:
      A:
      - [-0.0007592742553982814, -0.0008813068718932217, 0.022455821204220173, -3.881051743848628e-07, 5.302422731124768e-07, -0.1949012337557633]
      - [0.0007510144178928405, -0.021410975217573652, -0.10915490003109249, -6.1033541701594e-06, 1.4309353879834659e-06, 2.123774005050295]
      b: [-0.001262208927260529, -0.1939041105648643]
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
      vx: {rmse: 0.042754, max: 0.139103, rmse_pct: 0.095008, max_pct: 0.309117}
      vy: {rmse: 0.171249, max: 0.707, rmse_pct: 0.856243, max_pct: 3.535}
      r: {rmse: 0.060935, max: 0.217755, rmse_pct: 5.077958, max_pct: 18.146213}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.021752, max: 0.038263, rmse_pct: 0.048339, max_pct: 0.085028}
      vy: {rmse: 0.064076, max: 0.171391, rmse_pct: 0.32038, max_pct: 0.856957}
      r: {rmse: 0.012519, max: 0.030312, rmse_pct: 1.043269, max_pct: 2.525973}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.019534, max: 0.021188, rmse_pct: 0.043409, max_pct: 0.047085}
        vy: {rmse: 0.029454, max: 0.057924, rmse_pct: 0.14727, max_pct: 0.289618}
        r: {rmse: 0.00522, max: 0.009609, rmse_pct: 0.435035, max_pct: 0.800757}
        n: 71
      '2':
        vx: {rmse: 0.030325, max: 0.038263, rmse_pct: 0.067388, max_pct: 0.085028}
        vy: {rmse: 0.075222, max: 0.171391, rmse_pct: 0.376111, max_pct: 0.856957}
        r: {rmse: 0.009726, max: 0.027223, rmse_pct: 0.810483, max_pct: 2.268609}
        n: 71
      '3':
        vx: {rmse: 0.021062, max: 0.035845, rmse_pct: 0.046805, max_pct: 0.079656}
        vy: {rmse: 0.0599, max: 0.091877, rmse_pct: 0.299501, max_pct: 0.459383}
        r: {rmse: 0.016423, max: 0.030312, rmse_pct: 1.368624, max_pct: 2.525973}
        n: 71
      '4':
        vx: {rmse: 0.016636, max: 0.026492, rmse_pct: 0.036968, max_pct: 0.05887}
        vy: {rmse: 0.083704, max: 0.170129, rmse_pct: 0.418518, max_pct: 0.850643}
        r: {rmse: 0.010358, max: 0.017135, rmse_pct: 0.86317, max_pct: 1.427887}
        n: 71
      '5':
        vx: {rmse: 0.018555, max: 0.032341, rmse_pct: 0.041233, max_pct: 0.07187}
        vy: {rmse: 0.058382, max: 0.083925, rmse_pct: 0.291912, max_pct: 0.419625}
        r: {rmse: 0.016876, max: 0.023662, rmse_pct: 1.406312, max_pct: 1.97187}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.010431, loss_after: 0.00667, iterations: 113}
      held_out:
        one_step_fit:
          loss: 0.010294
          rmse_pct_j1: {vx: 0.063958, vy: 0.473144, r: 2.112486}
          rmse_pct_jH: {vx: 0.62041, vy: 3.324653, r: 5.363126}
          n: 8000
        tuned:
          loss: 0.006473
          rmse_pct_j1: {vx: 0.059149, vy: 0.442599, r: 1.697764}
          rmse_pct_jH: {vx: 0.575347, vy: 3.390078, r: 3.925964}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.004736
          rmse_pct_j1: {vx: 0.057295, vy: 0.384575, r: 1.003439}
          rmse_pct_jH: {vx: 0.559461, vy: 2.600735, r: 4.18389}
          n: 310
        tuned:
          loss: 0.003669
          rmse_pct_j1: {vx: 0.047689, vy: 0.336923, r: 1.068489}
          rmse_pct_jH: {vx: 0.458759, vy: 2.675327, r: 2.774803}
          n: 310
    grid: C
    seconds: 33.09
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
