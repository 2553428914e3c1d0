mmps: 1
name: vehicle
description: >
  Nonlinear single-track vehicle with Dugoff tires and slip-dependent friction (paper Part II,
  appendix and Tables III-IV). Modelling decisions marked "ours" are documented in docs/vehicle.md.

states:
  vx: {bounds: [5, 50], unit: m/s, description: longitudinal velocity}
  vy: {bounds: [-10, 10], unit: m/s, description: lateral velocity}
  r: {bounds: [-0.6, 0.6], unit: rad/s, description: yaw rate}
inputs:
  Fxf: {bounds: [-5000, 0], unit: N, description: longitudinal force on the front axle}
  Fxr: {bounds: [-5000, 5000], unit: N, description: longitudinal force on the rear axle}
  delta: {bounds: [-0.5, 0.5], unit: rad, description: steering angle on the road}

parameters:
  m: {value: 1970, description: "vehicle mass [kg]"}
  Izz: {value: 3498, description: "yaw moment of inertia [kg m^2]"}
  lf: {value: 1.4778, description: "CoG to front axle [m]"}
  lr: {value: 1.4102, description: "CoG to rear axle [m]"}
  C_alpha_f: {value: 126784, description: "front cornering stiffness [N/rad]"}
  C_alpha_r: {value: 213983, description: "rear cornering stiffness [N/rad]"}
  C_kappa_f: {value: 315000, description: "front longitudinal slip stiffness [N]"}
  C_kappa_r: {value: 286700, description: "rear longitudinal slip stiffness [N]"}
  mu0: {value: 1.076, description: road friction (a scenario may change it over time in the plant)}
  e_r: {value: 0.01, description: "friction decay with sliding speed [s/m]"}
  g: {value: 9.81, description: "gravity [m/s^2]"}
  eps_lam: {value: 1.0, description: "ours: guard of the Dugoff 0/0 at zero slip [N]"}
  eps_slip: {value: 1.0e-3, description: "ours: smoothing of the combined slip magnitude at zero slip [-]"}
  eps_G: {value: 1.0e-3, description: "ours: smoothing of G at the origin (G >= eps_G) [-]"}
  beta_max: {value: 0.0872664626, description: "sideslip bound of the beta-r envelope, 5 deg [rad]"}

definitions:
  # ours: slip ratio from the force input (linear longitudinal tire), static normal loads
  kappa_f: "Fxf/C_kappa_f"
  kappa_r: "Fxr/C_kappa_r"
  Fzf: "m*g*lr/(lf + lr)"
  Fzr: "m*g*lf/(lf + lr)"
  # ours: slip angles of the single-track model
  alpha_f: "delta - atan((vy + lf*r)/vx)"
  alpha_r: "-atan((vy - lr*r)/vx)"
  # friction decaying with the combined slip (sqrt smoothed at zero slip, exact there: see docs/vehicle.md)
  slip_f: "sqrt(kappa_f**2 + tan(alpha_f)**2 + eps_slip**2) - eps_slip"
  slip_r: "sqrt(kappa_r**2 + tan(alpha_r)**2 + eps_slip**2) - eps_slip"
  mu_f: "mu0*(1 - e_r*vx*slip_f)"
  mu_r: "mu0*(1 - e_r*vx*slip_r)"
  # Dugoff weighting; eps_lam guards 0/0 at zero slip (lambda is then huge and f = 1)
  lam_f: "mu_f*Fzf*(1 - kappa_f)/(2*sqrt((C_kappa_f*kappa_f)**2 + (C_alpha_f*tan(alpha_f))**2 + eps_lam**2))"
  lam_r: "mu_r*Fzr*(1 - kappa_r)/(2*sqrt((C_kappa_r*kappa_r)**2 + (C_alpha_r*tan(alpha_r))**2 + eps_lam**2))"
  f_lam_f: "where(lam_f < 1, lam_f*(2 - lam_f), 1)"
  f_lam_r: "where(lam_r < 1, lam_r*(2 - lam_r), 1)"
  # lateral forces, as the paper writes them
  Fyf: "C_alpha_f/(1 - kappa_f)*f_lam_f*alpha_f"
  Fyr: "C_alpha_r/(1 - kappa_r)*f_lam_r*alpha_r"
  # single-track dynamics
  dvx: "(Fxf*cos(delta) - Fyf*sin(delta) + Fxr)/m + vy*r"
  dvy: "(Fxf*sin(delta) + Fyf*cos(delta) + Fyr)/m - vx*r"
  dr: "(Fxf*sin(delta)*lf + Fyf*cos(delta)*lf - Fyr*lr)/Izz"
  # accelerations in the body frame and the squared constraint ratios (1 = on the boundary)
  ax: "dvx - vy*r"
  ay: "dvy + vx*r"
  q_gg: "(ax**2 + ay**2)/(min(mu_f, mu_r)*g)**2"
  q_kf: "(Fxf**2 + Fyf**2)/(mu_f*Fzf)**2"
  q_kr: "(Fxr**2 + Fyr**2)/(mu_r*Fzr)**2"
  # the g-g ratio against each axle's friction on its own: q_gg <= 1 iff both are (where mu_f, mu_r > 0)
  q_gg_f: "(ax**2 + ay**2)/(mu_f*g)**2"
  q_gg_r: "(ax**2 + ay**2)/(mu_r*g)**2"

model:
  kind: continuous
  sample_time: 0.05
  substeps: 5
  equations:
    vx: "dvx"
    vy: "dvy"
    r: "dr"

