# Rotor data for rotorabs, HART I 40 % Mach-scaled model of the BO-105 hingeless rotor (airfoil NACA 23012 mod), Byers 2006 Appendix C.3, Tables C-4 to C-7.
# Generated once from the thesis text; edit by hand only with a source.
name: hart1
description: HART I 40 % Mach-scaled model of the BO-105 hingeless rotor (airfoil NACA 23012 mod), Byers 2006 Appendix
  C.3, Tables C-4 to C-7
parameters:
  n_blades:
    value: 4
    units: '1'
    source: Byers 2006 Table C-4
  radius_scaling_factor:
    value: 2.46
    units: '1'
    source: Byers 2006 Table C-4
  chord_scaling_factor:
    value: 2.23
    units: '1'
    source: Byers 2006 Table C-4
  rotor_speed:
    value: 109.0
    units: rad/s
    source: Byers 2006 Table C-4 (nominal speed)
  radius:
    value: 2.0
    units: m
    source: Byers 2006 Table C-4
  pitch_arm_length:
    value: 0.06
    units: m
    source: Byers 2006 Table C-4
  pitch_bearing_radius:
    value: 0.08
    units: m
    source: Byers 2006 Table C-4
  blade_bolt_radius:
    value: 0.15
    units: m
    source: Byers 2006 Table C-4 (r_H)
  root_cutout:
    value: 0.44
    units: m
    source: Byers 2006 Table C-4 (r_a, aerodynamic root cut-out)
  zero_twist_radius:
    value: 1.5
    units: m
    source: Byers 2006 Table C-4 (r_tw)
  chord:
    value: 0.12
    units: m
    source: Byers 2006 Table C-4
  tab_length:
    value: 0.01
    units: m
    source: Byers 2006 Table C-4
  tab_thickness:
    value: 0.0
    units: m
    source: Byers 2006 Table C-4
  blade_area:
    value: 0.97
    units: m^2
    source: Byers 2006 Table C-4
  rotor_area:
    value: 12.57
    units: m^2
    source: Byers 2006 Table C-4
  solidity:
    value: 0.08
    units: '1'
    source: Byers 2006 Table C-4
  linear_twist:
    value: -8.0
    units: deg/R
    source: Byers 2006 Table C-4
  precone:
    value: 0.0
    units: deg
    source: Byers 2006 Table C-4
  blade_mass:
    value: 2.24
    units: kg
    source: Byers 2006 Table C-4
  lock_number:
    value: 8.06
    units: '1'
    source: Byers 2006 Table C-4
  structural_root:
    value: 0.0
    units: '1'
    source: 'assumption: the beam is cantilevered at r/R = 0, the first station of Tables C-5/C-6 (the thesis gives
      properties from r/R = 0 and removes the root node''s dofs, Section 5.5); the hub/flexure region r/R < 0.25
      is represented by its tabulated (softer lag) properties, no separate hinge or flexure element (the hingeless
      model of Byers 2006 Section 5.8.2.1)'
  collective_eigen:
    value: 6.0
    units: deg
    source: 'assumption: modes computed at the baseline trim collective theta_75 of Byers 2006 Table 5-4 (UMARC-style
      free vibration about the trimmed pitch)'
