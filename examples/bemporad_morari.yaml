mmps: 1
name: bemporad_morari
description: >
  The piecewise-affine system of Bemporad & Morari (1999), "Control of systems integrating logic,
  dynamics, and constraints", Automatica 35(3): x+ = 0.8 [cos a, -sin a; sin a, cos a] x + [0; 1] u
  with a = pi/3 if x1 >= 0 and a = -pi/3 otherwise, |u| <= 1, x in [-10, 10]^2.
  With c = 0.8 cos(pi/3) = 0.4 and s = 0.8 sin(pi/3) = 0.6928 the two rows are
  x1+ = c x1 - s sign(x1) x2 and x2+ = s sign(x1) x1 + c x2 + u = s |x1| + c x2 + u (sign(0) = +1).
  Row 2 is continuous and exactly MMPS (s |x1|). Row 1 is discontinuous across x1 = 0 (a jump of
  2 s x2) unless x2 = 0, and an MMPS function is continuous, so no MMPS function equals it. The
  hybrid model MMPS writes x1+ = h-(x) + max(-w, min(w, h+(x) - h-(x))), with h+ = c x1 - s x2,
  h- = c x1 + s x2 the two affine pieces and w = D min(1, max(0, (x1 + eps)/eps)) a ramp from 0 at
  x1 = -eps to D = 2 s max|x2| at x1 = 0. It equals the PWA map exactly on the box wherever x1 >= 0
  or x1 <= -eps, and inside the band -eps < x1 < 0 it is a continuous interpolation lying between the
  two pieces (a convex combination of h- and h+). eps = 0.01.

states:
  x1: {bounds: [-xmax, xmax]}
  x2: {bounds: [-xmax, xmax]}
inputs:
  u: {bounds: [-1, 1]}

parameters:
  rho: 0.8
  alpha: "pi/3"
  c: "rho*cos(alpha)"          # 0.4
  s: "rho*sin(alpha)"          # 0.69282...
  xmax: 10                     # the state bounds |x1|, |x2| <= xmax
  eps: 0.01                    # width of the interpolation band -eps < x1 < 0
  D: "2*s*xmax"                # the largest jump |h+ - h-| = 2 s |x2| over the box

definitions:
  w: "D*min(1, max(0, (x1 + eps)/eps))"

model:                         # the true PWA system (discontinuous: not MMPS, so no `exact` model)
  kind: discrete
  equations:
    x1: "where(x1 >= 0, c*x1 - s*x2, c*x1 + s*x2)"
    x2: "where(x1 >= 0, s*x1 + c*x2, -s*x1 + c*x2) + u"

outputs:
  norm1: "abs(x1) + abs(x2)"

hybrid:
  models:
    MMPS:
      outputs:
        x1: "c*x1 + s*x2 + max(-w, min(w, -2*s*x2))"
        x2: "s*abs(x1) + c*x2 + u"
  constraints:
    box:                       # the state box as a union-of-polytopes function: max(|x1|, |x2|)/10 in [0, 1]
      mmps: "max(abs(x1), abs(x2))/xmax"
      lo: 0
      hi: 1
    disc:                      # a disc of radius 10 around the origin in (x1, x2)
      variables: [x1, x2]
      ellipsoids:
        - {center: [0, 0], Q: [[0.01, 0], [0, 0.01]]}

controllers:
  MMPS-box: {model: MMPS, constraints: [box], target: milp}
  MMPS-disc: {model: MMPS, constraints: [disc], target: miqcp, solver: scip}
  NL-1: {model: nonlinear, constraints: [], target: nlp, starts: 1}

mpc:
  horizon: 3
  weights:
    states: {x1: 1.0, x2: 1.0}
    inputs: {u: 0.1}
  reference: {x1: 0.0, x2: 0.0}
  initial_state: {x1: 1.0, x2: 1.0}
  steps: 20
