$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of the ARHC reproduction pipeline (config/config.yaml; config/README.md explains
  every key).  Unknown keys are errors so that a typo cannot silently fall back to a default.
type: object
additionalProperties: false
required: [run_label, output_dir, seeds, batch_size, scenarios, readings, traces, figures, bootstrap, claims, paper_values, tolerances, regression_bands, assumptions]

$defs:
  seeds:
    type: object
    additionalProperties: false
    required: [first, count]
    properties:
      # run files are named seedNNNN (four digits: arhc.run_result.MAX_SEED); common.smk also checks first + count
      first: {type: integer, minimum: 0, maximum: 9999, description: first seed number}
      count: {type: integer, minimum: 1, maximum: 10000, description: number of consecutive seeds}
  forest_settings:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]}
  intercept_settings:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [Case1, Case2, Case3, Case4]}
  standoff_settings:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [Adapt]}
  params:
    type: object
    description: overrides of arhc.sim.missions.default_params(scenario); keys checked by arhc
  forest_scenario:
    type: object
    additionalProperties: false
    required: [settings, params]
    properties:
      settings: {$ref: "#/$defs/forest_settings"}
      params: {$ref: "#/$defs/params"}
      seeds: {$ref: "#/$defs/seeds"}
  seed_list:
    type: array
    minItems: 1
    maxItems: 100   # a traced run writes ~50 kB and is kept in report/data: more is not a figure's input
    uniqueItems: true
    items: {type: integer, minimum: 0, maximum: 9999}
  snapshots:
    type: array
    minItems: 1
    maxItems: 12   # one panel each
    items: {type: number, exclusiveMinimum: 0, maximum: 1}
  trace_run:
    type: object
    additionalProperties: false
    required: [setting, seed]
    properties:
      setting: {type: string}
      seed: {type: integer, minimum: 0, maximum: 9999}
      snapshots: {$ref: "#/$defs/snapshots"}
  trace_seed:
    type: object
    additionalProperties: false
    required: [seed]
    properties:
      seed: {type: integer, minimum: 0, maximum: 9999}
      snapshots: {$ref: "#/$defs/snapshots"}

