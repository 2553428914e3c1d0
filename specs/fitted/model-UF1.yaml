# member 1 of the MMPS model family UF (vx in [5, 27)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-C.csv --seed 0`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9854487572792316, 0.0, 0.0, 3.9695083378742053e-05, 1.2653676164913425e-05, 0.0]
      b: [0.3298095887253136]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.01927631280775975, 0.9417309541780196, -0.8818197965137923, -1.4736272929033419e-05, 0.0, 0.0]
      - [0.0, 0.6947965291490205, -0.6308742247344102, 0.0, 0.0, 1.7188204432916925]
      b: [-0.6913316824169973, 0.006613955154231836]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.01924213534884766, -0.24679886389703362, 0.21393008885451256, -1.0114555044216892e-05, 0.0, 1.7409804811051375]
      b: [0.0, -0.6696637271132989]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0024745178097450734, -0.06295519572379508, 0.819748783327199, 7.777637925342879e-06, 8.21361191023806e-07, 1.9373137567239853]
      - [0.0014559321183505738, 0.012083726214480891, 0.8063581874212451, -7.3246272807193165e-06, 7.242904630933093e-07, 0.4177694114364847]
      - [0.002757021730729455, -0.14312679819882254, 1.0250112672965421, -4.090886333036868e-06, 0.0, 1.8350808965339342]
      - [0.0003609348247801652, 0.020725566297883934, 0.9694925445985223, -5.392454126996968e-06, -1.049312282091152e-06, -0.09991807570592415]
      b: [0.032321705504091365, -0.08933569371051074, -0.04571867978102607, -0.06794637864714292]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0023384536942479563, -0.16511940374665035, 0.05390919787547255, -8.576195164911363e-06, -1.9274971872235297e-06, 1.9455849728385899]
      - [0.0035801866319451745, -0.15721330732981192, 0.17490846298363183, -4.1156226931843e-06, -5.694740218370978e-07, 1.528594796789315]
      - [0.002571993974724511, -0.09909366612816384, 0.19800800717923828, 8.019466519049602e-06, 7.889746732021973e-07, -0.06550137255585071]
      b: [0.0, -0.09705891339904639, -0.10950899197249436, 0.03112187423786251]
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
      vx: {rmse: 0.126406, max: 0.387981, rmse_pct: 0.280902, max_pct: 0.86218}
      vy: {rmse: 0.165337, max: 0.813731, rmse_pct: 0.826686, max_pct: 4.068655}
      r: {rmse: 0.050042, max: 0.173179, rmse_pct: 4.170198, max_pct: 14.431553}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.026326, max: 0.061555, rmse_pct: 0.058502, max_pct: 0.13679}
      vy: {rmse: 0.009021, max: 0.029637, rmse_pct: 0.045105, max_pct: 0.148184}
      r: {rmse: 0.002947, max: 0.008826, rmse_pct: 0.245598, max_pct: 0.735523}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.013325, max: 0.020958, rmse_pct: 0.02961, max_pct: 0.046573}
        vy: {rmse: 0.010036, max: 0.02336, rmse_pct: 0.050179, max_pct: 0.116799}
        r: {rmse: 0.002559, max: 0.004523, rmse_pct: 0.213271, max_pct: 0.376875}
        n: 71
      '5':
        vx: {rmse: 0.034764, max: 0.061555, rmse_pct: 0.077254, max_pct: 0.13679}
        vy: {rmse: 0.007877, max: 0.029637, rmse_pct: 0.039383, max_pct: 0.148184}
        r: {rmse: 0.00329, max: 0.008826, rmse_pct: 0.27414, max_pct: 0.735523}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.00195, loss_after: 0.000673, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.001971
          rmse_pct_j1: {vx: 0.072753, vy: 0.228996, r: 0.836672}
          rmse_pct_jH: {vx: 0.707896, vy: 0.944211, r: 2.614888}
          n: 8000
        tuned:
          loss: 0.000672
          rmse_pct_j1: {vx: 0.06453, vy: 0.103335, r: 0.594714}
          rmse_pct_jH: {vx: 0.609406, vy: 0.570662, r: 1.364861}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.005227
          rmse_pct_j1: {vx: 0.043328, vy: 0.097104, r: 0.840071}
          rmse_pct_jH: {vx: 0.393302, vy: 1.527008, r: 4.757116}
          n: 124
        tuned:
          loss: 0.000266
          rmse_pct_j1: {vx: 0.050899, vy: 0.041302, r: 0.240136}
          rmse_pct_jH: {vx: 0.530472, vy: 0.481013, r: 0.931171}
          n: 124
    grid: C
    seconds: 232.92
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UF
    select: vx
    bands: [27.0, 37.0]
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.020581, max: 0.061555, rmse_pct: 0.045736, max_pct: 0.13679}
        vy: {rmse: 0.012233, max: 0.045555, rmse_pct: 0.061167, max_pct: 0.227773}
        r: {rmse: 0.004329, max: 0.019283, rmse_pct: 0.360747, max_pct: 1.606945}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.000675
        rmse_pct_j1: {vx: 0.041795, vy: 0.063172, r: 0.37912}
        rmse_pct_jH: {vx: 0.41705, vy: 0.567168, r: 1.61856}
        n: 310
      held_out:
        horizon: 10
        loss: 0.00098
        rmse_pct_j1: {vx: 0.05448, vy: 0.125351, r: 0.58468}
        rmse_pct_jH: {vx: 0.518063, vy: 0.881174, r: 1.736812}
        n: 8000
