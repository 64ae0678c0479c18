# The reconciled scenario: the inputs the thesis leaves unstated, each identified on some thesis claims
# and validated on others (rotorabs.identify), merged onto the run's configuration. The workflow runs the
# thesis studies it changes under results/reconciled/ beside the stated run (workflow/scenario.smk), and
# the scorecard gives every claim its status in both (results/tables/scorecard_scenarios.csv).
# Schema: config/schema/scenario.schema.yaml. Each value is the identification job's result, rounded to
# the digits its uncertainty supports; tests/test_scenarios.py re-runs the identification and checks it.
description: >-
  Inputs the thesis does not state, identified on part of its claims and validated on the rest.

identified:
  - key: s2.table_5_3.nu_zeta
    value: 0.71634
    uncertainty: 0.00634
    unit: "1"
    identified_by: rule s2_identify_nu_zeta, results/identification/s2_nu_zeta_identification.nc
    cross_validation:   # the other fold fitted: its status for the claims this value was fitted to
      shown_by: rule s2_cross_validate_nu_zeta
      dataset: results/identification/s2_nu_zeta_cross_validation.nc
    note: >-
      the rigid-blade lag frequency (/rev) behind Table 5-3, which compares the rigid blade with the
      elastic BO-105-type blade whose first lag frequency the thesis does not print; fitted on the odd
      printed rows, tested on the even rows, each value weighted by its claims tolerance
    fitted:
      - S2.table5-3.rigid.a=0.3.zeta_a=0.3.alpha_m=0.01
      - S2.table5-3.rigid.a=0.3.zeta_a=0.3.alpha_m=0.05
      - S2.table5-3.rigid.a=0.5.zeta_a=0.3.alpha_m=0.03
      - S2.table5-3.rigid.a=0.7.zeta_a=0.3.alpha_m=0.01
      - S2.table5-3.rigid.a=0.7.zeta_a=0.3.alpha_m=0.05
      - S2.table5-3.rigid.a=0.3.zeta_a=0.5.alpha_m=0.03
      - S2.table5-3.rigid.a=0.5.zeta_a=0.5.alpha_m=0.01
      - S2.table5-3.rigid.a=0.5.zeta_a=0.5.alpha_m=0.05
      - S2.table5-3.rigid.a=0.7.zeta_a=0.5.alpha_m=0.03
      - S2.table5-3.rigid.a=0.3.zeta_a=0.7.alpha_m=0.01
      - S2.table5-3.rigid.a=0.3.zeta_a=0.7.alpha_m=0.05
      - S2.table5-3.rigid.a=0.5.zeta_a=0.7.alpha_m=0.03
      - S2.table5-3.rigid.a=0.7.zeta_a=0.7.alpha_m=0.01
      - S2.table5-3.rigid.a=0.7.zeta_a=0.7.alpha_m=0.05
    validation:
      - S2.table5-3.rigid.a=0.3.zeta_a=0.3.alpha_m=0.03
      - S2.table5-3.rigid.a=0.5.zeta_a=0.3.alpha_m=0.01
      - S2.table5-3.rigid.a=0.5.zeta_a=0.3.alpha_m=0.05
      - S2.table5-3.rigid.a=0.7.zeta_a=0.3.alpha_m=0.03
      - S2.table5-3.rigid.a=0.3.zeta_a=0.5.alpha_m=0.01
      - S2.table5-3.rigid.a=0.3.zeta_a=0.5.alpha_m=0.05
      - S2.table5-3.rigid.a=0.5.zeta_a=0.5.alpha_m=0.03
      - S2.table5-3.rigid.a=0.7.zeta_a=0.5.alpha_m=0.01
      - S2.table5-3.rigid.a=0.7.zeta_a=0.5.alpha_m=0.05
      - S2.table5-3.rigid.a=0.3.zeta_a=0.7.alpha_m=0.03
      - S2.table5-3.rigid.a=0.5.zeta_a=0.7.alpha_m=0.01
      - S2.table5-3.rigid.a=0.5.zeta_a=0.7.alpha_m=0.05
      - S2.table5-3.rigid.a=0.7.zeta_a=0.7.alpha_m=0.03
  - key: s4.e
    value: 0.00445
    uncertainty: 0.00061
    unit: "1"
    identified_by: rule s4_identify_chordwise, results/identification/s4_chordwise_identification.nc (candidate e)
    note: >-
      the lag hinge offset / R of the Chapter-4 rigid blade (Chapter 4 states none; e = 0 as stated):
      of the four candidate inputs only e reproduces the other two maxima to their printed digits
    fitted:
      - S4.chordwise_max.a=0.5
    validation:
      - S4.chordwise_max.a=0.3
      - S4.chordwise_max.a=0.7
  - key: s5.response.bo105_trim.flat_plate
    value: 0.01232
    uncertainty: 0.00008
    unit: "1"
    identified_by: rule s5_identify_trim, results/identification/s5_trim_identification.nc (f_e/A)
    note: >-
      the BO-105-type fuselage equivalent flat-plate area / disk area (the thesis gives no drag; 0.011 after
      Prouty as stated), identified on the shaft tilt alpha_s of Table 5-2 with the identified structural
      root and tested on the other trim angles; the tail-rotor thrust factor fitted on theta_tr sits on its bound (not identifiable) and is
      not carried
    fitted:
      - S5.table5-2.alpha_s
    validation:
      - S5.table5-2.theta_75
      - S5.table5-2.theta_1c
      - S5.table5-2.theta_1s
      - S5.table5-2.phi_s
  - key: rotors.bo105.structural_root
    value: 0.03812
    uncertainty: 0.00244
    unit: "1"
    identified_by: rule s5_identify_root, results/identification/s5_root_identification.nc
    cross_validation:   # the other split fitted: its status for the claims this value was fitted to
      shown_by: rule s5_cross_validate_root
      dataset: results/identification/s5_root_cross_validation.nc
    note: >-
      the station / R where the uniform BO-105-type elastic blade of Table 5-3 is cantilevered (the thesis gives
      none; r0 = 0 as stated), fitted on the odd elastic rows and tested on the even rows, each value weighted by
      its claims tolerance; the scenario's BO-105-type rotor file (config/scenarios/reconciled_bo105.yaml) is the
      package file with this root. Its first lag frequency is then 0.7324 /rev
    fitted:
      - S5.table5-3.elastic.a=0.3.zeta_a=0.3.alpha_m=0.01
      - S5.table5-3.elastic.a=0.3.zeta_a=0.3.alpha_m=0.05
      - S5.table5-3.elastic.a=0.5.zeta_a=0.3.alpha_m=0.03
      - S5.table5-3.elastic.a=0.7.zeta_a=0.3.alpha_m=0.01
      - S5.table5-3.elastic.a=0.7.zeta_a=0.3.alpha_m=0.05
      - S5.table5-3.elastic.a=0.3.zeta_a=0.5.alpha_m=0.03
      - S5.table5-3.elastic.a=0.5.zeta_a=0.5.alpha_m=0.01
      - S5.table5-3.elastic.a=0.5.zeta_a=0.5.alpha_m=0.05
      - S5.table5-3.elastic.a=0.7.zeta_a=0.5.alpha_m=0.03
      - S5.table5-3.elastic.a=0.3.zeta_a=0.7.alpha_m=0.01
      - S5.table5-3.elastic.a=0.3.zeta_a=0.7.alpha_m=0.05
      - S5.table5-3.elastic.a=0.5.zeta_a=0.7.alpha_m=0.03
      - S5.table5-3.elastic.a=0.7.zeta_a=0.7.alpha_m=0.01
      - S5.table5-3.elastic.a=0.7.zeta_a=0.7.alpha_m=0.05
    validation:
      - S5.table5-3.elastic.a=0.3.zeta_a=0.3.alpha_m=0.03
      - S5.table5-3.elastic.a=0.5.zeta_a=0.3.alpha_m=0.01
      - S5.table5-3.elastic.a=0.5.zeta_a=0.3.alpha_m=0.05
      - S5.table5-3.elastic.a=0.7.zeta_a=0.3.alpha_m=0.03
      - S5.table5-3.elastic.a=0.3.zeta_a=0.5.alpha_m=0.01
      - S5.table5-3.elastic.a=0.3.zeta_a=0.5.alpha_m=0.05
      - S5.table5-3.elastic.a=0.5.zeta_a=0.5.alpha_m=0.03
      - S5.table5-3.elastic.a=0.7.zeta_a=0.5.alpha_m=0.01
      - S5.table5-3.elastic.a=0.7.zeta_a=0.5.alpha_m=0.05
      - S5.table5-3.elastic.a=0.3.zeta_a=0.7.alpha_m=0.03
      - S5.table5-3.elastic.a=0.5.zeta_a=0.7.alpha_m=0.01
      - S5.table5-3.elastic.a=0.5.zeta_a=0.7.alpha_m=0.05
      - S5.table5-3.elastic.a=0.7.zeta_a=0.7.alpha_m=0.03

