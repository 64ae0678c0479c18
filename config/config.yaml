# rotorabs study matrix: every value a job uses comes from here (validated against
# config/schema/config.schema.yaml on load). Thesis: L. K. Byers, PhD thesis, Penn State, 2006.
# Grids given as {start, stop, num} are evenly spaced, end points included.

thesis_claims: data/thesis_claims.csv   # the thesis' numbers with stable ids (copy of shared/claims.csv)
thesis_captions: data/thesis_captions.csv   # the thesis' figure and table captions (for the report)

rotors:             # rotor data files (every value with its source); point one at your own file to change a rotor
  afdd: rotorabs/rotors/afdd.yaml     # AFDD rotor-body ground-resonance model, thesis Table C-1 (S3)
  bo105: rotorabs/rotors/bo105.yaml   # BO-105-type hingeless rotor, thesis Tables C-2, C-3 (S5, S6, S7)
  hart1: rotorabs/rotors/hart1.yaml   # HART I rotor, thesis Tables C-4...C-7 (S5, SE)

scenarios:          # other inputs for the thesis studies, run beside these under results/<name>/ (workflow/scenario.smk)
  reconciled:       # the inputs the thesis leaves unstated, identified on some claims and validated on others
    file: config/scenarios/reconciled.yaml
    figure_families: [s4_damping, s5_modes]   # drawn in this scenario too (the report shows them beside the stated ones): s4.e moves the chordwise damping, the identified root the lag mode shape (Fig 5-5)

figure_files:       # how figures are written: formats (png, pdf) and PNG resolution (dots per inch)
  formats: [png]    # PDF as well: --configfile config/pdf.yaml (the default run stays within its time budget)
  dpi: 150

publish:            # deposit metadata of the bundle results/publish/ (Zenodo / DataCite fields); see README "The publishable bundle"
  title: "rotorabs: reproduction datasets of Byers (2006), helicopter rotor lag damping by a radial absorber and Coriolis coupling"
  creators:         # who deposits: replace with the depositors (name "Family, Given"; affiliation and ORCID optional)
    - {name: "rotorabs contributors"}
  version: null     # null: the rotorabs package version that computed the results
  publication_date: null   # YYYY-MM-DD; null: the date of the git commit the results were computed with
  access_right: open
  license_data: CC-BY-4.0  # SPDX id of the datasets' licence (the bundle's LICENSE file)
  license_code: MIT        # SPDX id of the code's licence (the repository's LICENSE)
  keywords: [helicopter, rotor dynamics, lag damping, vibration absorber, Coriolis coupling, ground resonance]
  references:       # free-text references the bundle derives from (DataCite "references")
    - "L. K. Byers, Helicopter Rotor Lag Damping Augmentation Based on a Radial Absorber and Coriolis Coupling, PhD thesis, The Pennsylvania State University, 2006"
    - "L. Byers and F. Gandhi, Embedded absorbers for helicopter rotor lag damping, Journal of Sound and Vibration, 2009"
  related_identifiers: []  # verified identifiers only, e.g. {identifier: "https://...", relation: isDerivedFrom, resource_type: publication-thesis}; none is known here (see docs/publishing.md)

limits:             # checked while planning: a job whose grid needs more than this share of the machine's memory is refused
  memory_share: 0.5

s2:
  # Chapter 2: rigid blade + radial absorber, 2 dof, nondimensional (time by 1/Omega, lengths by R)
  nu_zeta: 0.7      # rotating lag frequency, /rev (thesis Section 2.4: soft in-plane hingeless rotor)
  zeta_L: 0.0       # blade lag structural damping ratio (thesis Section 2.4: none)
  grid:             # Table 2-4
    a: [0.3, 0.5, 0.7]
    zeta_a: [0.3, 0.5, 0.7]
    alpha_m: [0.01, 0.02, 0.03, 0.04, 0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 401}
  frf:              # Figs 2-13 ... 2-15; alpha_m = 0 is the blade without absorber
    a: 0.7
    zeta_a: 0.3
    alpha_m: [0.0, 0.03]
    alpha_f: 1.0
    frequency: {start: 0.0, stop: 2.0, num: 4001}
  table_5_3:
    nu_zeta: 0.7                      # /rev, the claims are scored at it: the Chapter-2 value (stated)
    identify_bounds: [0.6, 0.85]      # search interval (/rev) for the least-squares nu_zeta
  nu_zeta_identification:   # the same nu_zeta identified on the odd rows and validated on the even rows (issue #13)
    bounds: [0.6, 0.85]     # /rev, stated before fitting: a soft-inplane hingeless rotor
    n_starts: 8             # multistart (Latin hypercube) inside the bounds
    profile_points: 51      # points of the profile of the cost over nu_zeta
    sigma: tolerance        # weights: each value's claims tolerance (rounding: the printed precision alone)
    fold: odd               # rows 1, 3, ..., 27 identify (the reconciled scenario's nu_zeta), rows 2, 4, ..., 26 validate
    cross_validation_fold: even   # rule s2_cross_validate_nu_zeta: the other way round, testing the odd rows
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s2_modal: ["2-4", "2-5", "2-6", "2-7", "2-8", "2-9", "2-10", "2-11", "2-12"]
    s2_frf: ["2-13", "2-14", "2-15"]
    s2_amplitude: ["2-16", "2-17", "2-18", "2-19", "2-20", "2-21", "2-22", "2-23", "2-24"]

