# member 2 of the MMPS model family UG (vx in [27, 37)) fitted on grid C by `mmps fit ug/vehicle.yaml --model C --name UG --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file ug/fitted/anchors-UG.csv --seed 0 --out ug/fitted`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3623244137846943e-05, 2.3894796333560242e-05, 0.0]
      b: [-0.019734682181054775]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0018473143652225224, 1.1877100164554149, -2.1863517652199773, 0.0, 0.0, -0.048811814721273765]
      - [-0.018503218176706977, 0.9615981193111186, -1.7664828482765822, 3.189223630497157e-06, 0.0, -0.07839229577586027]
      b: [0.08207534745909005, 0.9960764177696013]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.018967221461606846, 0.21531580304786516, -0.5509248570102854, 2.586961952498023e-06, 0.0, 0.0]
      b: [0.0, 1.0117064517069527]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.000818225378844702, 0.08530012129389872, 0.8392449436051368, -4.859732009186081e-06, -5.578553378818654e-07, -0.0659595417988478]
      - [-0.0003504979326645164, -0.03455812068839319, 0.8286264282462157, -1.0789197350090457e-06, -6.397434700917848e-07, 2.0290271667951485]
      - [-7.421070084059202e-05, 0.04028349105330711, 0.7528391202772224, 0.0, 2.3840509800763254e-07, 2.060044227187458]
      - [0.0023328565891443005, 0.017023880900338316, 0.9610653878843693, -6.959900752350232e-06, -1.8218667712069757e-07, -0.09681842255567039]
      b: [-0.11847951022145226, -0.077322125014931, 0.0030018697165146544, -0.38995922692754814]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.00032469245273866954, -0.043471873746806854, -0.0931929928776962, -5.273018873452264e-06, -8.735135876091437e-07, 2.1285651698179318]
      - [-0.0007340504670426192, 0.08037362423710126, -0.08842699721775972, -4.2645192774487994e-07, -2.395957973253925e-06, 0.015846741606970347]
      - [6.78471752551053e-05, 0.05576899622199394, -0.07818721142072083, 1.223494075754329e-06, 3.132485960535457e-06, 0.03701052353475955]
      b: [0.0, -0.13589129676928732, -0.07898729889928251, -0.06753889948822188]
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
      vx: {rmse: 0.048913, max: 0.126436, rmse_pct: 0.108694, max_pct: 0.280968}
      vy: {rmse: 0.128792, max: 0.47722, rmse_pct: 0.64396, max_pct: 2.3861}
      r: {rmse: 0.028331, max: 0.22294, rmse_pct: 2.360876, max_pct: 18.578317}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.013339, max: 0.027164, rmse_pct: 0.029642, max_pct: 0.060365}
      vy: {rmse: 0.017712, max: 0.060982, rmse_pct: 0.088558, max_pct: 0.304908}
      r: {rmse: 0.004734, max: 0.018741, rmse_pct: 0.394514, max_pct: 1.561727}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.00943, max: 0.010675, rmse_pct: 0.020955, max_pct: 0.023721}
        vy: {rmse: 0.007593, max: 0.015621, rmse_pct: 0.037965, max_pct: 0.078105}
        r: {rmse: 0.000965, max: 0.002289, rmse_pct: 0.080401, max_pct: 0.190738}
        n: 56
      '2':
        vx: {rmse: 0.015752, max: 0.027164, rmse_pct: 0.035004, max_pct: 0.060365}
        vy: {rmse: 0.022708, max: 0.060982, rmse_pct: 0.11354, max_pct: 0.304908}
        r: {rmse: 0.006273, max: 0.018741, rmse_pct: 0.522782, max_pct: 1.561727}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002945, loss_after: 0.001662, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002839
          rmse_pct_j1: {vx: 0.053709, vy: 0.167597, r: 0.790367}
          rmse_pct_jH: {vx: 0.521779, vy: 1.531574, r: 3.336764}
          n: 8000
        tuned:
          loss: 0.001637
          rmse_pct_j1: {vx: 0.043296, vy: 0.197858, r: 0.73981}
          rmse_pct_jH: {vx: 0.418116, vy: 1.131642, r: 2.261095}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001369
          rmse_pct_j1: {vx: 0.04814, vy: 0.082116, r: 0.461645}
          rmse_pct_jH: {vx: 0.489725, vy: 1.141969, r: 2.563823}
          n: 109
        tuned:
          loss: 0.000631
          rmse_pct_j1: {vx: 0.028917, vy: 0.095298, r: 0.42388}
          rmse_pct_jH: {vx: 0.267744, vy: 0.449738, r: 1.524321}
          n: 109
    grid: C
    seconds: 86.99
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
    member: 2
    band: [27.0, 37.0]
    window: [25.0, 39.0]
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
