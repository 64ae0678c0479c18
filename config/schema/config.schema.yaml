$schema: "https://json-schema.org/draft/2020-12/schema"
title: rotorabs study matrix (config/config.yaml, with any overlay merged onto it)
description: Every parameter of every study; values outside the ranges below stop the run before any job.
type: object
additionalProperties: false
required: [thesis_claims, thesis_captions, rotors, scenarios, figure_files, publish, limits, s2, s3, s4, s5, se, s6, s7, beyond]
$defs:
  position:       # absorber radial position / R
    type: number
    exclusiveMinimum: 0
    maximum: 1
  damping:        # a damping ratio
    type: number
    minimum: 0
    maximum: 5
  mass_ratio:     # absorber mass / blade mass
    type: number
    minimum: 0
    maximum: 1
  positive_fraction:   # in (0, 1]: a present absorber's mass ratio, a stop position, a stroke in R
    type: number
    exclusiveMinimum: 0
    maximum: 1
  positive:
    type: number
    exclusiveMinimum: 0
  sigma_model:    # how an identification weighs a printed thesis value (rotorabs.identify.SIGMA_MODELS)
    enum: [rounding, tolerance]
  non_negative:
    type: number
    minimum: 0
  range:          # evenly spaced grid (or log-spaced with spacing: log), end points included
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {type: number}
      stop: {type: number}
      num: {type: integer, minimum: 2, maximum: 1000000}
      spacing: {enum: [linear, log]}
  positive_range:
    allOf:
      - $ref: "#/$defs/range"
      - properties:
          start: {$ref: "#/$defs/positive"}
          stop: {$ref: "#/$defs/positive"}
  non_negative_range:
    allOf:
      - $ref: "#/$defs/range"
      - properties:
          start: {$ref: "#/$defs/non_negative"}
          stop: {$ref: "#/$defs/non_negative"}
  positions:      # one absorber position or a list of them
    oneOf: [{$ref: "#/$defs/position"}, {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}]
  mass_ratios:
    oneOf: [{$ref: "#/$defs/mass_ratio"}, {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}]
  dampings:
    oneOf: [{$ref: "#/$defs/damping"}, {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}]
  count:          # a number of points, modes or harmonics
    type: integer
    minimum: 1
    maximum: 100000
  advance_ratio:
    type: number
    minimum: 0
    maximum: 1
  trim:           # propulsive trim (rotorabs.studies.s5_response.*_baseline_trim)
    type: object
    additionalProperties: false
    required: [mu, n_elements, n_modes, n_harmonics, flat_plate]
    properties:
      mu: {$ref: "#/$defs/advance_ratio"}
      n_elements: {$ref: "#/$defs/elements"}
      n_modes: {$ref: "#/$defs/count"}
      n_harmonics: {$ref: "#/$defs/count"}
      flat_plate: {$ref: "#/$defs/non_negative"}
      weight_n: {$ref: "#/$defs/positive"}
  absorber_sweep:  # blade responses and loads over absorber cases (rotorabs.studies.s5_response.*_absorber_sweep)
    type: object
    additionalProperties: false
    required: [a, zeta_a, alpha_m, n_elements, n_modes, n_harmonics]
    properties:
      a: {$ref: "#/$defs/positions"}
      zeta_a: {$ref: "#/$defs/dampings"}
      alpha_m: {$ref: "#/$defs/mass_ratios"}
      n_elements: {$ref: "#/$defs/elements"}
      n_modes: {$ref: "#/$defs/count"}
      n_harmonics: {$ref: "#/$defs/count"}
      n_psi: {$ref: "#/$defs/count"}
      n_r: {$ref: "#/$defs/count"}
  elements:
    type: integer
    minimum: 1
    maximum: 200
  static_offset:
    type: number
    exclusiveMinimum: 0
    maximum: 0.5
  figure_list:    # thesis figure numbers, e.g. "2-4", or beyond-... for the new studies; an empty list draws none
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^([0-9A-E]+|beyond)-[0-9a-z-]+$"}
  rotor_file:
    type: string
    pattern: "\\.ya?ml$"
