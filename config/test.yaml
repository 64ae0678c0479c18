# Overlay for the tests: coarse grids and a few figures per family, merged onto config/config.yaml
# (snakemake --configfile config/test.yaml). Only what differs from the default is stated; a list
# replaces the default's list, a mapping is merged key by key.

figure_files:
  formats: [png, pdf]         # both writers are exercised

s2:
  grid:
    a: [0.3, 0.7]
    zeta_a: [0.3, 0.7]
    alpha_m: [0.01, 0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 21}
  frf:
    frequency: {start: 0.0, stop: 2.0, num: 201}
  figures:
    s2_modal: ["2-4"]
    s2_amplitude: ["2-16"]

s4:
  grid:
    a: [0.3, 0.7]
    zeta_a: [0.3]
    alpha_m: [0.01, 0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 21}
  sensitivity:
    e: [0.0, 0.05]
    c_a: [0.0, 0.04]
    a: [0.3, 0.7]
    alpha_f: {start: 0.5, stop: 1.5, num: 21}
  identification:
    candidates: [e]
    n_alpha_f: 201
    n_starts: 2
  figures:
    s4_damping: ["4-3"]
    s4_amplitude: ["4-17"]

s3:
  rpm: {start: 500.0, stop: 1000.0, num: 81}
  grid:
    a: [0.3]
    zeta_a: [0.5]
    alpha_m: [0.01]
  sensitivity_factors: [0.9, 1.1]
  figures:
    s3_ground_resonance: ["3-3", "3-13"]

s5:
  table_5_5: {n_elements: 8}
  table_5_3_elastic:
    a: [0.3, 0.7]
    zeta_a: [0.3]
    alpha_m: [0.01, 0.05]
    n_elements: 4
  table_5_6: {alpha_m: [0.01, 0.05], n_elements: 8}
  fig_5_5: {n_points: 21, n_elements: 8}
  root_offset_sensitivity: {root_offsets: [0.0, 0.05], n_elements: 4}
  response:
    bo105_trim: {n_elements: 4, n_modes: 6, n_harmonics: 3}
    hart1_trim: {n_elements: 8, n_modes: 6, n_harmonics: 3}
    trim_identification: {n_grid: 4, n_starts: 1, profile_points: 0}
    bo105_sweep:              # the percentages need an inboard case and a = 0.7, zeta_a = 0.3, alpha_m = 0.05
      a: [0.3, 0.7]
      zeta_a: [0.3]
      alpha_m: [0.05]
      n_elements: 4
      n_modes: 6
      n_harmonics: 3
      n_psi: 24
      n_r: 11
    hart1_sweep: {alpha_m: [0.05], n_elements: 8, n_modes: 6, n_harmonics: 3}
    waterbed: {n_frequency: 251, n_fine: 81, n_elements: 4}
  figures:                    # the (a, zeta_a) = (0.7, 0.3) and HART I figure of every view
    s5_tip: ["5-8", "5-114"]
    s5_absorber: ["5-17", "5-115"]
    s5_root: ["5-26", "5-35", "5-44", "5-53", "5-62", "5-116", "5-117", "5-118", "5-119", "5-120"]
    s5_spanwise: ["5-71", "5-80", "5-89", "5-121", "5-122", "5-123"]
    s5_hub: ["5-98", "5-107", "5-124", "5-125"]
    sd_frf: ["D-1"]

se:
  table_e_1: {n_elements: 8}
  response: {n_elements: 8, n_psi: 25, n_r: 21}
  comparison: {n_elements: 4}
  figures:
    se_response: ["E-7"]

s6:
  fluid_elastic:
    a: [0.5]
    mu_t: {start: 0.001, stop: 1.0, num: 7, spacing: log}
    G: {start: 1.0, stop: 50.0, num: 9}
  nonlinear_spring: {t_end: 6.0}

s7:
  power_map:
    a: [0.7]
    zeta_a: [0.3]
    alpha_m: [0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 11}

beyond:
  hammond:
    rotor_speed: {start: 10.0, stop: 40.0, num: 61}
    hill_every: 10
  harvesting:
    damping_sweep:
      load_resistance: {start: 0.1, stop: 1.0e+5, num: 41, spacing: log}
      force_constant: [20.0, 50.0]
  articulated:
    map: {rotor_speed: {start: 5.0, stop: 40.0, num: 15}, mass_ratio: [0.05, 0.2], station: [0.5, 2.0]}
    minimum_mass:
      rotor_speed: {start: 5.0, stop: 40.0, num: 15}
      mass_ratio: [0.05, 0.2]
      station: [0.5, 2.0]
      damping_ratio: [1.0, 5.0]
      divergence_ratio: [1.25]
      bisection_steps: 0
  design:
    reference: {restarts: 1}
    fronts: {stroke_limits: [0.02], alpha_m_limits: [0.05], n_sample_log2: 6}
    ground_resonance: {rpm: {start: 620.0, stop: 870.0, num: 3}, alpha_m_limits: [0.05]}
    elastic: {alpha_m_limits: [0.03], n_elements: 4}
    response: {n_psi: 36, popsize: 2, maxiter: 1}
    response_front: {hub_load_limits: [150.0, 170.0], popsize: 2, maxiter: 1}
  failures:
    stability: {rpm: {start: 600.0, stop: 900.0, num: 7}, a: [0.7], zeta_a: [0.3], alpha_m: [0.05]}
    spread: {rpm: {start: 700.0, stop: 800.0, num: 3}, sigmas: [0.0, 0.1], n_samples: 4}
  vibration: {a: [0.7], n_alpha_f: 3, n_psi: 36}
  spinup: {ramp_times: [10.0]}
