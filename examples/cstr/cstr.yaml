mmps: 1
name: cstr
description: >
  Exothermic continuously stirred tank reactor (A -> B, first order, Arrhenius rate; the Seborg et al.
  textbook reactor). Task: leave the stable low-conversion steady state (C = 0.877 mol/L, T = 324.5 K
  at Tc = 300 K) for the open-loop UNSTABLE middle steady state (C = 0.5 mol/L, T = 350 K) and hold
  it, with the coolant temperature limited to [285, 315] K and the reaction rate limited to
  0.55 mol/(L min). Hybrid controllers use an MMPS model and a rate constraint fitted by `mmps fit`.

states:
  C: {bounds: [0.0, 1.0], unit: mol/L, description: concentration of A}
  T: {bounds: [300.0, 380.0], unit: K, description: reactor temperature}
inputs:
  Tc: {bounds: [285.0, 315.0], unit: K, description: coolant temperature (actuator limit)}

parameters:
  q: 100.0          # feed flow, L/min
  V: 100.0          # volume, L
  Cf: 1.0           # feed concentration, mol/L
  Tf: 350.0         # feed temperature, K
  k0: 7.2e10        # pre-exponential factor, 1/min
  EoverR: 8750.0    # activation energy / R, K
  dH: -5.0e4        # reaction enthalpy, J/mol
  rho: 1000.0       # density, g/L
  Cp: 0.239         # heat capacity, J/(g K)
  UA: 5.0e4         # heat transfer, J/(min K)
  r_max: 0.55       # largest allowed reaction rate, mol/(L min)

definitions:
  rate: "k0*exp(-EoverR/T)*C"

model:
  kind: continuous
  sample_time: 0.05       # min
  substeps: 5
  equations:
    C: "q/V*(Cf - C) - rate"
    T: "q/V*(Tf - T) - dH/(rho*Cp)*rate + UA/(V*rho*Cp)*(Tc - T)"

constraints:
  G: {expr: "rate/r_max", lo: 0, hi: 1, description: reaction rate within the cooling capacity}

outputs:
  rate_out: "rate"

hybrid:
  models:
    T: {file: fitted/model-T.yaml}
  constraints:
    RMP: {file: fitted/constraint-RMP.yaml}
    BMP: {file: fitted/constraint-BMP.yaml}

controllers:
  T-RMP: {model: T, constraints: [RMP], target: milp}
  T-BMP: {model: T, constraints: [BMP], target: milp}
  NL-1: {model: nonlinear, constraints: [nonlinear], target: nlp, starts: 1}

mpc:
  horizon: 10
  weights:
    states: {C: 1.0, T: 0.0125}   # 1 / range: C in [0, 1] mol/L, T in [300, 380] K
    inputs: {Tc: 0.0}
  reference: {csv: reference.csv}
  initial_state: {C: 0.8773, T: 324.48}