s4:
  # Chapter 4: radial absorber vs embedded chordwise inertial damper, same 2-dof rigid blade
  nu_zeta: 0.7      # as Chapter 2
  zeta_L: 0.0
  e: 0.0            # lag hinge offset / R: not stated in Chapter 4; e = 0 as Chapter 2 (docs/assumptions.md)
  c_a: 0.0          # damper offset from the feathering axis / R: not stated; 0 (docs/assumptions.md)
  chord: 0.08       # notional chord / R used to express the chordwise stroke (thesis Section 4.2)
  grid:             # Table 2-4 plus the tip station a = 1.0
    a: [0.3, 0.5, 0.7, 1.0]
    zeta_a: [0.3, 0.5, 0.7]
    alpha_m: [0.01, 0.02, 0.03, 0.04, 0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 401}
  sensitivity:      # how the chordwise maxima move with the two unstated offsets
    e: [0.0, 0.01, 0.02, 0.05, 0.1]
    c_a: [0.0, 0.01, 0.02, 0.04]
    a: [0.3, 0.5, 0.7, 1.0]
    zeta_a: 0.3
    alpha_m: 0.05
    alpha_f: {start: 0.5, stop: 1.5, num: 1001}
  identification:   # which unstated input explains the chordwise maxima: fitted on a = 0.5, tested on a = 0.3, 0.7
    candidates: [e, c_a, alpha_m_scale, zeta_a_scale]   # rotorabs.studies.identify_s4.CANDIDATES (bounds there)
    n_alpha_f: 401    # alpha_f points over 0.5...1.5 of each maximum (refined by a parabola; 1001 moves the maxima by < 1e-6 relative)
    n_starts: 4
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s4_damping: ["4-3", "4-4", "4-5", "4-6", "4-7", "4-8", "4-9", "4-10", "4-11", "4-12", "4-13", "4-14"]
    s4_amplitude: ["4-15", "4-16", "4-17", "4-18", "4-19", "4-20", "4-21", "4-22", "4-23", "4-24", "4-25", "4-26"]

s3:
  # Chapter 3: 8-dof rotor-body ground resonance, AFDD rotor (rotors.afdd)
  rpm: {start: 200.0, stop: 1000.0, num: 321}
  tuning_rpm: 750.0     # alpha_f = 1 here (thesis Section 3.5)
  label_rpm: 500.0      # speed at which the tracked branches are named by energy participation
  grid:                 # Table 3-5
    a: [0.3, 0.5, 0.7]
    zeta_a: [0.3, 0.5]
    alpha_m: [0.01, 0.03, 0.05]
  sensitivity_factors: [0.8, 0.9, 1.0, 1.1, 1.2]   # multipliers on the three assumed blade values
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s3_ground_resonance: ["3-3", "3-4", "3-5", "3-6", "3-7", "3-8", "3-9", "3-10", "3-11", "3-12", "3-13", "3-14", "3-15", "3-16", "3-17", "3-18", "3-19", "3-20", "3-21"]