tables:
  structural_1:
    source: Byers 2006 Table C-5 (column meanings Table C-7)
    columns:
    - r_over_R
    - twist_deg
    - mass_kg_per_m
    - cg_offset_over_R
    - tension_center_offset_over_R
    - polar_gyration_radius_sq_over_R2
    - chord_over_R
    units:
      r_over_R: '1'
      twist_deg: deg
      mass_kg_per_m: kg/m
      cg_offset_over_R: '1'
      tension_center_offset_over_R: '1'
      polar_gyration_radius_sq_over_R2: '1'
      chord_over_R: '1'
    rows:
    - [0.0, 4.2, 3.0, 0.0, 0.0, 8.0e-06, 0.03]
    - [0.08005, 4.2, 3.0, 0.0, 0.0, 8.0e-06, 0.03]
    - [0.0958, 4.2, 1.57, 0.0, 0.0, 2.45e-05, 0.03]
    - [0.117, 4.2, 1.62, -0.0005, 0.0, 6.05e-05, 0.03]
    - [0.13833, 4.2, 1.71, -0.0006, 0.0, 0.000117, 0.03]
    - [0.1596, 4.2, 1.7, -0.001, 0.0, 0.000162, 0.03]
    - [0.18088, 4.2, 1.63, -0.0012, 0.0, 0.000162, 0.03]
    - [0.20215, 4.2, 1.51, 0.002, 0.0, 0.000162, 0.03]
    - [0.2164, 4.2, 1.33, 0.0, 0.0, 0.000162, 0.0605]
    - [0.24833, 3.995, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.30858, 3.535, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.37243, 3.025, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.43628, 2.515, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.50013, 2.005, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.56398, 1.495, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.62783, 0.985, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.69168, 0.475, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.75553, -0.035, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.81938, -0.545, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [0.88323, -1.055, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
    - [1.0, -2.0, 0.95, 0.00275, 0.0, 1.71e-05, 0.0605]
  structural_2:
    source: Byers 2006 Table C-6 (column meanings Table C-7)
    columns:
    - r_over_R
    - pitch_axis_offset_over_R
    - EI_flap_N_m2
    - EI_lag_N_m2
    - pitch_inertia_kg_m2_per_m
    - GJ_N_m2
    units:
      r_over_R: '1'
      pitch_axis_offset_over_R: '1'
      EI_flap_N_m2: N m^2
      EI_lag_N_m2: N m^2
      pitch_inertia_kg_m2_per_m: kg m^2/m
      GJ_N_m2: N m^2
    rows:
    - [0.0, 0.0, 685.0, 2400.0, 0.00048, 295.0]
    - [0.08005, 0.0, 685.0, 2400.0, 0.00048, 295.0]
    - [0.0958, 0.0036, 685.0, 2400.0, 0.000404, 295.0]
    - [0.117, 0.0016, 685.0, 3900.0, 0.000605, 345.0]
    - [0.13833, 0.0, 665.0, 4600.0, 0.001679, 395.0]
    - [0.1596, -0.0016, 525.0, 5400.0, 0.00119, 315.0]
    - [0.18088, -0.0021, 535.0, 5400.0, 0.001142, 225.0]
    - [0.20215, -0.0026, 355.0, 4700.0, 0.001589, 225.0]
    - [0.2164, 0.0026, 355.0, 4700.0, 0.001246, 225.0]
    - [0.24833, 0.0026, 235.0, 6900.0, 0.000672, 115.0]
    - [0.30858, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.37243, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.43628, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.50013, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.56398, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.62783, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.69168, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.75553, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.81938, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [0.88323, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
    - [1.0, 0.0026, 225.0, 6900.0, 0.000672, 115.0]
notes:
- Tables C-5 and C-6 parsed once from the thesis text (thesis/byers-2006-thesis.txt, Appendix C.3); every row kept.
- Properties are interpolated linearly between stations along the span.
- EIZZ is the flap and EIXX the lag stiffness (Table C-6 headings FLAP / LAG).
- 'The flap-lag beam neglects torsion: XI, XC, KP2, e0, ITHETA and GJ are recorded but unused by the structural
  model.'
- Reference mass per length m0 = 3 I_b / R^3 with I_b = int_0^R m r^2 dr (Byers 2006 Eq. E.1).
- 'structural_1 (Byers 2006 Table C-5) columns: twist_deg = TWISTI, blade twist relative to 75 % radius; mass_kg_per_m
  = MASS, blade mass distribution; cg_offset_over_R = XI, offset of centre of gravity aft of elastic axis; tension_center_offset_over_R
  = XC, offset of tension centre aft of elastic axis; polar_gyration_radius_sq_over_R2 = KP2, polar radius of gyration
  about elastic axis (area moment of inertia); chord_over_R = chord length.'
- 'structural_2 (Byers 2006 Table C-6) columns: pitch_axis_offset_over_R = e0, offset of pitch axis aft of elastic
  axis; EI_flap_N_m2 = EIZZ, flapwise bending stiffness; EI_lag_N_m2 = EIXX, lagwise bending stiffness; pitch_inertia_kg_m2_per_m
  = ITHETA, pitch mass moment of inertia about elastic axis per length; GJ_N_m2 = GJ, torsional stiffness.'
