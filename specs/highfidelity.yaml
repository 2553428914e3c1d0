mmps: 1
name: vehicle-high-fidelity
description: >
  The higher-fidelity plant beside specs/vehicle.yaml (no controller predicts with it): a double-track
  model with longitudinal and lateral load transfer (CoG height), a combined-slip Magic Formula tire
  whose peak follows the road friction mu0, a steering-rate limit and first-order lags on steering
  and axle forces. The states vx, vy, r and the inputs (commands) Fxf, Fxr, delta carry the vehicle
  spec's names; the other states are the plant's own. Values the paper does not give are typical
  for a large sedan (docs/vehicle.md, "Higher-fidelity plant").

states:
  vx: {bounds: [1, 60], unit: m/s, description: longitudinal velocity}
  vy: {bounds: [-20, 20], unit: m/s, description: lateral velocity}
  r: {bounds: [-2, 2], unit: rad/s, description: yaw rate}
  delta_act: {bounds: [-0.6, 0.6], unit: rad, description: road-wheel steering angle (actuator state)}
  Fxf_act: {bounds: [-6000, 6000], unit: N, description: front axle longitudinal force demand after its lag}
  Fxr_act: {bounds: [-6000, 6000], unit: N, description: rear axle longitudinal force demand after its lag}
  ax_lt: {bounds: [-30, 30], unit: m/s^2, description: longitudinal acceleration seen by the load transfer}
  ay_lt: {bounds: [-30, 30], unit: m/s^2, description: lateral acceleration seen by the load transfer}
inputs:
  Fxf: {bounds: [-5000, 0], unit: N, description: commanded front axle force}
  Fxr: {bounds: [-5000, 5000], unit: N, description: commanded rear axle force}
  delta: {bounds: [-0.5, 0.5], unit: rad, description: commanded road-wheel steering angle}