properties:
  thesis_claims:
    type: string
    description: CSV of the thesis' claims (id, study, quantity, thesis_value, unit, where)
  thesis_captions:
    type: string
    description: CSV of the thesis' figure and table captions
  rotors:
    type: object
    additionalProperties: false
    required: [afdd, bo105, hart1]
    properties:
      afdd: {$ref: "#/$defs/rotor_file"}
      bo105: {$ref: "#/$defs/rotor_file"}
      hart1: {$ref: "#/$defs/rotor_file"}
  scenarios:        # other input scenarios of the thesis studies, run beside this one under results/<name>/
    type: object
    additionalProperties: false
    properties:
      reconciled:
        type: object
        additionalProperties: false
        required: [file, figure_families]
        properties:
          file: {type: string, pattern: "\\.ya?ml$"}   # the scenario file (config/schema/scenario.schema.yaml)
          figure_families:                            # the figure families drawn in the scenario as well
            type: array
            uniqueItems: true
            items: {type: string, pattern: "^[a-z0-9_]+$"}
  figure_files:
    type: object
    additionalProperties: false
    required: [formats, dpi]
    properties:
      formats:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [png, pdf]}
      dpi: {type: integer, minimum: 30, maximum: 1200}
  publish:
    type: object
    additionalProperties: false
    required: [title, creators, version, publication_date, access_right, license_data, license_code, keywords,
               references, related_identifiers]
    properties:
      title: {type: string, minLength: 1}
      creators:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [name]
          properties:
            name: {type: string, minLength: 1}
            affiliation: {type: string, minLength: 1}
            orcid: {type: string, pattern: "^[0-9]{4}-[0-9]{4}-[0-9]{4}-[0-9]{3}[0-9X]$"}
      version: {type: [string, "null"], minLength: 1}
      publication_date: {type: [string, "null"], pattern: "^[0-9]{4}-(0[1-9]|1[0-2])-(0[1-9]|[12][0-9]|3[01])$"}
      access_right: {enum: [open, embargoed, restricted, closed]}
      license_data: {enum: [CC-BY-4.0, CC-BY-SA-4.0, CC0-1.0, ODC-By-1.0]}
      license_code: {enum: [MIT, BSD-3-Clause, Apache-2.0, GPL-3.0-or-later]}
      keywords: {type: array, items: {type: string, minLength: 1}}
      references: {type: array, items: {type: string, minLength: 1}}
      related_identifiers:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [identifier, relation]
          properties:
            identifier: {type: string, pattern: "^(https?://|10\\.[0-9]{4,9}/)\\S+$"}
            relation: {enum: [isDerivedFrom, isSupplementTo, isSupplementedBy, isCompiledBy, isDocumentedBy,
                              references, isReferencedBy, isNewVersionOf, isPartOf]}
            resource_type: {enum: [publication-thesis, publication-article, software, dataset]}
  limits:
    type: object
    additionalProperties: false
    required: [memory_share]
    properties:
      memory_share:   # of the machine's physical memory; a larger estimated grid is refused while planning
        type: number
        exclusiveMinimum: 0
        maximum: 1
  s2:
    type: object
    additionalProperties: false
    required: [nu_zeta, zeta_L, grid, frf, table_5_3, nu_zeta_identification, figures]
    properties:
      nu_zeta: {$ref: "#/$defs/positive"}
      zeta_L: {$ref: "#/$defs/damping"}
      grid:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          alpha_f: {$ref: "#/$defs/positive_range"}
      frf:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f, frequency]
        properties:
          a: {$ref: "#/$defs/position"}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          alpha_f: {$ref: "#/$defs/positive"}
          frequency: {$ref: "#/$defs/non_negative_range"}
      nu_zeta_identification:
        type: object
        additionalProperties: false
        required: [bounds, n_starts, profile_points, sigma, fold, cross_validation_fold]
        properties:
          bounds:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: "#/$defs/positive"}
          n_starts: {type: integer, minimum: 1, maximum: 1000}
          profile_points: {type: integer, minimum: 3, maximum: 10000}
          sigma: {$ref: "#/$defs/sigma_model"}
          fold: {enum: [odd, even]}                    # rotorabs.studies.identify_s2.FOLDS
          cross_validation_fold: {enum: [odd, even]}   # the other one (cross-field check)
      table_5_3:
        type: object
        additionalProperties: false
        required: [nu_zeta, identify_bounds]
        properties:
          nu_zeta: {$ref: "#/$defs/positive"}
          identify_bounds:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: "#/$defs/positive"}
      figures:
        type: object
        additionalProperties: false
        required: [s2_modal, s2_frf, s2_amplitude]
        properties:
          s2_modal:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [2-4, 2-5, 2-6, 2-7, 2-8, 2-9, 2-10, 2-11, 2-12]}
          s2_frf:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [2-13, 2-14, 2-15]}
          s2_amplitude:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [2-16, 2-17, 2-18, 2-19, 2-20, 2-21, 2-22, 2-23, 2-24]}
  s3:
    type: object
    additionalProperties: false
    required: [rpm, tuning_rpm, label_rpm, grid, sensitivity_factors, figures]
    properties:
      rpm: {$ref: "#/$defs/positive_range"}
      tuning_rpm: {$ref: "#/$defs/positive"}
      label_rpm: {$ref: "#/$defs/positive"}
      grid:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
      sensitivity_factors: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
      figures:
        type: object
        additionalProperties: false
        required: [s3_ground_resonance]
        properties:
          s3_ground_resonance:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [3-3, 3-4, 3-5, 3-6, 3-7, 3-8, 3-9, 3-10, 3-11, 3-12, 3-13, 3-14, 3-15, 3-16, 3-17, 3-18, 3-19, 3-20, 3-21]}
  s4:
    type: object
    additionalProperties: false
    required: [nu_zeta, zeta_L, e, c_a, chord, grid, sensitivity, identification, figures]
    properties:
      nu_zeta: {$ref: "#/$defs/positive"}
      zeta_L: {$ref: "#/$defs/damping"}
      e: {type: number, minimum: 0, maximum: 0.3}
      c_a: {type: number, minimum: -0.2, maximum: 0.2}
      chord: {$ref: "#/$defs/positive"}
      grid:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          alpha_f: {$ref: "#/$defs/positive_range"}
      sensitivity:
        type: object
        additionalProperties: false
        required: [e, c_a, a, zeta_a, alpha_m, alpha_f]
        properties:
          e: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.3}}
          c_a: {type: array, minItems: 1, items: {type: number, minimum: -0.2, maximum: 0.2}}
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          alpha_f: {$ref: "#/$defs/positive_range"}
      identification:
        type: object
        additionalProperties: false
        required: [candidates, n_alpha_f, n_starts]
        properties:
          candidates:
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [e, c_a, alpha_m_scale, zeta_a_scale]}
          n_alpha_f: {$ref: "#/$defs/count"}
          n_starts: {$ref: "#/$defs/count"}
      figures:
        type: object
        additionalProperties: false
        required: [s4_damping, s4_amplitude]
        properties:
          s4_damping:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [4-3, 4-4, 4-5, 4-6, 4-7, 4-8, 4-9, 4-10, 4-11, 4-12, 4-13, 4-14]}
          s4_amplitude:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [4-15, 4-16, 4-17, 4-18, 4-19, 4-20, 4-21, 4-22, 4-23, 4-24, 4-25, 4-26]}
  s5:
    type: object
    additionalProperties: false
    required: [table_5_5, table_5_3_elastic, table_5_6, fig_5_5, root_offset_sensitivity, root_identification,
               figures, response]
    properties:
      table_5_5:
        type: object
        additionalProperties: false
        required: [n_elements]
        properties:
          n_elements: {$ref: "#/$defs/elements"}
      table_5_3_elastic:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, n_elements, static_offset]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          n_elements: {$ref: "#/$defs/elements"}
          static_offset: {$ref: "#/$defs/static_offset"}
      table_5_6:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, n_elements, static_offset]
        properties:
          a: {$ref: "#/$defs/position"}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          n_elements: {$ref: "#/$defs/elements"}
          static_offset: {$ref: "#/$defs/static_offset"}
      fig_5_5:
        type: object
        additionalProperties: false
        required: [n_points, n_elements]
        properties:
          n_points: {type: integer, minimum: 2, maximum: 100000}
          n_elements: {$ref: "#/$defs/elements"}
      root_offset_sensitivity:
        type: object
        additionalProperties: false
        required: [root_offsets, n_elements, static_offset]
        properties:
          root_offsets: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.3}}
          n_elements: {$ref: "#/$defs/elements"}
          static_offset: {$ref: "#/$defs/static_offset"}
      root_identification:
        type: object
        additionalProperties: false
        required: [split_name, cross_validation_split, bounds, sigma, n_starts, profile_points, n_elements, static_offset]
        properties:
          split_name: {enum: [rigid, alternate, rigid_odd, elastic_odd, elastic_even]}
          cross_validation_split: {enum: [rigid, alternate, rigid_odd, elastic_odd, elastic_even]}
          bounds:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, minimum: 0, maximum: 0.3}
          sigma: {$ref: "#/$defs/sigma_model"}
          n_starts: {type: integer, minimum: 1, maximum: 1000}
          profile_points: {type: integer, minimum: 3, maximum: 10000}
          n_elements: {$ref: "#/$defs/elements"}
          static_offset: {$ref: "#/$defs/static_offset"}
      figures:
        type: object
        additionalProperties: false
        required: [s5_modes, s5_tip, s5_absorber, s5_root, s5_spanwise, s5_hub, sd_frf]
        properties:
          s5_modes:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-5]}
          s5_tip:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-6, 5-7, 5-8, 5-9, 5-10, 5-11, 5-12, 5-13, 5-14, 5-114]}
          s5_absorber:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-15, 5-16, 5-17, 5-18, 5-19, 5-20, 5-21, 5-22, 5-23, 5-115]}
          s5_root:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-24, 5-25, 5-26, 5-27, 5-28, 5-29, 5-30, 5-31, 5-32, 5-33, 5-34, 5-35, 5-36, 5-37, 5-38, 5-39, 5-40, 5-41, 5-42, 5-43, 5-44, 5-45, 5-46, 5-47, 5-48, 5-49, 5-50, 5-51, 5-52, 5-53, 5-54, 5-55, 5-56, 5-57, 5-58, 5-59, 5-60, 5-61, 5-62, 5-63, 5-64, 5-65, 5-66, 5-67, 5-68, 5-116, 5-117, 5-118, 5-119, 5-120]}
          s5_spanwise:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-69, 5-70, 5-71, 5-72, 5-73, 5-74, 5-75, 5-76, 5-77, 5-78, 5-79, 5-80, 5-81, 5-82, 5-83, 5-84, 5-85, 5-86, 5-87, 5-88, 5-89, 5-90, 5-91, 5-92, 5-93, 5-94, 5-95, 5-121, 5-122, 5-123]}
          s5_hub:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [5-96, 5-97, 5-98, 5-99, 5-100, 5-101, 5-102, 5-103, 5-104, 5-105, 5-106, 5-107, 5-108, 5-109, 5-110, 5-111, 5-112, 5-113, 5-124, 5-125]}
          sd_frf:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [D-1, D-2]}
      response:
        type: object
        additionalProperties: false
        required: [bo105_trim, hart1_trim, trim_identification, hart1_tail_counterexample,
                   hart1_collective_counterexample, bo105_sweep, hart1_sweep,
                   waterbed]
        properties:
          bo105_trim: {$ref: "#/$defs/trim"}
          hart1_trim: {$ref: "#/$defs/trim"}
          trim_identification:   # rotorabs.studies.identify_s5_trim.bo105_study
            type: object
            additionalProperties: false
            required: [n_grid, n_starts, profile_points]
            properties:
              n_grid: {type: integer, minimum: 4, maximum: 50}
              n_starts: {type: integer, minimum: 1, maximum: 50}
              profile_points: {type: integer, minimum: 0, maximum: 201}
          hart1_tail_counterexample:   # rotorabs.studies.identify_s5_hart1.tail_thrust_counterexample
            type: object
            additionalProperties: false
            required: [weights_n, induced_factors, profile_factors]
            properties:
              weights_n: {type: array, minItems: 1, items: {type: number, minimum: 2000, maximum: 4500}}
              induced_factors:
                type: array
                minItems: 2
                maxItems: 2
                items: {type: number, minimum: 1, maximum: 5}
              profile_factors:
                type: array
                minItems: 2
                maxItems: 2
                items: {type: number, minimum: 0.5, maximum: 5}
          hart1_collective_counterexample:   # rotorabs.studies.identify_s5_hart1.collective_counterexample
            type: object
            additionalProperties: false
            required: [weights_n, n_elements, n_modes, n_harmonics, validation_n_elements]
            properties:
              weights_n: {type: array, minItems: 1, items: {type: number, minimum: 2000, maximum: 4500}}
              n_elements: {type: integer, minimum: 2, maximum: 60}
              n_modes: {type: integer, minimum: 2, maximum: 30}
              n_harmonics: {type: integer, minimum: 5, maximum: 12}
              validation_n_elements: {type: integer, minimum: 2, maximum: 60}
          bo105_sweep: {$ref: "#/$defs/absorber_sweep"}
          hart1_sweep: {$ref: "#/$defs/absorber_sweep"}
          waterbed:   # elastic blade FRF with and without the absorber (Appendix D)
            type: object
            additionalProperties: false
            required: [a, zeta_a, alpha_m, frequency_max, n_frequency, n_fine, fine_max, n_elements]
            properties:
              a: {$ref: "#/$defs/position"}
              zeta_a: {$ref: "#/$defs/damping"}
              alpha_m: {$ref: "#/$defs/mass_ratio"}
              frequency_max: {$ref: "#/$defs/positive"}
              n_frequency: {type: integer, minimum: 2, maximum: 1000000}
              n_fine: {type: integer, minimum: 2, maximum: 1000000}
              fine_max: {$ref: "#/$defs/positive"}
              n_elements: {$ref: "#/$defs/elements"}
  se:
    type: object
    additionalProperties: false
    required: [table_e_1, response, comparison, figures]
    properties:
      response:   # lag-only blade under a tip force (rotorabs.studies.se.response)
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f, static_offset, n_elements, n_harmonics, n_psi, n_r]
        properties:
          a: {$ref: "#/$defs/position"}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          alpha_f: {$ref: "#/$defs/positive"}
          static_offset: {$ref: "#/$defs/static_offset"}
          n_elements: {$ref: "#/$defs/elements"}
          n_harmonics: {$ref: "#/$defs/count"}
          n_psi: {type: integer, minimum: 2, maximum: 100000}
          n_r: {type: integer, minimum: 2, maximum: 100000}
      comparison:   # stiffened elastic blade vs the rigid 2-dof model (rotorabs.studies.se.comparison)
        type: object
        additionalProperties: false
        required: [nu_zeta, ei_stiff, n_elements, tip_amplitude_in]
        properties:
          nu_zeta: {$ref: "#/$defs/positive"}
          ei_stiff: {$ref: "#/$defs/positive"}
          n_elements: {$ref: "#/$defs/elements"}
          tip_amplitude_in: {$ref: "#/$defs/positive"}
      figures:
        type: object
        additionalProperties: false
        required: [se_comparison, se_response]
        properties:
          se_comparison:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [E-3]}
          se_response:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [E-4, E-5, E-6, E-7, E-8, E-9, E-10, E-11, E-12, E-13, E-14]}
      table_e_1:
        type: object
        additionalProperties: false
        required: [n_elements]
        properties:
          n_elements: {$ref: "#/$defs/elements"}
  s6:
    type: object
    additionalProperties: false
    required: [fluid_elastic, fluid_elastic_limits, nonlinear_spring, kink_counterexample, euler_spring, figures]
    properties:
      fluid_elastic:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f, mu_t, G, nu_zeta]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          alpha_f: {$ref: "#/$defs/positive"}
          mu_t: {$ref: "#/$defs/positive_range"}
          G: {allOf: [{$ref: "#/$defs/range"}, {properties: {start: {type: number, minimum: 1}}}]}
          nu_zeta: {$ref: "#/$defs/positive"}
      fluid_elastic_limits:
        type: object
        additionalProperties: false
        required: [static_limit, mu_t_max]
        properties:
          static_limit: {$ref: "#/$defs/positive"}
          mu_t_max: {$ref: "#/$defs/positive"}
      nonlinear_spring:
        type: object
        additionalProperties: false
        required: [a, alpha_m, zeta_a, nu_zeta, x_static, t_end, t_impulse]
        properties:
          a: {$ref: "#/$defs/position"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          zeta_a: {$ref: "#/$defs/damping"}
          nu_zeta: {$ref: "#/$defs/positive"}
          x_static: {$ref: "#/$defs/positive"}
          t_end: {$ref: "#/$defs/positive"}
          t_impulse: {$ref: "#/$defs/positive"}
      kink_counterexample:
        type: object
        additionalProperties: false
        required: [kink_fractions]
        properties:
          kink_fractions: {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/positive"}}
      euler_spring:
        type: object
        additionalProperties: false
        required: [a, alpha_m, zeta_a, nu_zeta]
        properties:
          a: {$ref: "#/$defs/position"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          zeta_a: {$ref: "#/$defs/damping"}
          nu_zeta: {$ref: "#/$defs/positive"}
      figures:
        type: object
        additionalProperties: false
        required: [s6_nonlinear_spring, s6_euler_spring, s6_fluid_elastic]
        properties:
          s6_nonlinear_spring:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [6-3, 6-4, 6-5]}
          s6_euler_spring:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [6-7, 6-euler-spinup]}
          s6_fluid_elastic:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [6-fluid-elastic-map]}
  s7:
    type: object
    additionalProperties: false
    required: [energy, power_map, figures]
    properties:
      energy:
        type: object
        additionalProperties: false
        required: [a, alpha_m, zeta_a, alpha_f, nu_zeta, lag_amplitude_deg, power_frequency_hz]
        properties:
          a: {$ref: "#/$defs/position"}
          alpha_m: {$ref: "#/$defs/mass_ratio"}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_f: {$ref: "#/$defs/positive"}
          nu_zeta: {$ref: "#/$defs/positive"}
          lag_amplitude_deg: {$ref: "#/$defs/positive"}
          power_frequency_hz: {$ref: "#/$defs/positive"}
      power_map:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, alpha_f, nu_zeta, lag_amplitude_deg]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
          alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/mass_ratio"}}
          alpha_f: {$ref: "#/$defs/positive_range"}
          nu_zeta: {$ref: "#/$defs/positive"}
          lag_amplitude_deg: {$ref: "#/$defs/positive"}
      figures:
        type: object
        additionalProperties: false
        required: [s7_energy]
        properties:
          s7_energy:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [7-energy-cycle, 7-power-map]}
  beyond:
    type: object
    additionalProperties: false
    required: [hammond, design, failures, articulated, spinup, vibration, harvesting, figures]
    properties:
      hammond:
        type: object
        additionalProperties: false
        required: [rotor_speed, hub_mass_includes_blades, step_rate, hill_harmonics, hill_every]
        properties:
          rotor_speed: {$ref: "#/$defs/positive_range"}   # rad/s
          hub_mass_includes_blades: {type: boolean}
          step_rate: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          hill_harmonics: {type: integer, minimum: 1, maximum: 16}
          hill_every: {type: integer, minimum: 1}
      design:
        type: object
        additionalProperties: false
        required: [reference, fronts, named, ground_resonance, elastic, response, response_front]
        properties:
          reference:
            type: object
            additionalProperties: false
            required: [stroke_limit, nu_zeta, zeta_L, seed, restarts]
            properties:
              stroke_limit: {$ref: "#/$defs/positive"}
              nu_zeta: {$ref: "#/$defs/positive"}
              zeta_L: {$ref: "#/$defs/damping"}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 1, maximum: 100}
          fronts:
            type: object
            additionalProperties: false
            required: [stroke_limits, alpha_m_limits, n_sample_log2, nu_zeta, zeta_L, seed, restarts, passes, polish]
            properties:
              stroke_limits: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
              alpha_m_limits: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              n_sample_log2: {type: integer, minimum: 4, maximum: 20}
              nu_zeta: {$ref: "#/$defs/positive"}
              zeta_L: {$ref: "#/$defs/damping"}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 1, maximum: 100}
              passes: {type: integer, minimum: 0, maximum: 10}
              polish: {type: boolean}
          named:   # rotorabs.studies.beyond_design.named_designs (names: the S2 vocabulary, s2_quantities)
            type: object
            additionalProperties: false
            required: [problems, nu_zeta, zeta_L, seed, restarts]
            properties:
              problems:
                type: object
                minProperties: 1
                propertyNames: {pattern: "^s2_[a-z0-9_]+$"}   # a label names its model, like s2_min_damping_stroke2
                additionalProperties:
                  type: object
                  additionalProperties: false
                  required: [objective, constraints]
                  properties:
                    objective:
                      type: object
                      additionalProperties: false
                      required: [name, sense]
                      properties:
                        name: {enum: [min_damping_ratio, absorber_stroke_per_lag_degree, static_offset]}
                        sense: {enum: [maximise, minimise]}
                    constraints:
                      type: object
                      propertyNames: {enum: [min_damping_ratio, absorber_stroke_per_lag_degree, static_offset, a,
                                             zeta_a, alpha_m, alpha_f]}
                      additionalProperties:
                        type: object
                        additionalProperties: false
                        minProperties: 1
                        properties:
                          lower: {type: number}
                          upper: {type: number}
                    bounds:
                      type: object
                      additionalProperties: false
                      properties:
                        a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/position"}}
                        zeta_a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/damping"}}
                        alpha_m: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive_fraction"}}
                        alpha_f: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}}
              nu_zeta: {$ref: "#/$defs/positive"}
              zeta_L: {$ref: "#/$defs/damping"}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 1, maximum: 100}
          elastic:   # rotorabs.studies.beyond_elastic_design (names: its OBJECTIVES, CONSTRAINTS)
            type: object
            additionalProperties: false
            required: [bounds, objective, constraints, alpha_m_limits, n_elements, static_offset, seed, restarts, tol,
                       popsize, refine, passes, polish]
            properties:
              bounds:
                type: object
                additionalProperties: false
                required: [a, zeta_a, alpha_m, alpha_f]
                properties:
                  a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/position"}}
                  zeta_a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/damping"}}
                  alpha_m: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive_fraction"}}
                  alpha_f: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}}
              objective:
                type: object
                additionalProperties: false
                required: [name, sense]
                properties:
                  name: {enum: [elastic_lag_damping_ratio, elastic_min_damping_ratio]}
                  sense: {enum: [maximise, minimise]}
              constraints:
                type: object
                propertyNames: {enum: [elastic_lag_damping_ratio, elastic_min_damping_ratio, stiffness_ratio, alpha_m]}
                additionalProperties:
                  type: object
                  additionalProperties: false
                  minProperties: 1
                  properties:
                    lower: {type: number}
                    upper: {type: number}
              alpha_m_limits: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              n_elements: {type: integer, minimum: 2, maximum: 40}
              static_offset: {type: number, minimum: 0, maximum: 0.5}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 0, maximum: 100}
              tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
              popsize: {type: integer, minimum: 2, maximum: 100}
              refine: {type: integer, minimum: 0, maximum: 20}
              passes: {type: integer, minimum: 0, maximum: 10}
              polish: {type: boolean}
          response:   # rotorabs.studies.beyond_response_design (names: its OBJECTIVES, CONSTRAINTS)
            type: object
            additionalProperties: false
            required: [bounds, objective, constraints, n_psi, seed, restarts, tol, popsize, refine, maxiter, polish]
            properties:
              bounds:
                type: object
                additionalProperties: false
                required: [a, zeta_a, alpha_m, alpha_f]
                properties:
                  a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/position"}}
                  zeta_a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/damping"}}
                  alpha_m: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive_fraction"}}
                  alpha_f: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}}
              objective:
                type: object
                additionalProperties: false
                required: [name, sense]
                properties:
                  name: {enum: [hub_load_index, absorber_stroke, elastic_lag_damping_ratio, elastic_min_damping_ratio]}
                  sense: {enum: [maximise, minimise]}
              constraints:
                type: object
                propertyNames: {enum: [hub_load_index, absorber_stroke, elastic_lag_damping_ratio, elastic_min_damping_ratio,
                                       stiffness_ratio, alpha_m]}
                additionalProperties:
                  type: object
                  additionalProperties: false
                  minProperties: 1
                  properties:
                    lower: {type: number}
                    upper: {type: number}
              n_psi: {type: integer, minimum: 8, maximum: 720}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 0, maximum: 100}
              tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
              popsize: {type: integer, minimum: 2, maximum: 100}
              refine: {type: integer, minimum: 0, maximum: 20}
              maxiter: {type: integer, minimum: 1, maximum: 1000}
              polish: {type: boolean}
          response_front:   # rotorabs.studies.beyond_response_design.response_front (bounds, n_psi: response)
            type: object
            additionalProperties: false
            required: [hub_load_limits, constraints, seed, tol, popsize, refine, maxiter, passes]
            properties:
              hub_load_limits: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
              constraints:
                type: object
                propertyNames: {enum: [absorber_stroke, elastic_lag_damping_ratio, elastic_min_damping_ratio,
                                       stiffness_ratio, alpha_m]}
                additionalProperties:
                  type: object
                  additionalProperties: false
                  minProperties: 1
                  properties:
                    lower: {type: number}
                    upper: {type: number}
              seed: {type: integer, minimum: 0}
              tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
              popsize: {type: integer, minimum: 2, maximum: 100}
              refine: {type: integer, minimum: 0, maximum: 20}
              maxiter: {type: integer, minimum: 1, maximum: 1000}
              passes: {type: integer, minimum: 0, maximum: 10}
          ground_resonance:   # rotorabs.studies.beyond_ground_resonance_design (names: its OBJECTIVES, CONSTRAINTS)
            type: object
            additionalProperties: false
            required: [rpm, design_rpm, bounds, objective, constraints, alpha_m_limits, failures, failure_tol, seed,
                       restarts, popsize, refine, passes, polish]
            properties:
              rpm: {$ref: "#/$defs/positive_range"}
              design_rpm: {$ref: "#/$defs/positive"}
              bounds:
                type: object
                additionalProperties: false
                required: [a, zeta_a, alpha_m]
                properties:
                  a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/position"}}
                  zeta_a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/damping"}}
                  alpha_m: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive_fraction"}}
              objective:
                type: object
                additionalProperties: false
                required: [name, sense]
                properties:
                  name: {enum: [ground_resonance_margin, min_damping_ratio, min_damping_ratio_over_rpm, failure_margin]}
                  sense: {enum: [maximise, minimise]}
              constraints:
                type: object
                propertyNames: {enum: [ground_resonance_margin, min_damping_ratio, min_damping_ratio_over_rpm, failure_margin,
                                       alpha_m]}
                additionalProperties:
                  type: object
                  additionalProperties: false
                  minProperties: 1
                  properties:
                    lower: {type: number}
                    upper: {type: number}
              alpha_m_limits: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              failures:
                type: array
                minItems: 1
                uniqueItems: true
                items: {enum: [spring_broken, damper_failed, jammed, mass_separated]}
              failure_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
              seed: {type: integer, minimum: 0}
              restarts: {type: integer, minimum: 1, maximum: 100}
              popsize: {type: integer, minimum: 3, maximum: 100}
              refine: {type: integer, minimum: 1, maximum: 20}
              passes: {type: integer, minimum: 0, maximum: 10}
              polish: {type: boolean}
      failures:
        type: object
        additionalProperties: false
        required: [stability, spread]
        properties:
          stability:
            type: object
            additionalProperties: false
            required: [rpm, a, zeta_a, alpha_m, tuning_rpm, stop_position]
            properties:
              rpm: {$ref: "#/$defs/positive_range"}
              a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
              zeta_a: {type: array, minItems: 1, items: {$ref: "#/$defs/damping"}}
              alpha_m: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              tuning_rpm: {$ref: "#/$defs/positive"}
              stop_position: {$ref: "#/$defs/positive_fraction"}
          spread:
            type: object
            additionalProperties: false
            required: [rpm, a, zeta_a, alpha_m, sigmas, n_samples, seed]
            properties:
              rpm: {$ref: "#/$defs/positive_range"}
              a: {$ref: "#/$defs/position"}
              zeta_a: {$ref: "#/$defs/damping"}
              alpha_m: {$ref: "#/$defs/positive_fraction"}
              sigmas: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1}}
              n_samples: {type: integer, minimum: 1, maximum: 100000}
              seed: {type: integer, minimum: 0}
      articulated:
        type: object
        additionalProperties: false
        required: [map, minimum_mass]
        properties:
          map:
            type: object
            additionalProperties: false
            required: [rotor_speed, mass_ratio, station, damping_ratio, divergence_ratio]
            properties:
              rotor_speed: {$ref: "#/$defs/positive_range"}
              mass_ratio: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              station: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 10}}   # m
              damping_ratio: {$ref: "#/$defs/positive"}
              divergence_ratio: {type: number, exclusiveMinimum: 1, maximum: 10}
          minimum_mass:
            type: object
            additionalProperties: false
            required: [rotor_speed, mass_ratio, station, damping_ratio, divergence_ratio, lag_amplitude,
                       bisection_steps]
            properties:
              rotor_speed: {$ref: "#/$defs/positive_range"}
              mass_ratio: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_fraction"}}
              station: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 10}}
              damping_ratio: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
              divergence_ratio: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 1, maximum: 10}}
              lag_amplitude: {$ref: "#/$defs/positive"}   # deg
              bisection_steps: {type: integer, minimum: 0, maximum: 50}
      spinup:
        type: object
        additionalProperties: false
        required: [ramp_times, stroke_limit]
        properties:
          ramp_times: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 600}}
          stroke_limit: {$ref: "#/$defs/positive_fraction"}
      vibration:
        type: object
        additionalProperties: false
        required: [a, zeta_a, alpha_m, n_alpha_f, n_psi]
        properties:
          a: {type: array, minItems: 1, items: {$ref: "#/$defs/position"}}
          zeta_a: {$ref: "#/$defs/damping"}
          alpha_m: {$ref: "#/$defs/positive_fraction"}
          n_alpha_f: {type: integer, minimum: 2, maximum: 101}
          n_psi: {type: integer, minimum: 8, maximum: 720}
      harvesting:
        type: object
        additionalProperties: false
        required: [damping_sweep, flight]
        properties:
          damping_sweep:
            type: object
            additionalProperties: false
            required: [load_resistance, force_constant, a, alpha_m, zeta_a, alpha_f, nu_zeta, lag_amplitude_deg]
            properties:
              load_resistance: {$ref: "#/$defs/positive_range"}   # ohm
              force_constant: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}   # N/A
              a: {$ref: "#/$defs/position"}
              alpha_m: {$ref: "#/$defs/positive_fraction"}
              zeta_a: {$ref: "#/$defs/damping"}
              alpha_f: {$ref: "#/$defs/positive"}
              nu_zeta: {$ref: "#/$defs/positive"}
              lag_amplitude_deg: {$ref: "#/$defs/positive"}
          flight:
            type: object
            additionalProperties: false
            required: [n_harmonics]
            properties:
              n_harmonics: {type: integer, minimum: 1, maximum: 5}   # the S5 harmonic balance keeps 5
      figures:
        type: object
        additionalProperties: false
        required: [beyond_hammond, beyond_design, beyond_failures, beyond_articulated, beyond_harvesting,
                   beyond_vibration, beyond_spinup]
        properties:
          beyond_spinup:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-spinup]}
          beyond_vibration:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-vibration-tradeoff]}
          beyond_response_design:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-response-design]}
          beyond_design:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-design-front]}
          beyond_ground_resonance_design:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-ground-resonance-front]}
          beyond_elastic_design:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-elastic-design]}
          beyond_failures:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-failures-stability, beyond-failures-spread]}
          beyond_articulated:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-articulated-absorbers]}
          beyond_hammond:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-hammond-stability]}
          beyond_harvesting:
            allOf:
              - $ref: "#/$defs/figure_list"
              - items: {enum: [beyond-harvesting-load, beyond-harvesting-flight]}
