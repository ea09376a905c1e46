$schema: "https://json-schema.org/draft/2020-12/schema"
description: pcbench workflow configuration
type: object
required: [results, studies]
properties:
  results: {type: string, description: folder for run outputs and the report}
  threads: {type: integer, minimum: 1}
  studies:
    type: object
    # a study not listed below is a variant study: common `set`, named variants (case, method, set)
    additionalProperties: {$ref: "#/$defs/variant_study"}
    properties:
      dambreak_kinematics:
        type: object
        required: [set, variants, snapshot_times]
        properties:
          set: {type: object}
          snapshot_times: {type: array, items: {type: number, exclusiveMinimum: 0}}
          variants:
            type: object
            additionalProperties:
              type: object
              required: [method]
              properties:
                method: {type: string, enum: [sph, mps]}
                set: {type: object}
      viscosity_sweep:
        type: object
        required: [set]
        properties:
          set: {type: object}
          sph:
            type: object
            properties:
              alpha: {type: array, items: {type: number, minimum: 0}}
              schemes: {type: array, minItems: 1, items: {type: string}, description: "SPH scheme presets (methods/sph.py SCHEMES)"}
          mps:
            type: object
            properties:
              nu: {type: array, items: {type: number, exclusiveMinimum: 0}}
              schemes: {type: array, minItems: 1, items: {type: string}, description: "MPS scheme presets (methods/mps.py SCHEMES)"}
      hydrostatic:
        type: object
        required: [set, variants]
        properties:
          set: {type: object}
          variants:
            type: object
            additionalProperties:
              type: object
              required: [method]
              properties:
                method: {type: string, enum: [sph, mps]}
                set: {type: object}
      collision_sensitivity:
        type: object
        required: [set, variants]
        properties:
          set: {type: object}
          variants:
            type: object
            additionalProperties:
              type: object
              required: [method]
              properties:
                method: {type: string, enum: [sph, mps]}
                set: {type: object}
      buchner_pressure:
        type: object
        required: [set, variants]
        properties:
          set: {type: object}
          variants:
            type: object
            additionalProperties:
              type: object
              required: [method]
              properties:
                method: {type: string, enum: [sph, mps]}
                set: {type: object}
      efficiency:
        type: object
        required: [bench, accuracy]
        properties:
          bench:
            type: object
            required: [sizes, threads]
            properties:
              sizes: {type: array, items: {type: integer, minimum: 1}}
              threads: {type: array, items: {type: integer, minimum: 1}}
              repeats: {type: integer, minimum: 1}
              methods: {type: array, items: {type: string, enum: [sph, mps]}}
          accuracy:
            type: object
            required: [dp]
            properties:
              set: {type: object}
              dp: {type: array, items: {type: number, exclusiveMinimum: 0}}
              methods: {type: array, items: {type: string, enum: [sph, mps]}}
              schemes:
                type: object
                description: "per method, the scheme presets to run (methods/sph.py, methods/mps.py SCHEMES)"
                additionalProperties: {type: array, minItems: 1, items: {type: string}}
      runtime_error:
        type: object
        required: [grids]
        properties:
          set: {type: object}
          grids:
            type: object
            additionalProperties:
              type: object
              required: [case, dp]
              properties:
                case: {type: string}
                methods: {type: array, minItems: 1, items: {type: string, enum: [sph, mps]}}
                dp: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
                set: {type: object}
                grid:
                  type: object
                  additionalProperties: {type: array, minItems: 1}
      stability:
        type: object
        required: [maps]
        properties:
          set: {type: object}
          maps:
            type: object
            additionalProperties:
              type: object
              required: [case, grid]
              properties:
                case: {type: string}
                method: {type: string, enum: [sph, mps]}
                set: {type: object}
                grid:
                  type: object
                  minProperties: 1
                  additionalProperties: {type: array, minItems: 1}
$defs:
  variant_study:
    type: object
    required: [set, variants]
    properties:
      set: {type: object}
      variants:
        type: object
        additionalProperties:
          type: object
          required: [method]
          properties:
            case: {type: string}
            method: {type: string, enum: [sph, mps]}
            set: {type: object}