constraints:
  # smooth forms (squared ratios) for the NLP; G is the normalized boundary function for fitting
  g_g: {expr: "q_gg", lo: 0, hi: 1}
  kamm_front: {expr: "q_kf", lo: 0, hi: 1}
  kamm_rear: {expr: "q_kr", lo: 0, hi: 1}
  G: {expr: "sqrt(max(q_gg, q_kf, q_kr) + eps_G**2)", lo: 0, hi: 1}

outputs:
  gg_ratio: "sqrt(q_gg)"
  kamm_f: "sqrt(q_kf)"
  kamm_r: "sqrt(q_kr)"
  beta: "atan(vy/vx)"
  beta_r: "max(abs(atan(vy/vx))/beta_max, abs(r)*vx/(mu0*g))"
  a_x: "ax"
  a_y: "ay"
  F_yf: "Fyf"
  F_yr: "Fyr"
  mu_front: "mu_f"
  mu_rear: "mu_r"

hybrid:
  # fitted by `mmps fit specs/vehicle.yaml --model all --constraints all` (docs/hybridization.md)
  models:
    R: {file: fitted/model-R.yaml}
    S: {file: fitted/model-S.yaml}
    T: {file: fitted/model-T.yaml}
    C: {file: fitted/model-C.yaml}   # grid C around closed loops (docs/hybridization.md, "Error budget")
    U: {file: fitted/model-U.yaml}   # grid C, vy 2+2, r 4+4, fitted on the rollout error over Np = 10, its one-step zeros kept
    V: {file: fitted/model-V.yaml}   # grid C, T's modes, fitted on the rollout error over Np = 10
    V0: {file: fitted/model-V0.yaml}  # V keeping C's zero pieces (--multistep-keep-zeros): V's accuracy, sparser MILPs
    F:                               # V's settings, one member per speed band (docs/hybridization.md, "Model family")
      family: {select: vx, bands: [27, 37], members: [{file: fitted/model-F1.yaml}, {file: fitted/model-F2.yaml},
                                                      {file: fitted/model-F3.yaml}]}
    UF:                              # U's modes per speed band, F's edges: item 5's richer model (docs/hybridization.md)
      family: {select: vx, bands: [27, 37], members: [{file: fitted/model-UF1.yaml}, {file: fitted/model-UF2.yaml},
                                                      {file: fitted/model-UF3.yaml}]}
    UFG:                             # UF with a high-speed member fitted around the higher-fidelity car's loops
      family: {select: vx, bands: [27, 37], members: [{file: fitted/model-UF1.yaml}, {file: fitted/model-UF2.yaml},
                                                      {file: fitted/model-UG3.yaml}]}
  constraints:
    RMP: {file: fitted/constraint-RMP.yaml}
    BMP: {file: fitted/constraint-BMP.yaml}
    REL: {file: fitted/constraint-REL.yaml}
    BEL: {file: fitted/constraint-BEL.yaml}

controllers:
  # NL controllers bound each ratio on its own (options.bounds: named quantities <= value), the same
  # feasible set as the constraints g_g, kamm_*, G up to G's eps_G, without max/min (docs/vehicle.md)
  NL-1: {model: nonlinear, constraints: [nonlinear], target: nlp, starts: 1,
         options: {bounds: &ratios {q_gg_f: 1, q_gg_r: 1, q_kf: 1, q_kr: 1}}}
  NL-5: {model: nonlinear, constraints: [nonlinear], target: nlp, starts: 5, options: {bounds: *ratios}}
  # beyond the paper: the real-time iteration, one SQP step per control step
  NL-RTI: {model: nonlinear, constraints: [nonlinear], target: nlp, options: {method: rti, bounds: *ratios}}
  # hybrid controllers: MILP ones solved by the mode branch and bound (modebb) unless `solver:` names
  # highs, scip or gurobi; MIQCP ones by SCIP (docs/spec.md)
  R-RMP: {model: R, constraints: [RMP], target: milp}
  R-BMP: {model: R, constraints: [BMP], target: milp}
  R-REL: {model: R, constraints: [REL], target: miqcp, solver: scip}
  R-BEL: {model: R, constraints: [BEL], target: miqcp, solver: scip}
  S-RMP: {model: S, constraints: [RMP], target: milp}
  S-BMP: {model: S, constraints: [BMP], target: milp}
  S-REL: {model: S, constraints: [REL], target: miqcp, solver: scip}
  S-BEL: {model: S, constraints: [BEL], target: miqcp, solver: scip}
  T-RMP: {model: T, constraints: [RMP], target: milp}
  T-BMP: {model: T, constraints: [BMP], target: milp}
  T-REL: {model: T, constraints: [REL], target: miqcp, solver: scip}
  T-BEL: {model: T, constraints: [BEL], target: miqcp, solver: scip}
  C-RMP: {model: C, constraints: [RMP], target: milp}
  C-BMP: {model: C, constraints: [BMP], target: milp}
  U-RMP: {model: U, constraints: [RMP], target: milp}
  U-BMP: {model: U, constraints: [BMP], target: milp}
  V-RMP: {model: V, constraints: [RMP], target: milp}
  V-BMP: {model: V, constraints: [BMP], target: milp}
  V0-BMP: {model: V0, constraints: [BMP], target: milp}
  F-RMP: {model: F, constraints: [RMP], target: milp}
  F-BMP: {model: F, constraints: [BMP], target: milp}
  UF-BMP: {model: UF, constraints: [BMP], target: milp}
  UFG-BMP: {model: UFG, constraints: [BMP], target: milp}

mpc:
  horizon: 10
  weights:                      # Theta_x = 1/|state bound|, inputs not penalized
    states: {vx: 0.02, vy: 0.1, r: 1.6666666667}
    inputs: {Fxf: 0.0, Fxr: 0.0, delta: 0.0}
  reference: {csv: maneuvers/maneuver-2.csv}
  steps: 40
