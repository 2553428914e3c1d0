# member 2 of the MMPS model family UF (vx in [27, 37)) fitted on grid C by `mmps fit vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file fitted/anchors-C.csv --seed 3`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3498095503983148e-05, 2.298371477607227e-05, 0.0]
      b: [-0.01900557903565716]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.023074892959832706, 0.9047278496023716, -1.4905454281328454, -1.1395264597131389e-06, -3.0219510639972073e-06, 0.0375272487648929]
      - [0.0, 1.078959289324301, -1.7620738342886715, 0.0, 0.0, 0.05817883780848237]
      b: [0.9924623620155617, -0.025364442696575264]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.02341786532380164, 0.16390651130852968, -0.2808102806485299, -1.6471210329389643e-06, -3.6711406776546065e-06, 0.0]
      b: [0.0, 1.0014555121204194]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.08368351507939564, 0.7872212761072863, 4.046391681060374e-06, -1.0315423255787825e-07, 0.5181881559762501]
      - [0.0006408888582142274, 0.020973556451410594, 0.9172682006671957, 3.7944267440229115e-06, 1.4640021000999498e-06, 0.4958461865959754]
      - [0.00038228663913433933, 0.1343403298722245, 0.8778589289257784, -1.4239469494062918e-06, -7.501956505680288e-07, -1.7035196355426816]
      - [-0.004849166169308048, -0.026325917664829744, 1.1389211709977363, 3.4815800885184154e-07, 6.012335795405601e-06, -1.3180370263895644]
      b: [0.10141832518594834, 0.0018137445475206694, -0.06582311768838982, -0.07176890386647718]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0010181357027212415, 0.10699626144861936, -0.052973232570556195, 4.493637530722555e-06, 1.735866889691722e-06, -1.60141040594495]
      - [0.0, 0.04405981173721872, 0.04540507154266649, 4.18738053521107e-06, -1.1324726987928292e-07, -1.6151944389950417]
      - [0.0, -0.010120983553940739, 0.0, -3.768435347546594e-06, 4.3909239394760307e-07, 0.6790274052831332]
      b: [0.0, -0.010016830015557478, 0.10126462764504057, -0.10018573776358794]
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
      vx: {rmse: 0.047311, max: 0.131002, rmse_pct: 0.105137, max_pct: 0.291116}
      vy: {rmse: 0.118944, max: 0.47718, rmse_pct: 0.594722, max_pct: 2.3859}
      r: {rmse: 0.030299, max: 0.244324, rmse_pct: 2.524924, max_pct: 20.360336}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.014803, max: 0.030991, rmse_pct: 0.032896, max_pct: 0.068868}
      vy: {rmse: 0.010018, max: 0.032909, rmse_pct: 0.050088, max_pct: 0.164546}
      r: {rmse: 0.004623, max: 0.019739, rmse_pct: 0.385249, max_pct: 1.644948}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.007744, max: 0.008955, rmse_pct: 0.017209, max_pct: 0.019901}
        vy: {rmse: 0.00718, max: 0.01493, rmse_pct: 0.0359, max_pct: 0.074648}
        r: {rmse: 0.000947, max: 0.001536, rmse_pct: 0.078941, max_pct: 0.127984}
        n: 56
      '2':
        vx: {rmse: 0.018566, max: 0.030991, rmse_pct: 0.041257, max_pct: 0.068868}
        vy: {rmse: 0.011783, max: 0.032909, rmse_pct: 0.058916, max_pct: 0.164546}
        r: {rmse: 0.006125, max: 0.019739, rmse_pct: 0.510453, max_pct: 1.644948}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.002478, loss_after: 0.000869, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.002653
          rmse_pct_j1: {vx: 0.048671, vy: 0.155902, r: 0.750979}
          rmse_pct_jH: {vx: 0.47272, vy: 1.409378, r: 3.347164}
          n: 8000
        tuned:
          loss: 0.000908
          rmse_pct_j1: {vx: 0.043704, vy: 0.145916, r: 0.513658}
          rmse_pct_jH: {vx: 0.421748, vy: 0.768254, r: 1.819294}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.002393
          rmse_pct_j1: {vx: 0.047274, vy: 0.087171, r: 0.525461}
          rmse_pct_jH: {vx: 0.476828, vy: 1.510644, r: 3.494134}
          n: 109
        tuned:
          loss: 0.000967
          rmse_pct_j1: {vx: 0.03214, vy: 0.053709, r: 0.414804}
          rmse_pct_jH: {vx: 0.300082, vy: 0.614899, r: 2.058617}
          n: 109
    grid: C
    seconds: 124.68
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
    member: 2
    band: [27.0, 37.0]
    window: [25.0, 39.0]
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
