# The sphere of NASA's NESC atmospheric check cases 6-10 (NASA/TM-2015-218675), defined entirely by this file.
name: nesc_sphere
description: "NESC check-case sphere: 1 slug, CD 0.1, over the rotating WGS-84 Earth (J2) in the 1976 standard atmosphere"
provenance: "NESC 6-DoF check cases 6-10 as the simupy-flight case scripts set them (github.com/nasa/simupy-flight, nesc_test_cases/nesc_case06.py ... nesc_case10.py): mass 1 slug, Ixx = Iyy = Izz = 3.6 slug ft^2, products 0, reference area 0.1963495 ft^2, reference lengths 1 ft, CG = moment reference centre, drag coefficient 0.1 and no other aerodynamics; J2 gravitation, WGS-84 rotating Earth, 1976 U.S. Standard Atmosphere."
geometry:
  provenance: "S_A = 0.1963495 ft^2 (a 0.5 ft diameter), b = c = 1 ft; the ARC is at the CG."
  s_ft2: 0.1963495
  b_ft: 1.0
  cbar_ft: 1.0
  arc_bs_in: 0.0
  arc_bl_in: 0.0
  arc_wl_in: 0.0
  lemac_bs_in: 0.0
aero:
  model: data_defined
  provenance: "CD_b = 0.1 (constant drag along the relative wind), no lift, side force or moments: the case scripts' get_constant_aero(CD_b=0.1)."
  coefficients:
    CD_0: 0.1
mass:
  provenance: "m = 1 slug stored as its weight m g0 with g0 = 9.80665 m/s^2 = 32.174049 ft/s^2 (the Earth's g0 below converts it back); I = 3.6 slug ft^2 about each axis."
  mass_sets:
    default: {weight_lbf: 32.174049, xcg_pmac: 0.0, ycg_bl_in: 0.0, zcg_wl_in: 0.0,
              ixx_slugft2: 3.6, iyy_slugft2: 3.6, izz_slugft2: 3.6, ixz_slugft2: 0.0}
earth:
  provenance: "The NESC cases' Earth: WGS-84 (NIMA TR8350.2) rotating, J2 gravitation; the 1976 U.S. Standard Atmosphere at geometric height."
  kind: wgs84
  rotating: true
  g0_fps2: 32.174049
  atmosphere: us1976
