name: afdd
description: >-
  US Army AFDD small-scale hingeless rotor-body ground resonance model, configuration 1
  (Bousman 1980/1981), as used for the thesis' Chapter 3 ground resonance study (study S3).
  Rigid-blade idealisation: collocated flap and lag flexures at the offset e.
notes:
  - >-
    Table C-1 gives M_b = 209 g and I_beta = 17.3 g m^2; both cannot hold for a uniform
    blade from e to R (a uniform 209 g blade there has I_beta = M_b (R - e)^2 / 3 = 36.7 g m^2).
    The Lock number 7.37 is consistent with I_beta = 17.3 g m^2 at sea-level density.
  - >-
    Mass distribution chosen (rotorabs.models.ground_resonance): a uniform blade from the
    hinge to the tip carries I_beta = 17.3 g m^2 (mass 3 I_beta / (R - e)^2 = 98.5 g, first
    moment S_beta = 3 I_beta / (2 (R - e)), i.e. S* = S_beta (R - e) / I_beta = 1.5); the rest
    of M_b (110.5 g: flexure, root fittings) is lumped at the hinge, where it adds to the hub
    translation inertia but not to S_beta or I_beta. The model accepts other values of S* and
    of the blade mass for sensitivity studies.
  - >-
    Non-rotating flap and lag frequencies, lag structural damping and collective pitch are not
    in the thesis; the values below are the commonly quoted configuration-1 values (not checked
    against Bousman 1981, Table 1) and are assumptions.
  - >-
    Body frequencies and damping ratios are taken to refer to the body inertias of Table C-1
    alone (spring constant = inertia x (2 pi f)^2); the rotor adds its own inertia in the model.
parameters:
  n_blades: {value: 3, units: "1", source: "Byers 2006 Table C-1"}
  radius: {value: 0.811, units: m, source: "Byers 2006 Table C-1"}
  chord: {value: 0.0419, units: m, source: "Byers 2006 Table C-1"}
  hinge_offset: {value: 0.0851, units: m, source: "Byers 2006 Table C-1 (flexure offset e)"}
  blade_mass: {value: 0.209, units: kg, source: "Byers 2006 Table C-1"}
  flap_inertia: {value: 0.0173, units: kg m2, source: "Byers 2006 Table C-1 (about the flap hinge)"}
  lock_number: {value: 7.37, units: "1", source: "Byers 2006 Table C-1"}
  lift_curve_slope: {value: 5.73, units: 1/rad, source: "Byers 2006 Table C-1 (NACA 23012)"}
  profile_drag: {value: 0.0079, units: "1", source: "Byers 2006 Table C-1 (Cd0)"}
  rotor_speed_nominal: {value: 720.0, units: rpm, source: "Byers 2006 Table C-1"}
  hub_height: {value: 0.241, units: m, source: "Byers 2006 Table C-1 (rotor height above the body pivot h)"}
  body_pitch_inertia: {value: 0.633, units: kg m2, source: "Byers 2006 Table C-1"}
  body_roll_inertia: {value: 0.183, units: kg m2, source: "Byers 2006 Table C-1"}
  body_pitch_frequency: {value: 2.0, units: Hz, source: "Byers 2006 Table C-1"}
  body_pitch_damping: {value: 0.032, units: "1", source: "Byers 2006 Table C-1 (3.2 % critical)"}
  body_roll_frequency: {value: 4.0, units: Hz, source: "Byers 2006 Table C-1"}
  body_roll_damping: {value: 0.00929, units: "1", source: "Byers 2006 Table C-1 (0.929 % critical)"}
  flap_frequency_nonrotating: {value: 3.13, units: Hz, source: "assumption: commonly quoted value for Bousman 1981 configuration 1, not checked against the primary source (data note afdd-bousman-rotor.md)"}
  lag_frequency_nonrotating: {value: 6.70, units: Hz, source: "assumption: commonly quoted value for Bousman 1981 configuration 1, not checked against the primary source (data note afdd-bousman-rotor.md)"}
  lag_damping: {value: 0.0052, units: "1", source: "assumption: commonly quoted 0.52 % critical for Bousman 1981 configuration 1, referred to the non-rotating lag frequency (data note afdd-bousman-rotor.md)"}
  collective_pitch: {value: 0.0, units: rad, source: "assumption: configuration 1, 0 deg collective (data note afdd-bousman-rotor.md)"}
  precone: {value: 0.0, units: rad, source: "assumption: configuration 1 has no precone; with zero collective the coning beta_0 is taken as 0 (data note afdd-bousman-rotor.md)"}
  inflow_ratio: {value: 0.0, units: "1", source: "assumption: zero thrust at zero collective in hover / ground contact gives lambda = 0"}