properties:
  # one line: it is the title of report/index.md and of the HTML report (escaped there, too)
  run_label: {type: string, minLength: 1, maxLength: 200, pattern: "^[^\\r\\n]+$"}
  # relative to the repository, or absolute to write outside it on purpose (arhc/config.py)
  output_dir: {type: string, minLength: 1, maxLength: 500, pattern: "^[^\\r\\n]+$"}
  seeds: {$ref: "#/$defs/seeds"}
  batch_size:
    type: object
    additionalProperties: false
    required: [grid, readings, traces]
    description: seeds per simulation job (a block of consecutive seed numbers), by kind of job
    properties:
      grid: {enum: [1, 10, 100]}
      readings: {enum: [1, 10, 100]}
      traces: {enum: [1, 10, 100]}
  scenarios:
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      nav-fixed: {$ref: "#/$defs/forest_scenario"}
      nav-mahalanobis: {$ref: "#/$defs/forest_scenario"}
      nav-info: {$ref: "#/$defs/forest_scenario"}
      exploration: {$ref: "#/$defs/forest_scenario"}
      intercept:
        type: object
        additionalProperties: false
        required: [settings, params]
        properties:
          settings: {$ref: "#/$defs/intercept_settings"}
          params: {$ref: "#/$defs/params"}
          seeds: {$ref: "#/$defs/seeds"}
      standoff:
        type: object
        additionalProperties: false
        required: [settings, params]
        properties:
          settings: {$ref: "#/$defs/standoff_settings"}
          params: {$ref: "#/$defs/params"}
          seeds: {$ref: "#/$defs/seeds"}
  readings:
    type: object
    additionalProperties: false
    required: [seeds, quantities]
    properties:
      seeds: {$ref: "#/$defs/seeds"}
      quantities:
        type: object
        description: unstated quantity -> its default, why, the scenarios it affects and its alternatives
        additionalProperties:
          type: object
          additionalProperties: false
          required: [default, why, scenarios, alternatives]
          properties:
            default: {type: string, minLength: 1, pattern: "^[^\\r\\n]+$"}
            why: {type: string, minLength: 1, pattern: "^[^\\r\\n]+$"}
            scenarios:
              type: array
              minItems: 1
              uniqueItems: true
              items: {enum: [nav-fixed, nav-mahalanobis, nav-info, exploration, intercept, standoff]}
            seeds: {$ref: "#/$defs/seeds"}
            alternatives:
              type: object
              minProperties: 1
              description: reading name (the `reading` wildcard) -> parameter overrides, checked by arhc
              propertyNames: {pattern: "^[a-z][a-z0-9-]*$"}
              additionalProperties: {type: object, minProperties: 1}
  closest:
    type: object
    additionalProperties: false
    required: [search_seeds, seeds, max_sweeps, scenarios, quantities]
    description: >-
      the search for the combination of readings closest to the paper's Tables 2, 4 and 6
      (`snakemake closest_reading`, not part of the default run; docs/readings.md#the-closest-reading)
    properties:
      search_seeds: {$ref: "#/$defs/seeds"}
      seeds: {$ref: "#/$defs/seeds"}
      max_sweeps: {type: integer, minimum: 1, maximum: 10}
      scenarios:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [nav-fixed, nav-mahalanobis, nav-info, exploration, intercept, standoff]}
      quantities:
        type: object
        minProperties: 1
        description: quantity -> its values in search order, `default` first, then names of readings
        additionalProperties:
          type: array
          minItems: 2
          uniqueItems: true
          items: {type: string, pattern: "^[a-z][a-z0-9-]*$"}
  traces:
    type: object
    additionalProperties: false
    properties:
      nav-fixed: &trace_forest
        type: object
        additionalProperties: false
        required: [settings, seeds]
        properties:
          settings: {$ref: "#/$defs/forest_settings"}
          seeds: {$ref: "#/$defs/seed_list"}
      nav-mahalanobis: *trace_forest
      nav-info: *trace_forest
      exploration: *trace_forest
      intercept:
        type: object
        additionalProperties: false
        required: [settings, seeds]
        properties:
          settings: {$ref: "#/$defs/intercept_settings"}
          seeds: {$ref: "#/$defs/seed_list"}
      standoff:
        type: object
        additionalProperties: false
        required: [settings, seeds]
        properties:
          settings: {$ref: "#/$defs/standoff_settings"}
          seeds: {$ref: "#/$defs/seed_list"}
  figures:
    type: object
    additionalProperties: false
    required: [dpi, fig05, fig09, fig10, fig11, fig12, fig13]
    properties:
      dpi: {type: integer, minimum: 50, maximum: 600}
      reading_beside: {type: string, description: "reading drawn beside the default in Figs. 6-8 (optional)"}
      fig05: {$ref: "#/$defs/trace_run"}
      fig09: {$ref: "#/$defs/trace_run"}
      fig10: {$ref: "#/$defs/trace_run"}
      fig11: {$ref: "#/$defs/trace_seed"}
      fig12: {$ref: "#/$defs/trace_seed"}
      fig13: {$ref: "#/$defs/trace_seed"}
  bootstrap:
    type: object
    additionalProperties: false
    required: [resamples, confidence, seed]
    properties:
      # the bootstrap draws resamples x seeds indices at once: 10^5 x 100 seeds is 80 MB (10^12: 730 TB)
      resamples: {type: integer, minimum: 100, maximum: 100000}
      confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      seed: {type: integer, minimum: 0, maximum: 4294967295}   # numpy's seed words are 32-bit
  claims:
    type: object
    additionalProperties: false
    required: [intercept_cap_m, peak_tolerance_s, peak_just_past_s, order_of_magnitude, in_view_majority, early_late_fraction, monotone_rel_tol, min_samples]
    properties:
      intercept_cap_m: {type: number, exclusiveMinimum: 0}
      peak_tolerance_s: {type: number, minimum: 0}
      peak_just_past_s: {type: number, minimum: 0}
      order_of_magnitude: {type: number, exclusiveMinimum: 1}
      in_view_majority: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      early_late_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      monotone_rel_tol: {type: number, minimum: 0}
      min_samples: {type: integer, minimum: 1, maximum: 10000}   # no more seeds than the grid holds
  paper_values: {type: string, minLength: 1}
  tolerances: {type: string, minLength: 1}
  regression_bands: {type: string, minLength: 1}
  assumptions:
    type: array
    maxItems: 200
    items: {type: string, minLength: 1, pattern: "^[^\\r\\n]+$"}   # one list item of the report each
