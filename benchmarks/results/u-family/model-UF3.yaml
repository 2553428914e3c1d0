# member 3 of the MMPS model family UF (vx in [37, 50)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 3`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3400832145766238e-05, 2.4735855233364602e-05, 0.0]
      b: [-0.02583069893795139]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 1.1569191924783047, -1.9839883024133593, 0.0, 0.0, -0.11918413261052385]
      - [-0.016885505757478363, 0.9564538206278992, -1.6902645140155215, -2.3971387956622456e-06, -7.201221974530376e-06, -0.057322103538485984]
      b: [0.0020037508921997692, 0.9156393754105446]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.016881116569604046, 0.20092709723951613, -0.29730611320073574, -2.3772378121612995e-06, -7.164663976895862e-06, -0.06446483187088924]
      b: [0.0, 0.9155881059835275]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0008854792126737192, 0.07630531424780398, 0.8597245374670993, 4.641894555847172e-06, 5.089130419186353e-07, -0.06682272313678399]
      - [0.0, 0.1154016474107715, 0.9482687080425896, 0.0, 0.0, -2.183904301587236]
      - [0.0009795610325433353, 0.013842088679921373, 0.9111280313671266, 4.989048870201435e-06, 1.4583015780888788e-06, -0.08570770996750486]
      - [0.009477330041302266, 0.07110111217729162, 0.8064088183430642, 8.938128075878987e-06, -2.9722232265091882e-06, -0.02969707318861656]
      b: [0.108602404068104, 2.739893092121774e-06, 0.028877564831790003, -0.3761403831570758]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0008862486197771109, 0.039005554662385714, 0.08823077570102067, 4.6388328930938565e-06, 5.063801317118463e-07, -2.1172370164883754]
      - [0.00279072779037849, 0.07106906141482308, -0.18298247673373338, -9.259233772574007e-07, -5.006934599315719e-07, 0.021078000312858218]
      - [0.0009759772795119772, 0.10156067937553427, 0.036922594351009204, 5.024756139833587e-06, 1.5023469269109028e-06, -2.0983675275282314]
      b: [0.0, 0.10856118893767087, -0.25377659750165493, 0.028946723603785588]
fit:
  method: MmpsRegressor on increments (mmps.fit)
  grid: C
  settings:
    samples: 20000
    constraint_samples: 8000
    test_samples: 4000
    seed: 3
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
      vx: {rmse: 0.040119, max: 0.119702, rmse_pct: 0.089154, max_pct: 0.266004}
      vy: {rmse: 0.08139, max: 0.44096, rmse_pct: 0.406948, max_pct: 2.204801}
      r: {rmse: 0.028737, max: 0.289672, rmse_pct: 2.394766, max_pct: 24.139371}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.01744, max: 0.027405, rmse_pct: 0.038756, max_pct: 0.060899}
      vy: {rmse: 0.020178, max: 0.047151, rmse_pct: 0.10089, max_pct: 0.235754}
      r: {rmse: 0.005409, max: 0.01358, rmse_pct: 0.45074, max_pct: 1.131641}
      n: 86
    maneuvers:
      '1':
        vx: {rmse: 0.014499, max: 0.025573, rmse_pct: 0.032221, max_pct: 0.056828}
        vy: {rmse: 0.01148, max: 0.01528, rmse_pct: 0.0574, max_pct: 0.076402}
        r: {rmse: 0.001466, max: 0.002244, rmse_pct: 0.122174, max_pct: 0.186992}
        n: 15
      '4':
        vx: {rmse: 0.018, max: 0.027405, rmse_pct: 0.04, max_pct: 0.060899}
        vy: {rmse: 0.021571, max: 0.047151, rmse_pct: 0.107857, max_pct: 0.235754}
        r: {rmse: 0.005915, max: 0.01358, rmse_pct: 0.492885, max_pct: 1.131641}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.003777, loss_after: 0.001886, iterations: 280}
      held_out:
        one_step_fit:
          loss: 0.00363
          rmse_pct_j1: {vx: 0.052926, vy: 0.14781, r: 0.881436}
          rmse_pct_jH: {vx: 0.503224, vy: 2.160599, r: 3.643298}
          n: 8000
        tuned:
          loss: 0.001836
          rmse_pct_j1: {vx: 0.0463, vy: 0.15968, r: 0.814131}
          rmse_pct_jH: {vx: 0.444023, vy: 1.254131, r: 2.427933}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.000861
          rmse_pct_j1: {vx: 0.046295, vy: 0.11278, r: 0.45418}
          rmse_pct_jH: {vx: 0.392414, vy: 1.386733, r: 1.438356}
          n: 77
        tuned:
          loss: 0.000678
          rmse_pct_j1: {vx: 0.038864, vy: 0.10616, r: 0.472911}
          rmse_pct_jH: {vx: 0.362595, vy: 1.124669, r: 1.218572}
          n: 77
    grid: C
    seconds: 104.3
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
    member: 3
    band: [37.0, 50.0]
    window: [35.0, 50.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.02077, max: 0.064166, rmse_pct: 0.046156, max_pct: 0.14259}
        vy: {rmse: 0.013773, max: 0.047151, rmse_pct: 0.068865, max_pct: 0.235754}
        r: {rmse: 0.005795, max: 0.019739, rmse_pct: 0.482884, max_pct: 1.644948}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001124
        rmse_pct_j1: {vx: 0.041766, vy: 0.071575, r: 0.493112}
        rmse_pct_jH: {vx: 0.417861, vy: 0.78166, r: 2.106959}
        n: 310
      held_out:
        horizon: 10
        loss: 0.001252
        rmse_pct_j1: {vx: 0.054053, vy: 0.130027, r: 0.665663}
        rmse_pct_jH: {vx: 0.511303, vy: 0.982102, r: 1.998133}
        n: 8000
