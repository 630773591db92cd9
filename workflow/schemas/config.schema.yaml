$schema: "http://json-schema.org/draft-07/schema#"
description: hydem study configuration (config/README.md documents every key)
type: object
additionalProperties: false
required: [preset, threads, sand, packing, densities, triaxial, figures]
definitions:
  pos: {type: number, exclusiveMinimum: 0}
  timestep:      # a run's step rule, as the scene's `timestep` (hydem checks the same ranges)
    oneOf:
      - type: object
        additionalProperties: false
        required: [method, safety]
        properties:
          method: {const: rayleigh}
          safety: {type: number, exclusiveMinimum: 0, maximum: 1}
      - type: object
        additionalProperties: false
        required: [method, safety]
        properties:
          method: {const: stiffness}
          safety: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 2}
  ac_settings:   # the settings of one accuracy-cost run
    type: object
    additionalProperties: false
    properties:
      safety: {type: number, exclusiveMinimum: 0, maximum: 1}
      stiffness: {type: number, minimum: 0, exclusiveMaximum: 2}
      mass_scaling: {type: number, minimum: 1}
      inertial: {type: number, exclusiveMinimum: 0}
      damping: {type: number, minimum: 0, exclusiveMaximum: 1}
      skin: {type: number, exclusiveMinimum: 0}
      grains: {type: integer, minimum: 2}
      threads: {type: integer, minimum: 1, maximum: 256}
  klist: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 2}, minItems: 1}
  density: {type: string, pattern: "^[a-z]+$"}
  reference:
    type: object
    additionalProperties: false
    properties:
      safety: {type: [number, string]}
      stiffness: {type: [number, string]}
      mass_scaling: {type: [number, string]}
      inertial: {type: [number, string]}
      damping: {type: [number, string]}
      skin: {type: [number, string]}
      grains: {type: [number, string]}
      threads: {type: [number, string]}
  sweeps:
    type: object
    additionalProperties: false
    properties:
      safety: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      stiffness: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 2}}
      mass_scaling: {type: array, items: {type: number, minimum: 1}}
      inertial: {type: array, items: {type: number, exclusiveMinimum: 0}}
      damping: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}}
      skin: {type: array, items: {type: number, exclusiveMinimum: 0}}
      grains: {type: array, items: {type: integer, minimum: 2}}
      threads: {type: array, items: {type: integer, minimum: 1, maximum: 256}}