# Claims no input reconciles: each dataset computes, per claim, whether a named thesis inconsistency
# explains it (status "explained: thesis inconsistency", from its numbers) or the claim only follows from
# another one ("dependent: not a validation"); the scorecard takes the status from the dataset.
explained:
  - claims: [S3.alpha_f.at_540rpm, S3.alpha_f.at_830rpm]
    shown_by: rule s3_alpha_f_counterexample
    dataset: results/identification/s3_alpha_f_counterexample.nc
    note: >-
      Eq. 3.84 gives both statements (1.5 at 540 RPM, 0.5 at 830 RPM) only with e S* < 0, a blade whose
      mass lies inboard of its hinge (S* = -0.92; any real blade has S* >= 1): the range reads as rounded,
      not computed; the lag-frequency fit on the two is not identifiable (docs/identification_s3_s7.md)
  - claims: [S6.nonlinear_spring.lag_damping]
    shown_by: rule s6_kink_counterexample
    dataset: results/identification/s6_kink_counterexample.nc
    note: >-
      Eqs. 6.4/6.5 as printed put the static equilibrium on the kink (1.9 % lag damping); the thesis'
      12 % is the tuned-branch value, which needs a static offset of about 0.047 R, not the 0.017 R of
      Section 6.2.1: no kink position gives both
  - claims: [S5.constant_spring_static.a=0.3]
    shown_by: rule s6_constant_spring_counterexample
    dataset: results/identification/s6_constant_spring_counterexample.nc
    note: >-
      Section 5.8.1.2 gives the constant tuned spring's static deflection at a = 0.3 as about 5 ft, Section
      6.2.1 as 9.9 ft; the static balance a R / nu_zeta^2 gives 9.9 ft, and 5 ft would need the spring tuned
      near 1/rev (nu = 0.99), not to the lag frequency
  - claims: [S5.table5-4.T_tr]
    shown_by: rule s5_hart1_tail_counterexample
    dataset: results/identification/s5_hart1_tail_counterexample.nc
    note: >-
      the tail-rotor thrust balances the main-rotor torque, so T_tr = 220 lbf at 1.2 R needs 256 kW of shaft
      power; with the thesis' own shaft tilt (5.0 deg) the parasite, induced and profile power of the HART I
      rotor is 39-95 kW for any notional weight of 2000-4500 N even with the induced and profile terms doubled,
      i.e. at most 82 lbf: the thrust and the shaft tilt of Table 5-4 cannot both hold
  - claims: [S5.table5-4.theta_75]
    shown_by: rule s5_hart1_collective_counterexample
    dataset: results/identification/s5_hart1_collective_counterexample.nc
    note: >-
      at Table 5-4's own cyclic and shaft tilts the HART I blade (Lock number, mass, twist and cut-out of Tables
      C-4, C-5) needs a collective of 6.5 deg to lift even the lightest notional weight of 2000 N (7.4 deg at
      3300 N); the same calculation at Table 5-2's controls gives the BO-105-type collective as 9.8 deg, thesis
      9.7: the collective of 6.0 deg and the cyclic and tilts of Table 5-4 cannot all hold
  - claims: [S7.energy_per_cycle, S7.power]
    shown_by: rule s7_damper_counterexample
    dataset: results/identification/s7_damper_constant_counterexample.nc
    note: >-
      ~120 ft-lb comes back only with the damper constant referred to 1/rev in Eq. 7.1 and the absorber
      amplitude of the omega_a-referenced model; either definition used consistently gives 83-84 ft-lb.
      The power is that energy times 6.6 Hz

overlay:
  rotors:
    bo105: config/scenarios/reconciled_bo105.yaml
  s4:
    e: 0.00445
  s5:
    response:
      bo105_trim:
        flat_plate: 0.01232
  s2:
    table_5_3:
      nu_zeta: 0.71634
