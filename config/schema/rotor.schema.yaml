$schema: "https://json-schema.org/draft/2020-12/schema"
title: rotorabs rotor data file (rotorabs/rotors/*.yaml, or a user's file named under rotors in the config)
description: Every value carries its units and its source.
type: object
required: [name, parameters]
additionalProperties: false
properties:
  name: {type: string}
  description: {type: string}
  notes: {type: array, items: {type: string}}
  parameters:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [value, units, source]
      properties:
        value: {type: number}
        units: {type: string}
        source: {type: string, minLength: 1}
        note: {type: string}
  tables:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [source, columns, units, rows]
      properties:
        source: {type: string, minLength: 1}
        columns: {type: array, minItems: 1, items: {type: string}}
        units: {type: object, additionalProperties: {type: string}}
        rows:
          type: array
          minItems: 1
          items: {type: array, items: {type: number}}
        note: {type: string}
