# MMPS prediction model fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name U --modes vy=2+2,r=4+4 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10 --multistep-keep-zeros --anchors-file specs/fitted/anchors-C.csv --seed 3`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9992390590390272, 0.0, 0.0, 2.111836031632909e-05, 2.290921335989345e-05, 0.0]
      b: [-0.0034008155038605875]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [0.0]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.019593139080745694, 0.8670340440739441, -0.9837886049798074, 9.052187298527471e-06, 0.0, 0.12398880202740338]
      - [0.0, 0.8497158687006772, -0.3119812465645474, 0.0, 0.0, 0.07408358755481219]
      b: [-0.6545994379422431, -0.0014682660811417858]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [0.019115496320486466, -0.01620078329459369, 0.6708582400818558, 9.285885876169321e-06, 0.0, -0.06720315536734144]
      b: [0.0, -0.6343664873719556]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0004366046302045121, 0.018476562916384998, 0.9242014247797756, 5.906705256034686e-06, 9.966915806611887e-07, -0.09449075190204266]
      - [0.002926612725183739, 0.07579902512467436, 1.0030973112615063, -3.895023731382062e-07, -9.835280198742212e-08, -2.162592917092655]
      - [-2.3631857671380227e-05, 0.12587289565561485, 0.9069498962217718, 0.0, -2.8844921016297714e-07, -2.282751245394429]
      - [0.0009431941709655302, 0.07701611214677534, 0.7853974847303099, 7.07188499377196e-06, 4.897731334740986e-07, -0.0784836507604473]
      b: [0.05989842942653797, -0.20859343723438306, 0.006376941824742833, 0.1328271172289699]
    minus:
      A:
      - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [-0.007265530096908712, 0.03649658879427412, 0.13000217635023334, 6.7727129242049306e-06, -1.6237942468558262e-07, -1.3539641644537483]
      - [0.0011811987488724294, 0.050612793198127344, 0.10829858108490628, 6.89184688550829e-06, 4.154961769110315e-07, -2.210747428878684]
      - [0.0004762105890109151, 0.1090371253752683, -0.02018787904312902, 5.401827791478423e-06, 7.149717267229381e-07, -2.195208398141025]
      b: [0.0, 0.25814750659438135, 0.12362127496887423, 0.05821374926562528]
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
      vx: {rmse: 0.048632, max: 0.121863, rmse_pct: 0.108072, max_pct: 0.270808}
      vy: {rmse: 0.118812, max: 0.495061, rmse_pct: 0.594061, max_pct: 2.475305}
      r: {rmse: 0.039413, max: 0.217697, rmse_pct: 3.284401, max_pct: 18.141422}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.01724, max: 0.042391, rmse_pct: 0.038312, max_pct: 0.094203}
      vy: {rmse: 0.039923, max: 0.101226, rmse_pct: 0.199614, max_pct: 0.506129}
      r: {rmse: 0.008296, max: 0.019914, rmse_pct: 0.691315, max_pct: 1.659468}
      n: 355
    maneuvers:
      '1':
        vx: {rmse: 0.007289, max: 0.031914, rmse_pct: 0.016197, max_pct: 0.07092}
        vy: {rmse: 0.02601, max: 0.059324, rmse_pct: 0.130049, max_pct: 0.296622}
        r: {rmse: 0.002777, max: 0.006945, rmse_pct: 0.231425, max_pct: 0.578764}
        n: 71
      '2':
        vx: {rmse: 0.020347, max: 0.042391, rmse_pct: 0.045215, max_pct: 0.094203}
        vy: {rmse: 0.033678, max: 0.091891, rmse_pct: 0.168388, max_pct: 0.459457}
        r: {rmse: 0.006071, max: 0.013764, rmse_pct: 0.505935, max_pct: 1.147034}
        n: 71
      '3':
        vx: {rmse: 0.020125, max: 0.033095, rmse_pct: 0.044722, max_pct: 0.073545}
        vy: {rmse: 0.047782, max: 0.101226, rmse_pct: 0.238909, max_pct: 0.506129}
        r: {rmse: 0.00828, max: 0.015335, rmse_pct: 0.689985, max_pct: 1.277893}
        n: 71
      '4':
        vx: {rmse: 0.019089, max: 0.032896, rmse_pct: 0.042419, max_pct: 0.073103}
        vy: {rmse: 0.055227, max: 0.085857, rmse_pct: 0.276136, max_pct: 0.429284}
        r: {rmse: 0.007271, max: 0.01764, rmse_pct: 0.60591, max_pct: 1.470014}
        n: 71
      '5':
        vx: {rmse: 0.0158, max: 0.027429, rmse_pct: 0.035112, max_pct: 0.060953}
        vy: {rmse: 0.028729, max: 0.047625, rmse_pct: 0.143643, max_pct: 0.238127}
        r: {rmse: 0.013346, max: 0.019914, rmse_pct: 1.112136, max_pct: 1.659468}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.004821, loss_after: 0.002656, iterations: 300}
      held_out:
        one_step_fit:
          loss: 0.004629
          rmse_pct_j1: {vx: 0.063687, vy: 0.334419, r: 1.0005}
          rmse_pct_jH: {vx: 0.615145, vy: 1.650649, r: 4.113441}
          n: 8000
        tuned:
          loss: 0.002572
          rmse_pct_j1: {vx: 0.058178, vy: 0.308108, r: 0.939532}
          rmse_pct_jH: {vx: 0.56169, vy: 1.392625, r: 2.82123}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.00767
          rmse_pct_j1: {vx: 0.051591, vy: 0.258268, r: 1.119094}
          rmse_pct_jH: {vx: 0.484467, vy: 1.737232, r: 5.754836}
          n: 310
        tuned:
          loss: 0.002919
          rmse_pct_j1: {vx: 0.037887, vy: 0.196732, r: 0.707644}
          rmse_pct_jH: {vx: 0.33932, vy: 0.986747, r: 3.563224}
          n: 310
    grid: C
    seconds: 161.76
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [2, 2]
      r: [4, 4]
    binaries_per_step: 14
