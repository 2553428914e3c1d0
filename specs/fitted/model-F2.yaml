# member 2 of the MMPS model family F (vx in [28, 40)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=28,40 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9942589990110267, 0.0, 0.0, 2.3536956180931626e-05, 2.400764533272902e-05, 0.0]
      b: [0.1816665696397226]
    minus:
      A:
      - [0.00787955390554583, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.2921114323024466]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.8904260090384496, -1.0503724471829095, 0.0, 0.0, 0.23292786130519344]
      b: [1.6289200974169672e-05]
    minus:
      A:
      - [0.0, -0.012981095389484503, -0.07759973852730617, 0.0, 0.0, -0.04577950838978874]
      b: [-1.628920097412973e-05]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0016252122955185489, 0.0830831426469546, 0.8299826443730025, 1.136836409680937e-07, -1.0205957129617298e-06, -2.383238738310163]
      - [0.001324757716220339, 0.05694637716478607, 0.7704351785272217, 7.133600247037581e-06, -3.268798202548086e-07, 0.06078379041571334]
      b: [0.07694643852833051, 0.12826127308312152]
    minus:
      A:
      - [-0.0016238529943656953, 0.01922688471466228, 0.015419586151859652, 1.0837222937505075e-07, -1.0228687363023874e-06, 0.22437185548900096]
      - [0.0013274501661313933, 0.0453499927746608, 0.07490905044927042, 7.133116876917918e-06, -3.2646690118984265e-07, -2.219609173265911]
      b: [0.07688751368944863, 0.1281665531523589]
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
      vx: {rmse: 0.113701, max: 0.255194, rmse_pct: 0.25267, max_pct: 0.567099}
      vy: {rmse: 0.12207, max: 0.442289, rmse_pct: 0.610349, max_pct: 2.211447}
      r: {rmse: 0.071511, max: 0.234655, rmse_pct: 5.959268, max_pct: 19.554554}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.030225, max: 0.084946, rmse_pct: 0.067166, max_pct: 0.188768}
      vy: {rmse: 0.039657, max: 0.128482, rmse_pct: 0.198287, max_pct: 0.64241}
      r: {rmse: 0.010333, max: 0.026515, rmse_pct: 0.861067, max_pct: 2.209584}
      n: 161
    maneuvers:
      '1':
        vx: {rmse: 0.043206, max: 0.084946, rmse_pct: 0.096013, max_pct: 0.188768}
        vy: {rmse: 0.030896, max: 0.062753, rmse_pct: 0.154481, max_pct: 0.313766}
        r: {rmse: 0.006546, max: 0.012906, rmse_pct: 0.545501, max_pct: 1.075478}
        n: 71
      '2':
        vx: {rmse: 0.008798, max: 0.014476, rmse_pct: 0.019552, max_pct: 0.032168}
        vy: {rmse: 0.050469, max: 0.128482, rmse_pct: 0.252343, max_pct: 0.64241}
        r: {rmse: 0.011263, max: 0.024117, rmse_pct: 0.938623, max_pct: 2.009757}
        n: 71
      '4':
        vx: {rmse: 0.021816, max: 0.035597, rmse_pct: 0.048479, max_pct: 0.079105}
        vy: {rmse: 0.015541, max: 0.022652, rmse_pct: 0.077707, max_pct: 0.113262}
        r: {rmse: 0.016447, max: 0.026515, rmse_pct: 1.370588, max_pct: 2.209584}
        n: 19
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.009228, loss_after: 0.004949, iterations: 116}
      held_out:
        one_step_fit:
          loss: 0.00879
          rmse_pct_j1: {vx: 0.055328, vy: 0.37431, r: 2.362389}
          rmse_pct_jH: {vx: 0.522457, vy: 2.607791, r: 4.245034}
          n: 8000
        tuned:
          loss: 0.004597
          rmse_pct_j1: {vx: 0.063616, vy: 0.336512, r: 1.713923}
          rmse_pct_jH: {vx: 0.628754, vy: 2.177966, r: 3.761603}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.002406
          rmse_pct_j1: {vx: 0.062962, vy: 0.195522, r: 0.984375}
          rmse_pct_jH: {vx: 0.646497, vy: 1.657461, r: 2.081679}
          n: 134
        tuned:
          loss: 0.002056
          rmse_pct_j1: {vx: 0.057909, vy: 0.216055, r: 0.926666}
          rmse_pct_jH: {vx: 0.57233, vy: 1.713021, r: 1.986151}
          n: 134
    grid: C
    seconds: 28.53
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
    member: 2
    band: [28.0, 40.0]
    window: [26.0, 42.0]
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
