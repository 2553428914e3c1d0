# member 2 of the MMPS model family UF (vx in [27, 37)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name UF --bands vx=27,37 --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-C.csv --seed 0`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [1.0, 0.0, 0.0, 2.3406792440404795e-05, 2.304591816540809e-05, 0.0]
      b: [-0.01868020447967581]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.7352804500314322, -1.2457197016287, 0.0, 0.0, 0.03135772563874489]
      - [0.02006640770806448, 0.9066765716438958, -1.4089230092120388, 0.0, 2.8350039061565532e-06, 0.03626347622387045]
      b: [-7.993895620338781e-05, -0.8858266783755276]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.01969840629134756, -0.17062168529890417, 0.155475385578663, 0.0, 2.8232331667523323e-06, 0.0]
      b: [0.0, -0.8697868271638367]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.13883740022100646, 0.9134937777068639, 7.069835262243396e-08, 0.0, -2.245996694277857]
      - [0.001791224930477639, 0.08113205614016028, 0.9874159970044543, -2.561001192091726e-07, -1.7062518544470388e-07, -2.2336880240495542]
      - [0.0002606883737354095, 0.09070365751880263, 0.8291569789903331, 5.375720779633361e-06, 5.333191516024328e-07, -0.08735589252820863]
      - [0.001053914247221937, 0.03383390845470653, 0.9144925110357185, 6.2649425541134126e-06, 2.3654949560185356e-06, -0.10554882205823347]
      b: [0.000918984329117166, -0.18611137974537775, 0.14346005733788544, 0.055435972819441626]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.0023849709894837793, 0.08852911954683618, -0.1978855364153834, 0.0, -1.132719652219276e-07, -0.0017434293831266043]
      - [0.00025953404950432204, 0.04834369702997645, 0.08283561222557069, 5.373489936571754e-06, 5.324004491217198e-07, -2.1598838051009577]
      - [0.0011003968982035547, 0.10515682329136011, -0.0024659707752838315, 6.299371791695399e-06, 2.389635141530095e-06, -2.1412726381525724]
      b: [0.0, -0.20779674529386583, 0.1434970790724501, 0.053914981970972435]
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
      vx: {rmse: 0.050462, max: 0.131707, rmse_pct: 0.112138, max_pct: 0.292681}
      vy: {rmse: 0.126895, max: 0.397111, rmse_pct: 0.634473, max_pct: 1.985556}
      r: {rmse: 0.032441, max: 0.122974, rmse_pct: 2.703453, max_pct: 10.247841}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.014018, max: 0.030354, rmse_pct: 0.031151, max_pct: 0.067454}
      vy: {rmse: 0.011355, max: 0.034476, rmse_pct: 0.056773, max_pct: 0.172381}
      r: {rmse: 0.00587, max: 0.019283, rmse_pct: 0.489156, max_pct: 1.606945}
      n: 127
    maneuvers:
      '1':
        vx: {rmse: 0.007007, max: 0.008198, rmse_pct: 0.015571, max_pct: 0.018218}
        vy: {rmse: 0.007969, max: 0.014578, rmse_pct: 0.039843, max_pct: 0.072888}
        r: {rmse: 0.001314, max: 0.003996, rmse_pct: 0.109469, max_pct: 0.333022}
        n: 56
      '2':
        vx: {rmse: 0.017685, max: 0.030354, rmse_pct: 0.039301, max_pct: 0.067454}
        vy: {rmse: 0.013436, max: 0.034476, rmse_pct: 0.067181, max_pct: 0.172381}
        r: {rmse: 0.007763, max: 0.019283, rmse_pct: 0.64695, max_pct: 1.606945}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.00268, loss_after: 0.001214, iterations: 215}
      held_out:
        one_step_fit:
          loss: 0.002702
          rmse_pct_j1: {vx: 0.049189, vy: 0.157364, r: 0.749903}
          rmse_pct_jH: {vx: 0.474044, vy: 1.409496, r: 3.427301}
          n: 8000
        tuned:
          loss: 0.001216
          rmse_pct_j1: {vx: 0.044337, vy: 0.150377, r: 0.609469}
          rmse_pct_jH: {vx: 0.422521, vy: 0.855571, r: 2.103308}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.002608
          rmse_pct_j1: {vx: 0.047488, vy: 0.084965, r: 0.566558}
          rmse_pct_jH: {vx: 0.482599, vy: 1.521738, r: 3.703734}
          n: 109
        tuned:
          loss: 0.001289
          rmse_pct_j1: {vx: 0.03044, vy: 0.061281, r: 0.528002}
          rmse_pct_jH: {vx: 0.28126, vy: 0.661638, r: 2.250223}
          n: 109
    grid: C
    seconds: 189.75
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