properties:
  preset: {type: string, pattern: "^[a-z0-9_-]+$"}
  threads: {type: integer, minimum: 1, maximum: 256}
  build_dir: {type: string}
  realizations: {type: integer, minimum: 1, maximum: 100}   # independent sand packings (seeds sand.seed ... + R - 1)
  sand:
    type: object
    additionalProperties: false
    required: [count, d_min, d_max, seed]
    properties:
      count: {type: integer, minimum: 2}
      d_min: {$ref: "#/definitions/pos"}
      d_max: {$ref: "#/definitions/pos"}
      seed: {type: integer, minimum: 0}
  packing:
    type: object
    additionalProperties: false
    required: [initial_porosity]
    properties:
      initial_porosity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  densities:
    type: object
    additionalProperties: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  clump_fraction:
    type: object
    additionalProperties: {type: number, minimum: 0, maximum: 1}
  triaxial:
    type: object
    additionalProperties: false
    required: [strain_rate, end_strain, record_every, checkpoint_every, timestep, damping, hydrate_mass_scaling]
    properties:
      strain_rate: {$ref: "#/definitions/pos"}
      end_strain: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      record_every: {$ref: "#/definitions/pos"}
      checkpoint_every: {$ref: "#/definitions/pos"}
      timestep: {$ref: "#/definitions/timestep"}
      damping: {type: number, minimum: 0, exclusiveMaximum: 1}
      hydrate_mass_scaling: {type: number, minimum: 1}
  watchdog_overlap:
    type: object
    additionalProperties: false
    required: [at_1mpa, max]
    properties:
      at_1mpa: {type: number, exclusiveMinimum: 0, maximum: 1}
      max: {type: number, exclusiveMinimum: 0, maximum: 1}
  accuracy_cost:
    type: object
    additionalProperties: false
    required: [sample, end_strain, record_every, cases, defaults, sweeps, reference]
    properties:
      study: {type: string, pattern: "^[a-z][a-z0-9_]*$"}   # results/<preset>/<study>/, docs/<study>.md
      run_cases: {type: array, minItems: 1, items: {type: string}}   # run only these cases
      sample: {type: string, pattern: "^[a-z]+_[0-9.]+MPa$"}
      end_strain: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      record_every: {$ref: "#/definitions/pos"}
      checkpoint_every: {$ref: "#/definitions/pos"}
      reserve_cores: {type: integer, minimum: 1, maximum: 256}
      tolerance:
        type: object
        additionalProperties: false
        required: [relative, absolute]
        properties:
          relative: {$ref: "#/definitions/pos"}
          absolute: {$ref: "#/definitions/pos"}
      cases:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [variant]
          properties:
            variant: {type: string, pattern: "^(clean|k[0-9.]+_d[0-9.]+)$"}
            sweeps: {$ref: "#/definitions/sweeps"}
            reference: {$ref: "#/definitions/reference"}
            defaults: {$ref: "#/definitions/ac_settings"}   # this case's overrides
      defaults:
        allOf:
          - {$ref: "#/definitions/ac_settings"}
          - required: [safety, stiffness, mass_scaling, inertial, damping, skin, grains, threads]
      sweeps: {$ref: "#/definitions/sweeps"}
      realizations: {type: integer, minimum: 1, maximum: 100}   # default: the preset's realizations
      reference: {$ref: "#/definitions/reference"}
  rolling_study:            # workflow/rules/rolling_study.smk (docs/rolling-resistance.md)
    type: object
    additionalProperties: false
    required: [sample, variant, end_strain, record_every, checkpoint_every, inertial, rolling_friction, damping]
    properties:
      sample: {type: string, pattern: "^[a-z]+_[0-9.]+MPa$"}
      variant: {type: string, pattern: "^k[0-9.]+_d[0-9.]+$"}
      end_strain: {type: number, exclusiveMinimum: 0, maximum: 1}
      stop_after_peak: {type: number, minimum: 0, exclusiveMaximum: 1}
      record_every: {type: number, exclusiveMinimum: 0, maximum: 1}
      checkpoint_every: {type: number, exclusiveMinimum: 0, maximum: 1}
      inertial: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      rolling_friction: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1}}
      damping: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 1}}
      lock: {type: boolean}
      timestep: {$ref: "#/definitions/timestep"}
      realizations: {type: integer, minimum: 1, maximum: 100}   # default: the preset's realizations
  quasi_static:             # workflow/rules/quasi_static.smk (docs/quasi-static.md)
    type: object
    additionalProperties: false
    required: [sample, variant, end_strain, record_every, checkpoint_every, inertial, laws, mass_scaling]
    properties:
      sample: {type: string, pattern: "^[a-z]+_[0-9.]+MPa$"}
      variant: {type: string, pattern: "^k[0-9.]+_d[0-9.]+$"}
      end_strain: {type: number, exclusiveMinimum: 0, maximum: 1}
      stop_after_peak: {type: number, minimum: 0, exclusiveMaximum: 1}
      record_every: {type: number, exclusiveMinimum: 0, maximum: 1}
      checkpoint_every: {type: number, exclusiveMinimum: 0, maximum: 1}
      inertial: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      laws:                 # name -> damping law (workflow/scripts/quasi_static_plan.py)
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[a-z]+[0-9.]*$"}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            local_damping: {type: number, minimum: 0, exclusiveMaximum: 1}
            acts_on: {enum: [translation_and_rotation, translation]}
            dashpot: {type: number, exclusiveMinimum: 0, maximum: 1}
      mass_scaling: {type: number, minimum: 1}
      mass_study:
        type: object
        additionalProperties: false
        required: [mass_scaling, laws, inertial]
        properties:
          mass_scaling: {type: array, minItems: 1, items: {type: number, minimum: 1}}
          laws: {type: array, minItems: 1, items: {type: string}}
          inertial: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
      timestep: {$ref: "#/definitions/timestep"}
      realizations: {type: integer, minimum: 1, maximum: 100}   # default: the preset's realizations
  extra_runs:
    type: array
    items: {type: array, items: {type: string}, minItems: 2, maxItems: 2}
  figures:
    type: object
    additionalProperties: false
    required: [fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12]
    properties:
      fig04:
        type: object
        additionalProperties: false
        required: [densities, stress_mpa, k]
        properties:
          enabled: {type: boolean}
          densities: {type: array, items: {$ref: "#/definitions/density"}, minItems: 1}
          stress_mpa: {$ref: "#/definitions/pos"}
          k: {$ref: "#/definitions/klist"}
      fig05:
        type: object
        additionalProperties: false
        required: [density, stress_mpa, k, delta]
        properties:
          enabled: {type: boolean}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {$ref: "#/definitions/pos"}
          k: {type: number, exclusiveMinimum: 0}
          delta: {type: array, items: {type: number, minimum: 0}, minItems: 1}
      fig06:
        type: object
        additionalProperties: false
        required: [density, stress_mpa, k, delta]
        properties:
          enabled: {type: boolean}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {$ref: "#/definitions/pos"}
          k: {$ref: "#/definitions/klist"}
          delta: {type: number, minimum: 0}
      fig07: &participation
        type: object
        additionalProperties: false
        required: [density, stress_mpa, participation, k]
        properties:
          enabled: {type: boolean}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {$ref: "#/definitions/pos"}
          participation: {type: number, exclusiveMinimum: 0, maximum: 1}
          k: {$ref: "#/definitions/klist"}
          paper_delta: {type: array, items: {type: number}}
      fig08: *participation
      fig09:
        type: object
        additionalProperties: false
        required: [density, stress_mpa, k, delta]
        properties:
          enabled: {type: boolean}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {type: array, items: {$ref: "#/definitions/pos"}, minItems: 2}
          k: {$ref: "#/definitions/klist"}
          delta: {type: number, minimum: 0}
          # axial strain past the peak at which the hydrate runs used by this figure alone
          # stop (0 or absent: run to the end strain)
          stop_after_peak: {type: number, minimum: 0, exclusiveMaximum: 1}
      fig10: *participation
      fig11:
        type: object
        additionalProperties: false
        required: [density, stress_mpa, k, delta]
        properties:
          enabled: {type: boolean}
          note: {type: string}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {$ref: "#/definitions/pos"}
          k: {type: number, exclusiveMinimum: 0}
          delta: {type: number, minimum: 0}
      fig12:
        type: object
        additionalProperties: false
        required: [density, stress_mpa, participation]
        properties:
          enabled: {type: boolean}
          density: {$ref: "#/definitions/density"}
          stress_mpa: {$ref: "#/definitions/pos"}
          participation: {type: number, exclusiveMinimum: 0, maximum: 1}
