$schema: "https://json-schema.org/draft/2020-12/schema"
title: rotorabs input scenario (config/scenarios/<name>.yaml)
description: >-
  Another set of inputs for the thesis studies, run beside the stated one (results/<name>/...). Each
  identified input names where it goes in the configuration, its value and standard uncertainty, the
  job that identified it and the thesis claims it was fitted to and those that test it (disjoint).
  Each explained entry names thesis claims that no input reconciles and the identification dataset whose
  computed status (variable status over claim) shows why: a thesis inconsistency or a counter-example.
  The overlay (merged onto the run's configuration) is then checked against the study-matrix schema.
type: object
additionalProperties: false
required: [description, identified, overlay]
properties:
  description: {type: string, minLength: 1}
  identified:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [key, value, uncertainty, unit, identified_by, fitted, validation]
      properties:
        key: {type: string, pattern: "^[a-z0-9_]+(\\.[a-z0-9_]+)+$"}   # dotted path in the configuration
        value: {type: number}
        uncertainty: {type: number, exclusiveMinimum: 0}              # standard uncertainty, same unit
        unit: {type: string, minLength: 1}                            # UDUNITS
        identified_by: {type: string, minLength: 1}                   # the rule and dataset that identified it
        fitted: {type: array, minItems: 1, items: {type: string, minLength: 1}, uniqueItems: true}
        validation: {type: array, items: {type: string, minLength: 1}, uniqueItems: true}
        note: {type: string}
        cross_validation:   # the same identification on the complementary split: it tests the fitted claims
          type: object
          additionalProperties: false
          required: [shown_by, dataset]
          properties:
            shown_by: {type: string, minLength: 1}                    # the rule that computes the dataset
            dataset: {type: string, pattern: "^results/identification/[A-Za-z0-9_.-]+\\.nc$"}
  explained:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [claims, shown_by, dataset, note]
      properties:
        claims: {type: array, minItems: 1, items: {type: string, minLength: 1}, uniqueItems: true}
        shown_by: {type: string, minLength: 1}                        # the rule that computes the dataset
        dataset: {type: string, pattern: "^results/identification/[A-Za-z0-9_.-]+\\.nc$"}
        note: {type: string, minLength: 1}
  overlay: {type: object, minProperties: 1}
