# member 1 of the MMPS model family UF2x (vx in [5, 27)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF2x --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 2`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9854879981145375, 0.0, 0.0, 3.976103774884188e-05, 1.3959060847779843e-05, 0.0]
      b: [0.3213723739136581]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 1.2228512102247657, -1.1428096822416356, 0.0, 0.0, -1.6698156112010412]
      - [-0.02115529722016246, 0.9381279247228722, -0.8949708819207703, 1.494388417076468e-05, -5.593227854680796e-06, 0.0]
      b: [0.006168770194628205, 0.7584859738956238]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.019099741971206802, 0.27670494621074015, -0.27248076271494437, 1.6917812786215686e-05, -6.080094033460503e-06, -1.6725478198885468]
      b: [0.0, 0.719354721368356]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0019878381190770226, -0.01357719307525913, 0.6368788113997375, -1.5621873523420212e-06, 3.214427868065112e-06, 1.3238724426226787]
      - [-0.0007929551425038306, 0.09804939496564263, 0.31406831768469623, -1.806943785590107e-06, 0.0, 0.507266612277028]
      - [-0.000643477608794103, 0.12087587195987685, 0.5683733451181845, -7.109284553124417e-06, 1.469946967847567e-06, -0.6724444095248465]
      - [-0.004587853417442011, 0.06410314360756929, 0.43771339301853496, 5.147418787761126e-06, 4.285237165237608e-06, 1.4078132156661347]
      b: [0.06461089830406687, 0.015169156082457459, -0.02647985272525428, 0.184608987356821]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.0014088821058632717, 0.09982287705995824, -0.37240912857861214, -1.3329734790455416e-06, 2.0051971120462306e-06, -0.5829351167519862]
      - [-0.004789114697703242, 0.02537395187293321, -0.1697538675171451, 5.081694574029597e-06, 3.9966687621070414e-06, -0.6700458506020927]
      - [-0.0015062539878346148, -0.03474402931321431, -0.3080618580190235, -7.609655549288749e-06, 3.1461763137035087e-06, 1.4079847914374874]
      b: [0.0, 0.059638701543645686, 0.1899269126068943, -0.014309316952455266]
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
      vx: {rmse: 0.119292, max: 0.34457, rmse_pct: 0.265092, max_pct: 0.765712}
      vy: {rmse: 0.17666, max: 0.880776, rmse_pct: 0.883299, max_pct: 4.403878}
      r: {rmse: 0.041275, max: 0.177139, rmse_pct: 3.439551, max_pct: 14.761563}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.027162, max: 0.062466, rmse_pct: 0.06036, max_pct: 0.138813}
      vy: {rmse: 0.009354, max: 0.027852, rmse_pct: 0.046772, max_pct: 0.139262}
      r: {rmse: 0.007413, max: 0.01515, rmse_pct: 0.617749, max_pct: 1.262478}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.014215, max: 0.021938, rmse_pct: 0.031588, max_pct: 0.048751}
        vy: {rmse: 0.00979, max: 0.025767, rmse_pct: 0.048949, max_pct: 0.128835}
        r: {rmse: 0.006855, max: 0.014922, rmse_pct: 0.571214, max_pct: 1.243464}
        n: 71
      '5':
        vx: {rmse: 0.035686, max: 0.062466, rmse_pct: 0.079303, max_pct: 0.138813}
        vy: {rmse: 0.008898, max: 0.027852, rmse_pct: 0.044489, max_pct: 0.139262}
        r: {rmse: 0.007932, max: 0.01515, rmse_pct: 0.661016, max_pct: 1.262478}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002406, loss_after: 0.000922, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002459
          rmse_pct_j1: {vx: 0.072252, vy: 0.23535, r: 0.824804}
          rmse_pct_jH: {vx: 0.70675, vy: 1.033154, r: 2.965352}
          n: 8000
        tuned:
          loss: 0.000957
          rmse_pct_j1: {vx: 0.063645, vy: 0.099862, r: 0.685252}
          rmse_pct_jH: {vx: 0.614279, vy: 0.615811, r: 1.600491}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.006619
          rmse_pct_j1: {vx: 0.042515, vy: 0.095323, r: 0.901847}
          rmse_pct_jH: {vx: 0.387717, vy: 1.663039, r: 5.371717}
          n: 124
        tuned:
          loss: 0.002117
          rmse_pct_j1: {vx: 0.052829, vy: 0.044744, r: 0.615083}
          rmse_pct_jH: {vx: 0.549311, vy: 0.77059, r: 3.052683}
          n: 124
    grid: C
    seconds: 313.84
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
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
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