s5:
  # Chapter 5 part 1: elastic flap-lag finite-element blade, structure and modes
  # rotors: rotors.bo105 (Tables C-2, C-3), rotors.hart1 (Tables C-4...C-7)
  table_5_5: {n_elements: 20}                 # HART I frequencies vs RCAS
  table_5_3_elastic:                          # BO-105-type, 6 elements (thesis Section 5.8.1)
    a: [0.3, 0.5, 0.7]
    zeta_a: [0.3, 0.5, 0.7]
    alpha_m: [0.01, 0.03, 0.05]
    n_elements: 6
    static_offset: 0.025                      # static absorber offset / R (thesis Section 5.5.1)
  table_5_6:                                  # HART I, 20 elements (thesis Section 5.8.2)
    a: 0.5
    zeta_a: 0.3
    alpha_m: [0.01, 0.03, 0.05]
    n_elements: 20
    static_offset: 0.025
  fig_5_5: {n_points: 101, n_elements: 20}
  root_offset_sensitivity:                    # the unstated structural root of the BO-105-type blade
    root_offsets: [0.0, 0.025, 0.05, 0.075, 0.1]
    n_elements: 6
    static_offset: 0.025
  root_identification:        # that root identified on the odd elastic rows of Table 5-3, validated on the even rows (#13)
    split_name: elastic_odd     # rotorabs.studies.identify_s5_root.SPLITS
    cross_validation_split: elastic_even   # rule s5_cross_validate_root: the even rows identify, the odd ones are tested
    bounds: [0.0, 0.1]          # r/R, stated before fitting: from the rotation axis to a 10 % R hub
    sigma: tolerance            # weights: each value's claims tolerance (rounding: the printed precision alone)
    n_starts: 2                 # one parameter: two starts and the profile across the bounds show any second minimum
    profile_points: 11
    n_elements: 6
    static_offset: 0.025

  response:                      # part 2: trim, responses, loads (Sections 5.6-5.9, Appendix D)
    bo105_trim: {mu: 0.35, n_elements: 6, n_modes: 8, n_harmonics: 5, flat_plate: 0.011}  # f/A: assumption (docs)
    hart1_trim: {mu: 0.35, n_elements: 20, n_modes: 8, n_harmonics: 5, flat_plate: 0.011, weight_n: 3300.0}
    trim_identification:        # f_e/A identified on alpha_s of Table 5-2, validated on the other angles (issue #13)
      n_grid: 6                 # trims across the f_e/A bounds 0.005-0.025, joined by cubic splines
      n_starts: 4
      profile_points: 21
    hart1_tail_counterexample:  # Table 5-4's T_tr against the main rotor's power balance at its alpha_s (issue #13)
      weights_n: [2000.0, 3300.0, 4500.0]   # N, within the notional vehicle's bounds (identify_s5_trim.HART1_WEIGHT)
      induced_factors: [1.15, 2.0]          # kappa: nominal (Johnson) and the largest allowed
      profile_factors: [1.0, 2.0]           # on sigma C_d0 / 8 (1 + 4.65 mu^2) rho A (Omega R)^3: nominal and largest
    hart1_collective_counterexample:  # Table 5-4's theta_75 against the collective lifting the vehicle at its cyclic and tilts (issue #13)
      weights_n: [2000.0, 3300.0, 4500.0]   # N, within the notional vehicle's bounds; the lightest bounds the collective
      n_elements: 20                        # the HART I blade, as the HART I trim
      n_modes: 8
      n_harmonics: 5
      validation_n_elements: 6              # the BO-105-type blade at Table 5-2's controls, as the BO-105 trim
    bo105_sweep:
      a: [0.3, 0.5, 0.7]
      zeta_a: [0.3, 0.5, 0.7]
      alpha_m: [0.01, 0.03, 0.05]
      n_elements: 6
      n_modes: 8
      n_harmonics: 5
      n_psi: 72
      n_r: 41
    hart1_sweep: {a: 0.5, zeta_a: 0.3, alpha_m: [0.01, 0.03, 0.05], n_elements: 20, n_modes: 8, n_harmonics: 5}
    waterbed: {a: 0.7, zeta_a: 0.3, alpha_m: 0.05, frequency_max: 25.0, n_frequency: 2501, n_fine: 801,
               fine_max: 2.0, n_elements: 6}
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s5_modes: ["5-5"]
    s5_tip: ["5-6", "5-7", "5-8", "5-9", "5-10", "5-11", "5-12", "5-13", "5-14", "5-114"]
    s5_absorber: ["5-15", "5-16", "5-17", "5-18", "5-19", "5-20", "5-21", "5-22", "5-23", "5-115"]
    s5_root: ["5-24", "5-25", "5-26", "5-27", "5-28", "5-29", "5-30", "5-31", "5-32", "5-33", "5-34", "5-35", "5-36", "5-37", "5-38", "5-39", "5-40", "5-41", "5-42", "5-43", "5-44", "5-45", "5-46", "5-47", "5-48", "5-49", "5-50", "5-51", "5-52", "5-53", "5-54", "5-55", "5-56", "5-57", "5-58", "5-59", "5-60", "5-61", "5-62", "5-63", "5-64", "5-65", "5-66", "5-67", "5-68", "5-116", "5-117", "5-118", "5-119", "5-120"]
    s5_spanwise: ["5-69", "5-70", "5-71", "5-72", "5-73", "5-74", "5-75", "5-76", "5-77", "5-78", "5-79", "5-80", "5-81", "5-82", "5-83", "5-84", "5-85", "5-86", "5-87", "5-88", "5-89", "5-90", "5-91", "5-92", "5-93", "5-94", "5-95", "5-121", "5-122", "5-123"]
    s5_hub: ["5-96", "5-97", "5-98", "5-99", "5-100", "5-101", "5-102", "5-103", "5-104", "5-105", "5-106", "5-107", "5-108", "5-109", "5-110", "5-111", "5-112", "5-113", "5-124", "5-125"]
    sd_frf: ["D-1", "D-2"]