parameters:
  # the vehicle spec's values (paper, Table IV)
  m: {value: 1970, description: "mass [kg]"}
  Izz: {value: 3498, description: "yaw inertia [kg m^2]"}
  lf: {value: 1.4778, description: "CoG to front axle [m]"}
  lr: {value: 1.4102, description: "CoG to rear axle [m]"}
  C_alpha_f: {value: 126784, description: "front axle cornering stiffness at static load [N/rad]"}
  C_alpha_r: {value: 213983, description: "rear axle cornering stiffness at static load [N/rad]"}
  mu0: {value: 1.076, description: road friction; the tire's peak is mu0 times the load}
  g: {value: 9.81, description: "gravity [m/s^2]"}
  # typical large sedan (ours, docs/vehicle.md)
  tf: {value: 1.62, description: "front track width [m]"}
  tr: {value: 1.64, description: "rear track width [m]"}
  h: {value: 0.55, description: "CoG height [m]"}
  tau_lt: {value: 0.05, description: "lag of the load transfer behind the accelerations (body roll/pitch) [s]"}
  tau_delta: {value: 0.05, description: "steering actuator time constant [s]"}
  rate_delta: {value: 1.0, description: "steering rate limit at the road wheels [rad/s]"}
  tau_F: {value: 0.08, description: "axle force (brake / drive torque) time constant [s]"}
  C_mf: {value: 1.5, description: "Magic Formula shape factor C of the combined-slip curve"}
  E_mf: {value: -0.5, description: "Magic Formula curvature E (peak at 2.2 times the linear slip)"}
  px: {value: 1.05, description: "longitudinal peak over mu0 (friction ellipse semi-axis)"}
  py: {value: 1.0, description: "lateral peak over mu0 (friction ellipse semi-axis)"}
  eps_s: {value: 1.0e-6, description: "guard of the combined slip magnitude at zero slip"}

definitions:
  L: "lf + lr"
  # normal loads: static, minus longitudinal transfer (front), lateral transfer by the static split
  Fz0f: "m*g*lr/(2*L)"
  Fz0r: "m*g*lf/(2*L)"
  dFx: "m*ax_lt*h/(2*L)"
  dFyf: "m*ay_lt*h*lr/(L*tf)"
  dFyr: "m*ay_lt*h*lf/(L*tr)"
  Fz_fl: "max(Fz0f - dFx - dFyf, 0)"
  Fz_fr: "max(Fz0f - dFx + dFyf, 0)"
  Fz_rl: "max(Fz0r + dFx - dFyr, 0)"
  Fz_rr: "max(Fz0r + dFx + dFyr, 0)"
  # slip angles per wheel (left wheels at y = +t/2), front wheels steered by the actuator angle
  a_fl: "delta_act - atan((vy + lf*r)/(vx - tf/2*r))"
  a_fr: "delta_act - atan((vy + lf*r)/(vx + tf/2*r))"
  a_rl: "-atan((vy - lr*r)/(vx - tr/2*r))"
  a_rr: "-atan((vy - lr*r)/(vx + tr/2*r))"
  # lateral stiffness per wheel, degressive in the load (Pacejka's sin(2 atan)), = C_alpha/2 at static load
  Ky_fl: "C_alpha_f/2*sin(2*atan(Fz_fl/(2*Fz0f)))/sin(2*atan(0.5))"
  Ky_fr: "C_alpha_f/2*sin(2*atan(Fz_fr/(2*Fz0f)))/sin(2*atan(0.5))"
  Ky_rl: "C_alpha_r/2*sin(2*atan(Fz_rl/(2*Fz0r)))/sin(2*atan(0.5))"
  Ky_rr: "C_alpha_r/2*sin(2*atan(Fz_rr/(2*Fz0r)))/sin(2*atan(0.5))"
  # combined slip normalized by the peak (s = 1 where the linear force would reach the ellipse); the
  # longitudinal part is the axle's force demand shared equally by its wheels (force in, as the vehicle spec)
  sx_fl: "Fxf_act/2/(px*mu0*Fz_fl + 1e-6)"
  sx_fr: "Fxf_act/2/(px*mu0*Fz_fr + 1e-6)"
  sx_rl: "Fxr_act/2/(px*mu0*Fz_rl + 1e-6)"
  sx_rr: "Fxr_act/2/(px*mu0*Fz_rr + 1e-6)"
  sy_fl: "Ky_fl*a_fl/(py*mu0*Fz_fl + 1e-6)"
  sy_fr: "Ky_fr*a_fr/(py*mu0*Fz_fr + 1e-6)"
  sy_rl: "Ky_rl*a_rl/(py*mu0*Fz_rl + 1e-6)"
  sy_rr: "Ky_rr*a_rr/(py*mu0*Fz_rr + 1e-6)"
  s_fl: "sqrt(sx_fl**2 + sy_fl**2 + eps_s**2)"
  s_fr: "sqrt(sx_fr**2 + sy_fr**2 + eps_s**2)"
  s_rl: "sqrt(sx_rl**2 + sy_rl**2 + eps_s**2)"
  s_rr: "sqrt(sx_rr**2 + sy_rr**2 + eps_s**2)"
  # Magic Formula of the combined slip, slope 1 at 0 (B = 1/C), divided by s: the force ratio
  q_fl: "sin(C_mf*atan(s_fl/C_mf - E_mf*(s_fl/C_mf - atan(s_fl/C_mf))))/s_fl"
  q_fr: "sin(C_mf*atan(s_fr/C_mf - E_mf*(s_fr/C_mf - atan(s_fr/C_mf))))/s_fr"
  q_rl: "sin(C_mf*atan(s_rl/C_mf - E_mf*(s_rl/C_mf - atan(s_rl/C_mf))))/s_rl"
  q_rr: "sin(C_mf*atan(s_rr/C_mf - E_mf*(s_rr/C_mf - atan(s_rr/C_mf))))/s_rr"
  # tire forces in the wheel frames
  Fx_fl: "px*mu0*Fz_fl*sx_fl*q_fl"
  Fx_fr: "px*mu0*Fz_fr*sx_fr*q_fr"
  Fx_rl: "px*mu0*Fz_rl*sx_rl*q_rl"
  Fx_rr: "px*mu0*Fz_rr*sx_rr*q_rr"
  Fy_fl: "py*mu0*Fz_fl*sy_fl*q_fl"
  Fy_fr: "py*mu0*Fz_fr*sy_fr*q_fr"
  Fy_rl: "py*mu0*Fz_rl*sy_rl*q_rl"
  Fy_rr: "py*mu0*Fz_rr*sy_rr*q_rr"
  # axle forces in the body frame
  FXf: "(Fx_fl + Fx_fr)*cos(delta_act) - (Fy_fl + Fy_fr)*sin(delta_act)"
  FYf: "(Fx_fl + Fx_fr)*sin(delta_act) + (Fy_fl + Fy_fr)*cos(delta_act)"
  FXr: "Fx_rl + Fx_rr"
  FYr: "Fy_rl + Fy_rr"
  # yaw moment: lateral forces at +-lf/lr, longitudinal forces at their wheels' y
  Mz: "lf*FYf - lr*FYr + tf/2*((Fx_fr - Fx_fl)*cos(delta_act) + (Fy_fl - Fy_fr)*sin(delta_act)) + tr/2*(Fx_rr - Fx_rl)"
  ax: "(FXf + FXr)/m"
  ay: "(FYf + FYr)/m"
  # actuators: steering lag with a rate limit, first-order force lags
  ddelta: "min(max((delta - delta_act)/tau_delta, -rate_delta), rate_delta)"

model:
  kind: continuous
  sample_time: 0.05
  substeps: 10
  equations:
    vx: "ax + vy*r"
    vy: "ay - vx*r"
    r: "Mz/Izz"
    delta_act: "ddelta"
    Fxf_act: "(Fxf - Fxf_act)/tau_F"
    Fxr_act: "(Fxr - Fxr_act)/tau_F"
    ax_lt: "(ax - ax_lt)/tau_lt"
    ay_lt: "(ay - ay_lt)/tau_lt"

constraints:
  # the paper's constraints on the true accelerations and axle forces (ratios; 1 = on the boundary)
  g_g: {expr: "(ax**2 + ay**2)/(mu0*g)**2", lo: 0, hi: 1}
  kamm_front: {expr: "(FXf**2 + FYf**2)/(mu0*(Fz_fl + Fz_fr))**2", lo: 0, hi: 1}
  kamm_rear: {expr: "(FXr**2 + FYr**2)/(mu0*(Fz_rl + Fz_rr))**2", lo: 0, hi: 1}

outputs:
  gg_ratio: "sqrt((ax**2 + ay**2)/(mu0*g)**2)"
  a_x: "ax"
  a_y: "ay"
  F_Xf: "FXf"
  F_Yf: "FYf"
  F_Xr: "FXr"
  F_Yr: "FYr"
  Fz_front: "Fz_fl + Fz_fr"
  Fz_rear: "Fz_rl + Fz_rr"
  Fzfl: "Fz_fl"
  Fzfr: "Fz_fr"
  Fzrl: "Fz_rl"
  Fzrr: "Fz_rr"
  beta: "atan(vy/vx)"
