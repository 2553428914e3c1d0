# member 1 of the MMPS model family F (vx in [5, 27)) fitted on grid C by `mmps fit specs/vehicle.yaml --model C --name F --bands vx=27,37 --restarts 10 --closed-loop-noise 0.01,0.15 --multistep 10`
outputs:
  vx:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.9929942358667225, 0.0, 0.0, 2.494256886110873e-05, 2.1300592773629816e-05, 0.0]
      b: [0.125607991341811]
    minus:
      A:
      - [0.006331718180219707, 0.0, 0.0, 0.0, 0.0, 0.0]
      b: [-0.12806983883294495]
  vy:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [0.0, 0.9096361881737569, -0.344198685573602, 0.0, 0.0, 0.21734263212148458]
      b: [-4.959984144680785e-06]
    minus:
      A:
      - [0.0, -0.015089615554707265, -0.08438271262874027, 0.0, 0.0, 0.08993922136564834]
      b: [4.959984144710972e-06]
  r:
    variables: [vx, vy, r, Fxf, Fxr, delta]
    plus:
      A:
      - [-0.0022729315996713544, 0.06640397375754693, 0.7343041025084802, 7.334721278783465e-06, -6.066624764458272e-07, -0.018232431697327526]
      - [0.0030619552842926887, 0.10965304939144882, 0.9460192126010133, -6.693225441363754e-07, 0.0, -2.147026302878587]
      b: [0.2166145075819473, -0.03356025999290652]
    minus:
      A:
      - [0.003033116312573288, 0.03728301597390203, -0.08579047188069376, -6.402805947586646e-07, 0.0, 0.09450325306840918]
      - [-0.0022686416724841327, 0.08055367785217803, 0.12596223239100907, 7.339696677470491e-06, -5.969829239307219e-07, -2.034292557518184]
      b: [-0.03296526084896397, 0.21648348791798347]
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
      vx: {rmse: 0.102891, max: 0.293917, rmse_pct: 0.228646, max_pct: 0.653149}
      vy: {rmse: 0.135772, max: 0.816696, rmse_pct: 0.67886, max_pct: 4.083481}
      r: {rmse: 0.064487, max: 0.221112, rmse_pct: 5.373923, max_pct: 18.425972}
      n: 4000
    maneuvers_all:
      vx: {rmse: 0.031251, max: 0.063522, rmse_pct: 0.069447, max_pct: 0.141161}
      vy: {rmse: 0.03656, max: 0.097546, rmse_pct: 0.182799, max_pct: 0.487731}
      r: {rmse: 0.008576, max: 0.025291, rmse_pct: 0.714633, max_pct: 2.107573}
      n: 142
    maneuvers:
      '3':
        vx: {rmse: 0.018804, max: 0.025191, rmse_pct: 0.041787, max_pct: 0.05598}
        vy: {rmse: 0.042838, max: 0.097546, rmse_pct: 0.214189, max_pct: 0.487731}
        r: {rmse: 0.01055, max: 0.025291, rmse_pct: 0.87913, max_pct: 2.107573}
        n: 71
      '5':
        vx: {rmse: 0.039996, max: 0.063522, rmse_pct: 0.08888, max_pct: 0.141161}
        vy: {rmse: 0.028951, max: 0.054089, rmse_pct: 0.144755, max_pct: 0.270444}
        r: {rmse: 0.005982, max: 0.015268, rmse_pct: 0.498528, max_pct: 1.272315}
        n: 71
    multistep:
      horizon: 10
      segments: 8000
      train_loss: {loss_before: 0.006677, loss_after: 0.002629, iterations: 168}
      held_out:
        one_step_fit:
          loss: 0.006359
          rmse_pct_j1: {vx: 0.072753, vy: 0.338145, r: 2.054884}
          rmse_pct_jH: {vx: 0.707896, vy: 1.534714, r: 4.209748}
          n: 8000
        tuned:
          loss: 0.00257
          rmse_pct_j1: {vx: 0.065608, vy: 0.335437, r: 1.464589}
          rmse_pct_jH: {vx: 0.650251, vy: 1.278825, r: 2.532049}
          n: 8000
      maneuvers:
        one_step_fit:
          loss: 0.001505
          rmse_pct_j1: {vx: 0.043328, vy: 0.18118, r: 0.778759}
          rmse_pct_jH: {vx: 0.393302, vy: 1.356743, r: 1.85412}
          n: 124
        tuned:
          loss: 0.001864
          rmse_pct_j1: {vx: 0.063536, vy: 0.143715, r: 0.602934}
          rmse_pct_jH: {vx: 0.644425, vy: 1.153801, r: 2.721427}
          n: 124
    grid: C
    seconds: 49.14
    samples: 20000
    modes:
      vx: [1, 1]
      vy: [1, 1]
      r: [2, 2]
    binaries_per_step: 8
  family:
    name: F
    select: vx
    bands: [27.0, 37.0]
    member: 1
    band: [5.0, 27.0]
    window: [5.0, 29.0]
    margin: 2.0
    report:
      maneuvers_all:
        vx: {rmse: 0.023057, max: 0.063522, rmse_pct: 0.051238, max_pct: 0.141161}
        vy: {rmse: 0.033186, max: 0.097546, rmse_pct: 0.165931, max_pct: 0.487731}
        r: {rmse: 0.009131, max: 0.02936, rmse_pct: 0.760889, max_pct: 2.446692}
        n: 355
      rows_per_member: [142, 127, 86]
      multistep:
        horizon: 10
        loss: 0.001804
        rmse_pct_j1: {vx: 0.047984, vy: 0.155, r: 0.743698}
        rmse_pct_jH: {vx: 0.477264, vy: 1.288982, r: 2.310927}
        n: 310
