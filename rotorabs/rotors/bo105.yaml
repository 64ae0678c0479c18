# Rotor data for rotorabs, Full-scale BO-105-type hingeless rotor and fuselage, uniform blade, Byers 2006 Appendix C.2, Tables C-2 and C-3.
# Generated once from the thesis text; edit by hand only with a source.
name: bo105
description: Full-scale BO-105-type hingeless rotor and fuselage, uniform blade, Byers 2006 Appendix C.2, Tables
  C-2 and C-3
parameters:
  n_blades:
    value: 4
    units: '1'
    source: Byers 2006 Table C-2
  lock_number:
    value: 6.34
    units: '1'
    source: Byers 2006 Table C-2
  solidity:
    value: 0.1
    units: '1'
    source: Byers 2006 Table C-2
  rotor_speed:
    value: 40.12
    units: rad/s
    source: Byers 2006 Table C-2
  radius:
    value: 16.2
    units: ft
    source: Byers 2006 Table C-2
  chord_over_R:
    value: 0.08
    units: '1'
    source: Byers 2006 Table C-2
  mass_per_length:
    value: 0.135
    units: slug/ft
    source: Byers 2006 Table C-2 (m0, uniform)
  EI_flap_nondim:
    value: 0.008345
    units: '1'
    source: Byers 2006 Table C-2 (EI_y / (m0 Omega^2 R^4), uniform)
  EI_lag_nondim:
    value: 0.023198
    units: '1'
    source: Byers 2006 Table C-2 (EI_z / (m0 Omega^2 R^4), uniform)
  lift_curve_slope:
    value: 5.73
    units: 1/rad
    source: Byers 2006 Table C-2
  cd0:
    value: 0.0095
    units: '1'
    source: Byers 2006 Table C-2 (skin friction drag coefficient)
  cd2:
    value: 0.2
    units: '1'
    source: Byers 2006 Table C-2 (induced drag coefficient)
  tail_n_blades:
    value: 4
    units: '1'
    source: Byers 2006 Table C-3
  tail_radius:
    value: 3.24
    units: ft
    source: Byers 2006 Table C-3
  tail_solidity:
    value: 0.15
    units: '1'
    source: Byers 2006 Table C-3
  tail_speed_ratio:
    value: 5.0
    units: '1'
    source: Byers 2006 Table C-3 (Omega_tr = 5 Omega)
  tail_lift_curve_slope:
    value: 6.0
    units: 1/rad
    source: Byers 2006 Table C-3
  tail_x_over_R:
    value: 1.2
    units: '1'
    source: Byers 2006 Table C-3
  tail_z_over_R:
    value: 0.2
    units: '1'
    source: Byers 2006 Table C-3
  htail_area_over_disk:
    value: 0.011
    units: '1'
    source: Byers 2006 Table C-3 (S_ht / (pi R^2))
  htail_lift_curve_slope:
    value: 6.0
    units: 1/rad
    source: Byers 2006 Table C-3
  htail_x_over_R:
    value: 0.95
    units: '1'
    source: Byers 2006 Table C-3
  cg_x:
    value: 0.0
    units: '1'
    source: Byers 2006 Table C-3
  cg_y:
    value: 0.0
    units: '1'
    source: Byers 2006 Table C-3
  hub_height_over_R:
    value: 0.2
    units: '1'
    source: Byers 2006 Table C-3 (h / R)
  weight:
    value: 5800.0
    units: lbf
    source: Byers 2006 Table C-3 (net weight)
  structural_root:
    value: 0.0
    units: '1'
    source: 'assumption: uniform beam cantilevered at the rotation axis r/R = 0; Table C-2 gives only uniform properties
      scaled by m0 Omega^2 R^4 and no offset, the root node''s dofs are removed (Byers 2006 Section 5.5), as in
      the hub-centre rigid model of Chapter 2. The stated run keeps it; the reconciled scenario flies the root
      identified on the odd rows of the Table 5-3 rigid column, r0 = 0.0381 +- 0.0024 R (rotorabs.studies.identify_s5_root,
      config/scenarios/reconciled_bo105.yaml, docs/identification.md)'
  linear_twist:
    value: -8.0
    units: deg/R
    source: 'assumption: BO-105 linear twist -8 deg/R, as for its 40 % model, Byers 2006 Table C-4 (HART I linear
      twist); not stated in Table C-2'
  precone:
    value: 0.0
    units: deg
    source: 'assumption: Table C-2 gives no precone; 0 as for the HART I model (Table C-4)'
  root_cutout_over_R:
    value: 0.22
    units: '1'
    source: 'assumption: aerodynamic root cut-out 0.22 R, the HART I ratio r_a / R = 0.44 m / 2.0 m of Byers 2006
      Table C-4 for the Mach-scaled BO-105 model'
  collective_eigen:
    value: 9.7
    units: deg
    source: 'assumption: modes computed at the baseline trim collective theta_75 of Byers 2006 Table 5-2 (UMARC-style
      free vibration about the trimmed pitch)'
tables: {}
notes:
- 'Uniform blade: mass per length m0 and the nondimensional stiffnesses of Table C-2 hold from root to tip.'
- Quantities the thesis does not state are marked 'assumption' in their source, with the reference used.