se:
  # Appendix E: lag-only elastic blade (HART I)
  table_e_1: {n_elements: 20}
  # tip force F1 + F2 sin(psi) sized for the thesis' tip response (docs/models/lag_only_blade.md)
  response: {a: 0.5, zeta_a: 0.3, alpha_m: 0.05, alpha_f: 1.0, static_offset: 0.025, n_elements: 20, n_harmonics: 2,
             n_psi: 73, n_r: 101}
  # Fig E-3: stiffened elastic blade on a hinge spring vs the S2 rigid model
  comparison: {nu_zeta: 0.7, ei_stiff: 10000.0, n_elements: 10, tip_amplitude_in: 2.0}
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    se_comparison: ["E-3"]
    se_response: ["E-4", "E-5", "E-6", "E-7", "E-8", "E-9", "E-10", "E-11", "E-12", "E-13", "E-14"]


s6:
  # Chapter 6: device concepts (BO-105-type rotor, rotors.bo105)
  fluid_elastic:                  # Eq. 6.2: tuning (fluid) mass moving -(G-1) x_r
    a: [0.3, 0.5, 0.7]
    zeta_a: 0.3
    alpha_m: 0.05
    alpha_f: 1.0
    mu_t: {start: 0.001, stop: 1.0, num: 61, spacing: log}   # tuning mass / primary mass
    G: {start: 1.0, stop: 50.0, num: 99}                     # port area ratio
    nu_zeta: 0.7
  fluid_elastic_limits:           # what counts as a practical device (assumption, docs/models/device_concepts.md)
    static_limit: 0.017           # static offset / R, the piecewise spring's (thesis Section 6.2.1)
    mu_t_max: 0.1
  nonlinear_spring:               # Eqs. 6.3-6.5, Figs 6-3...6-5
    a: 0.3
    alpha_m: 0.05
    zeta_a: 0.3
    nu_zeta: 0.7
    x_static: 0.017               # static displacement / R (thesis: 0.017 R, 3.3 in)
    t_end: 10.0                   # s
    t_impulse: 5.0                # s, after the start-up transient (thesis Section 6.2.1)
  kink_counterexample:            # the kink of Eqs. 6.4/6.5 moved (x_static times each fraction; 1: as printed), issue #13
    kink_fractions: [0.95, 1.0]   # docs/identification_s3_s7.md has the 11-point curve
  euler_spring:                   # Eq. 6.6, Fig 6-7
    a: 0.3
    alpha_m: 0.05
    zeta_a: 0.3
    nu_zeta: 0.7
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s6_nonlinear_spring: ["6-3", "6-4", "6-5"]
    s6_euler_spring: ["6-7", "6-euler-spinup"]
    s6_fluid_elastic: ["6-fluid-elastic-map"]

