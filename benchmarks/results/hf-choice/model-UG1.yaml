# member 1 of the MMPS model family UG (vx in [5, 27)) fitted on grid C by `mmps fit ug/vehicle.yaml --model C --name UG --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file ug/fitted/anchors-UG.csv --seed 0 --out ug/fitted`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9933307329827421, 0.0, 0.0, 3.18269637698539e-05, 2.0885829565551527e-05, 0.0]
      b: [0.13464277606446565]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.6895611477175619, -0.49666028848764354, 0.0, 0.0, 1.4136220539750575]
      - [0.024808572656272756, 0.9093070037706827, -0.8311735442907409, -1.3892022110687152e-05, 1.4469560270901762e-05, 0.03590632585786174]
      b: [0.0005157587323028779, -0.8216212913246035]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.025569074432284507, -0.21914045515550964, 0.34978824284654264, -1.3894935464748666e-05, 1.381951601417562e-05, 1.3962923657379158]
      b: [0.0, -0.8421212316238877]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.00023257314001442724, 0.024716019962472018, 0.9509055449673162, 7.0628399999459904e-06, 2.9708030425563167e-06, -0.1052422645824836]
      - [-0.000793194870235044, 0.11386798808471511, 0.7604126961387727, 9.867075993462436e-06, -8.587703979443956e-07, -0.020900239998623688]
      - [0.0006555349828537284, 0.19296932343706003, 0.9173039625150794, 0.0, 0.0, -2.1746897247182013]
      - [-0.002047432033359386, 0.18653830091952733, 0.8568191095336333, 5.770458665131764e-06, -8.939791675044167e-07, -1.6471356798271644]
      b: [0.06923757161995407, 0.1725655185019316, -0.018789998339362218, 0.09622549677568813]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.00012094980418974145, 0.16836530147099632, -0.02527110743845359, 6.917170309375497e-06, 3.1207520079822e-06, -2.070340860418005]
      - [-0.002029815546993483, 0.005369468341409308, 0.06824390566051362, 6.128861245211111e-06, -9.29515371781597e-07, -0.47246396665490653]
      - [-0.0007917063288964253, 0.07687219535018512, 0.16748493181976368, 9.804359487223717e-06, -8.12054913671562e-07, -2.143431060541731]
      b: [0.0, 0.06375212768509933, 0.09238960646508636, 0.1723983612214597]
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
    anchor_runs: file anchors-UG.csv (1920 rows)
    anchor_digest: e1749932ec74ef86
    band: null
    multistep: 10
    multistep_segments: 4000
    multistep_keep_zeros: true
  report:
    held_out_T:
      vx: {rmse: 0.068614, max: 0.211788, rmse_pct: 0.152475, max_pct: 0.47064}
      vy: {rmse: 0.168025, max: 0.78793, rmse_pct: 0.840124, max_pct: 3.93965}
      r: {rmse: 0.02786, max: 0.152128, rmse_pct: 2.321685, max_pct: 12.677322}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.010676, max: 0.01712, rmse_pct: 0.023724, max_pct: 0.038045}
      vy: {rmse: 0.011741, max: 0.036659, rmse_pct: 0.058707, max_pct: 0.183294}
      r: {rmse: 0.002691, max: 0.009378, rmse_pct: 0.224225, max_pct: 0.78149}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.010292, max: 0.01712, rmse_pct: 0.022871, max_pct: 0.038045}
        vy: {rmse: 0.014462, max: 0.036659, rmse_pct: 0.07231, max_pct: 0.183294}
        r: {rmse: 0.002724, max: 0.005044, rmse_pct: 0.227031, max_pct: 0.420338}
        n: 71
      '5':
        vx: {rmse: 0.011046, max: 0.016773, rmse_pct: 0.024548, max_pct: 0.037272}
        vy: {rmse: 0.008159, max: 0.02388, rmse_pct: 0.040796, max_pct: 0.119401}
        r: {rmse: 0.002657, max: 0.009378, rmse_pct: 0.221383, max_pct: 0.78149}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.001969, loss_after: 0.000429, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002051
          rmse_pct_j1: {vx: 0.052725, vy: 0.243112, r: 0.886151}
          rmse_pct_jH: {vx: 0.510707, vy: 0.958673, r: 2.883096}
          n: 8000
        tuned:
          loss: 0.000447
          rmse_pct_j1: {vx: 0.047648, vy: 0.11412, r: 0.456852}
          rmse_pct_jH: {vx: 0.444917, vy: 0.508441, r: 1.0272}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.007975
          rmse_pct_j1: {vx: 0.040711, vy: 0.090563, r: 0.94876}
          rmse_pct_jH: {vx: 0.412152, vy: 1.736301, r: 6.05661}
          n: 124
        tuned:
          loss: 0.000237
          rmse_pct_j1: {vx: 0.022329, vy: 0.047894, r: 0.233634}
          rmse_pct_jH: {vx: 0.220738, vy: 0.421334, r: 0.914131}
          n: 124
    grid: C
    seconds: 124.44
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
  family:
    name: UG
    select: vx
    bands: [27.0, 37.0]
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.013685, max: 0.028537, rmse_pct: 0.030412, max_pct: 0.063416}
        vy: {rmse: 0.017729, max: 0.060982, rmse_pct: 0.088646, max_pct: 0.304908}
        r: {rmse: 0.003616, max: 0.018741, rmse_pct: 0.301355, max_pct: 1.561727}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.000398
        rmse_pct_j1: {vx: 0.029792, vy: 0.089238, r: 0.319143}
        rmse_pct_jH: {vx: 0.280833, vy: 0.639092, r: 1.12363}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001058
        rmse_pct_j1: {vx: 0.043677, vy: 0.13813, r: 0.56684}
        rmse_pct_jH: {vx: 0.427435, vy: 0.996044, r: 1.829509}
        n: 8000
