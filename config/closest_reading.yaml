# Written by `snakemake closest_reading` (workflow/scripts/closest_reading.py); do not edit.
# The best combination of the search, run by the default pipeline as the reading `closest`
# (the Snakefile merges this file into the config; docs/readings.md#the-closest-reading).
readings:
  quantities:
    closest-reading:
      default: the default of every quantity
      why: 'The combination of readings that agrees best with the paper''s Tables 2, 4 and 6 by the agreement
        score (docs/readings.md#the-closest-reading): schedule = tc-stage-up, gradients = gradients-fd,
        initial-guess-search = search-random, first-sight-range-prior = range-gauss5, bearing-noise =
        bearing-variance; found by coordinate descent from the default (43 combinations scored on seeds
        0-1: score 0.698 against the default''s 1.017; report/data/closest_reading.csv).  A finding about
        what the paper probably did, not a default; coordinate descent may stop in a local minimum.'
      scenarios:
      - nav-fixed
      - nav-mahalanobis
      - nav-info
      - intercept
      seeds:
        first: 0
        count: 10
      alternatives:
        closest:
          per_scenario:
            nav-fixed:
              control_horizon_rounding: stage-up
              backend: sqp-fd
              initial_search: random
              first_sight_prior: gaussian
              first_sight_range_m: 42.5
              first_sight_sigma_m: 5.0
              bearing_sigma_rad: 0.1
            nav-mahalanobis:
              control_horizon_rounding: stage-up
              backend: sqp-fd
              initial_search: random
              first_sight_prior: gaussian
              first_sight_range_m: 42.5
              first_sight_sigma_m: 5.0
              bearing_sigma_rad: 0.1
            nav-info:
              control_horizon_rounding: stage-up
              backend: sqp-fd
              initial_search: random
              first_sight_prior: gaussian
              first_sight_range_m: 42.5
              first_sight_sigma_m: 5.0
              bearing_sigma_rad: 0.1
            intercept:
              control_horizon_rounding: stage-up
              backend: sqp-fd
              bearing_sigma_rad: 0.1