s7:
  # Chapter 7: energy dissipated by the damper (Eq. 7.1), BO-105-type rotor
  energy: {a: 0.7, alpha_m: 0.05, zeta_a: 0.3, alpha_f: 1.0, nu_zeta: 0.7, lag_amplitude_deg: 1.0,
           power_frequency_hz: 6.6}
  power_map:                      # over the S2 grid
    a: [0.3, 0.5, 0.7]
    zeta_a: [0.3, 0.5, 0.7]
    alpha_m: [0.01, 0.02, 0.03, 0.04, 0.05]
    alpha_f: {start: 0.5, stop: 1.5, num: 101}
    nu_zeta: 0.7
    lag_amplitude_deg: 1.0
  figures:         # figure family (one job, rotorabs.figures module) -> thesis figures it draws
    s7_energy: ["7-energy-cycle", "7-power-map"]

beyond:
  # New studies of the questions the thesis leaves open (its Section 7.2): results/beyond/, report chapter
  # "Beyond the thesis"
  hammond:          # Hammond (1974) four-bladed articulated rotor on an anisotropic support (thesis 7.2.5 item 3);
                    # rotor data: rotorabs.studies.beyond_hammond.HAMMOND_1974 (docs/models/articulated_rotor.md)
    rotor_speed: {start: 0.5, stop: 40.0, num: 396}   # rad/s, step 0.1
    hub_mass_includes_blades: false   # the public MBDyn models of this rotor add the blades to the hub masses
    step_rate: 0.05     # RK4 accuracy h |lambda| of the Floquet monodromy (step doubling checks it)
    hill_harmonics: 4   # Hill truncation (about 1e-8 1/s against Floquet)
    hill_every: 4       # the Hill cross-check at every 4th rotor speed
  design:           # absorber design on the rigid-blade S2 model (thesis 7.2.4); docs/models/absorber_design.md
    reference:      # results/beyond/absorber_design.nc, design s2_min_damping_stroke2: max min damping, stroke limit
      stroke_limit: 0.02   # R per degree of lag amplitude (1/rev)
      nu_zeta: 0.7
      zeta_L: 0.0
      seed: 0
      restarts: 2
    fronts:         # Pareto fronts of min damping vs stroke and absorber mass (epsilon constraints)
      stroke_limits: [0.01, 0.02, 0.03]   # R per degree
      alpha_m_limits: [0.02, 0.05]
      n_sample_log2: 10   # a Sobol sample of 2^10 designs for the non-dominated cloud
      nu_zeta: 0.7
      zeta_L: 0.0
      seed: 0
      restarts: 1
      passes: 0       # no re-refining passes, no SLSQP polish: together 60 % of the job, they moved the
      polish: false   # fronts by < 4e-5 (relative), the spread between seeds (docs/models/absorber_design.md)
    named:          # design problems posed by name on the S2 vocabulary: results/beyond/absorber_design_problems.nc
      problems:     # label (s2_...) -> objective {name, sense}, constraints {name: {lower, upper}}, optional bounds {variable: [lo, hi]}
        s2_max_damping_mass2:     # the reference problem with an absorber mass budget of 2 % of the blade
          objective: {name: min_damping_ratio, sense: maximise}
          constraints: {absorber_stroke_per_lag_degree: {upper: 0.02}, alpha_m: {upper: 0.02}}
        s2_min_stroke_damping10:  # the least 1/rev stroke that still gives 10 % damping in both modes
          objective: {name: absorber_stroke_per_lag_degree, sense: minimise}
          constraints: {min_damping_ratio: {lower: 0.10}}
      nu_zeta: 0.7
      zeta_L: 0.0
      seed: 0
      restarts: 1
    ground_resonance:   # S3 model: results/beyond/ground_resonance_design.nc (rotorabs.studies.beyond_ground_resonance_design)
      rpm: {start: 620.0, stop: 870.0, num: 21}   # the margin's speeds: S3's coalescence window, every 12.5 RPM
      design_rpm: 720.0     # RPM of min_damping_ratio (AFDD nominal speed); the tuning is s3.tuning_rpm
      bounds: {a: [0.2, 0.9], zeta_a: [0.05, 1.0], alpha_m: [0.005, 0.05]}   # a over R - e
      objective: {name: ground_resonance_margin, sense: maximise}   # names: ground_resonance_margin, min_damping_ratio, min_damping_ratio_over_rpm, failure_margin
      constraints:          # name -> {lower, upper}: ground_resonance_margin (1/s), min_damping_ratio, min_damping_ratio_over_rpm, failure_margin (1/s), alpha_m
        min_damping_ratio: {lower: 0.02}
      alpha_m_limits: [0.01, 0.03, 0.05]   # the front (epsilon constraints); the Table 3-5 masses
      failures: [spring_broken, damper_failed, jammed, mass_separated]   # failure_margin: any one absorber failed (Floquet; evaluated at the front and the Table 3-5 cases, about 1.7 ms per design, failure and speed)
      failure_tol: 1.0e-3   # step-doubling tolerance of failure_margin, 1/s (the stop of a broken spring: beyond.failures.stability.stop_position)
      seed: 0
      restarts: 1
      popsize: 5        # 15 designs per generation: the eigen-analysis is 21 RPM x 16 states per design
      refine: 1
      passes: 0
      polish: false     # SLSQP on the min over RPM and modes cost 4x the evolutions for < 3e-5 (relative)
    elastic:            # S5 elastic BO-105-type blade: results/beyond/elastic_design.nc (rotorabs.studies.beyond_elastic_design)
      bounds: {a: [0.2, 0.9], zeta_a: [0.05, 1.0], alpha_m: [0.005, 0.05], alpha_f: [0.5, 1.5]}
      objective: {name: elastic_lag_damping_ratio, sense: maximise}   # names: elastic_lag_damping_ratio, elastic_min_damping_ratio
      constraints: {}       # name -> {lower, upper}: elastic_lag_damping_ratio, elastic_min_damping_ratio, stiffness_ratio, alpha_m
      alpha_m_limits: [0.01, 0.03, 0.05]   # the front (epsilon constraints); the Table 5-3 masses
      n_elements: 6         # as Table 5-3 (thesis Section 5.8.1)
      static_offset: 0.025  # static absorber offset / R (thesis Section 5.5.1)
      seed: 0
      restarts: 0           # no exploring evolution: the Table 5-3 cases and the tighter limits' optima start the
      tol: 1.0e-3           # refining runs; within 0.2 % of a 3.5 x costlier run (docs/models/elastic_design.md)
      popsize: 3
      refine: 1
      passes: 0
      polish: false
    response:           # S5 aeroelastic response at the BO-105-type baseline trim (mu = 0.35): results/beyond/response_design.nc
                        # (rotorabs.studies.beyond_response_design); docs/models/vibration_reduction.md
      bounds: {a: [0.3, 0.9], zeta_a: [0.05, 1.0], alpha_m: [0.01, 0.05], alpha_f: [0.8, 1.45]}   # alpha_f to about 1/nu_lag (1/rev)
      objective: {name: hub_load_index, sense: minimise}   # names: hub_load_index (lbf), absorber_stroke (/R), elastic_lag_damping_ratio, elastic_min_damping_ratio
      constraints:          # name -> {lower, upper}: any of the names above, stiffness_ratio, or alpha_m (the mass budget)
        elastic_lag_damping_ratio: {lower: 0.03}   # beyond_vibration.REQUIRED_DAMPING: the low end of 3-5 % critical (thesis Section 6)
        absorber_stroke: {upper: 0.025}            # within the static offset (2.5 % R): the mass never passes its spring's unloaded length
      n_psi: 72
      seed: 0
      restarts: 0           # no exploring evolution (about 10 ms per design, one harmonic-balance solve): the Table 5-3
      tol: 1.0e-4           # cases start one refining run; the same optimum as a run with an exploring evolution at 3 x the
      popsize: 3            # cost (docs/models/vibration_reduction.md)
      refine: 1
      maxiter: 30
      polish: false
    response_front:     # the front of lag damping vs the 4/rev hub loads, all four variables free (bounds and n_psi of
                        # response): results/beyond/response_design_front.nc; docs/models/vibration_reduction.md
      hub_load_limits: [142.5, 144.0, 146.0]   # lbf, ascending, where the front bends (least: 141.3, response; no absorber: 169.4)
      constraints:
        absorber_stroke: {upper: 0.025}   # as in response
      seed: 0
      tol: 1.0e-3
      popsize: 3
      refine: 1
      maxiter: 10
      passes: 0
  failures:         # the AFDD rotor of Chapter 3 with one failed absorber (thesis 7.2.5 item 3); docs/models/failed_absorbers.md
    stability:      # each failure state over the RPM sweep, for absorber cases of Table 3-5
      rpm: {start: 200.0, stop: 1000.0, num: 41}   # 20 RPM steps
      a: [0.3, 0.7]
      zeta_a: [0.3, 0.5]
      alpha_m: [0.01, 0.05]
      tuning_rpm: 750.0
      stop_position: 1.0   # the outer stop of a broken-spring absorber, from the hinge over R - e (the blade tip)
    spread:         # Monte Carlo over per-blade tuning and damping (all absorbers working), the weakest Table 3-5 case
      rpm: {start: 600.0, stop: 900.0, num: 16}
      a: 0.3
      zeta_a: 0.5
      alpha_m: 0.01
      sigmas: [0.0, 0.025, 0.05, 0.1, 0.2]   # relative standard deviations
      n_samples: 30      # per spread (a job of about 10 s; the Wilson interval says what it resolves)
      seed: 0
  articulated:      # radial absorbers in place of the lag dampers of Hammond's articulated rotor (thesis 7.2.1);
                    # docs/models/articulated_absorber.md
    map:            # the margin over absorber mass ratio and station, one damping ratio and tuning
      rotor_speed: {start: 0.5, stop: 40.0, num: 80}      # rad/s
      mass_ratio: [0.01, 0.02, 0.05, 0.1, 0.2, 0.5]       # absorber mass / blade mass
      station: [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0]        # m from the lag hinge, spring unstretched
      damping_ratio: 5.0                                   # absorber damping ratio zeta_a
      divergence_ratio: 1.25                               # static divergence speed / top rotor speed (tuning)
    minimum_mass:   # the smallest mass ratio that keeps the rotor stable, searched over station, damping, tuning
      rotor_speed: {start: 0.5, stop: 40.0, num: 40}
      mass_ratio: [0.01, 0.02, 0.05, 0.1, 0.2, 0.5]
      station: [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
      damping_ratio: [0.1, 0.3, 1.0, 3.0, 10.0, 30.0]
      divergence_ratio: [1.02, 1.1, 1.25, 1.5, 2.0]
      lag_amplitude: 1.0                                   # deg, for the dynamic stroke
      bisection_steps: 6
  spinup:           # spin-up and run-down through ground resonance with absorber stops (thesis 7.2.5 item 1), Hammond's
                    # rotor with its lag dampers at 30 % and absorbers; docs/models/spinup.md
    ramp_times: [10.0, 20.0, 40.0]   # s, linear ramps between rest and 40 rad/s
    stroke_limit: 0.02               # m, absorber stops about the moving static offset
  vibration:        # the absorber tuned between the lag frequency and 1/rev to reduce the 4/rev hub loads (thesis
                    # 7.2.2), S5 BO-105-type blade at its baseline trim; docs/models/vibration_reduction.md
    a: [0.3, 0.5, 0.7]
    zeta_a: 0.3
    alpha_m: 0.05
    n_alpha_f: 7        # alpha_f from 1 (the lag frequency) to 1/nu_lag (1/rev)
    n_psi: 72
  harvesting:       # an electromagnetic transducer in place of the viscous damper (thesis 7.2.3); transducer data:
                    # rotorabs.models.transducer.CFC90_HF_20 (docs/models/energy_harvesting.md)
    damping_sweep:  # the S7 design point (BO-105-type rotor) over the load resistance and the force constant
      load_resistance: {start: 0.1, stop: 1.0e+5, num: 241, spacing: log}   # ohm
      force_constant: [10.0, 20.0, 50.0, 100.0]                            # N/A
      a: 0.7
      alpha_m: 0.05
      zeta_a: 0.3
      alpha_f: 1.0
      nu_zeta: 0.7
      lag_amplitude_deg: 1.0
    flight:         # power harvested from the S5 forward-flight absorber motion (BO-105-type sweep)
      n_harmonics: 5
  figures:
    beyond_hammond: ["beyond-hammond-stability"]
    beyond_design: ["beyond-design-front"]
    beyond_ground_resonance_design: ["beyond-ground-resonance-front"]
    beyond_elastic_design: ["beyond-elastic-design"]
    beyond_failures: ["beyond-failures-stability", "beyond-failures-spread"]
    beyond_articulated: ["beyond-articulated-absorbers"]
    beyond_harvesting: ["beyond-harvesting-load", "beyond-harvesting-flight"]
    beyond_vibration: ["beyond-vibration-tradeoff"]
    beyond_response_design: ["beyond-response-design"]
    beyond_spinup: ["beyond-spinup"]
