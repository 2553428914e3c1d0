# RMP constraint approximation fitted by `mmps fit examples/cstr/cstr.yaml --model T --constraints RMP,BMP --constraint-modes BMP=3+2 --domain none --mirror none --samples 4000 --constraint-samples 3000 --test-samples 1000 --restarts 5`
variables: [C, T, Tc]
plus:
  A:
  - [0.18662418530761718, 0.005951548983086263, -6.131063887754814e-05]
  - [0.0, 0.0, 0.0]
  b: [-1.2180593714908556, 0.8821237485625161]
minus:
  A:
  - [0.0, 0.0, 0.0]
  b: [0.0]
lo: 0.0
hi: 1.0
fit:
  method: RMP (mmps.fit.constraints)
  settings:
    samples: 4000
    constraint_samples: 3000
    test_samples: 1000
    seed: 0
    restarts: 5
    constraint_restarts: 5
    modes: {}
    constraint_modes:
      RMP: [2, 1]
      BMP: [3, 2]
      REL: 2
      BEL: 2
    domain: null
    mirror: []
    constraint: G
    ff_target: 0.05
    trajectory_share: 0.5
    length: 40
    hold: 4
  report:
    domain: {coverage: 0.988796, false_feasible: 0.089032, n: 1000, feasible_share: 0.714}
    box: {coverage: 0.992764, false_feasible: 0.099738, n: 1000, feasible_share: 0.691}
    trajectories: {coverage: 1.0, false_feasible: 0.013171, n: 1000, feasible_share: 0.974}
    near_boundary: {coverage: 0.988258, false_feasible: 0.478306, n: 1000, feasible_share: 0.511}
    kind: RMP
    seconds: 0.98
    samples: 3000
    modes: [2, 1]
    binaries_per_step: 3
