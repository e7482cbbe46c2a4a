# The rocket paper's trim controls (eqs. 20-21) as trim parameters: the inverse of the fin mixing of figure 2.
provenance: "State-space paper, eqs. (20)-(21) and figure 2: elevator delta_e (= delta_eta, effective pitch deflection) moves the pitch pair fins 1 and 3 together; rudder delta_r (= delta_zeta, effective yaw deflection) the yaw pair fins 2 and 4 together; aileron delta_a (effective roll deflection) all four differentially; thrust tau is the motor's thrust command (percent of reference thrust). With the mixing rows of config/rocket/aero.yaml each parameter produces exactly its own effective deflection and none of the others (checked by tests/test_rocket.py)."
notes:
  names: "The core's four trim-parameter names carry the paper's controls: longitudinal = delta_e (eta), lateral = delta_a (xi), directional = delta_r (zeta), thrust = tau."
parameters:
  longitudinal:
    description: "elevator delta_e: fins 1 and 3 together (deg)"
    unit: deg
    reference: zero
    inputs: {fin1: 1.0, fin3: 1.0}
  lateral:
    description: "aileron delta_a: differential fin deflection for roll (deg)"
    unit: deg
    reference: zero
    inputs: {fin1: 1.0, fin2: 1.0, fin3: -1.0, fin4: -1.0}
  directional:
    description: "rudder delta_r: fins 2 and 4 together (deg)"
    unit: deg
    reference: zero
    inputs: {fin2: 1.0, fin4: 1.0}
  thrust:
    description: "thrust command tau (% of reference thrust)"
    unit: "%"
    reference: zero
    inputs: {TAU: 1.0}
