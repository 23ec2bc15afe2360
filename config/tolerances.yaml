# Tolerance of every compared cell of Tables 1-6: regenerated value ("ours", the mean over seeds
# unless the column says otherwise) against config/paper_values.yaml.  `snakemake check` fails
# and names each cell outside its tolerance (arhc/report/tolerance.py defines the kinds).
#
# Every tolerance states a principle chosen before looking at our value; reasons never quote our
# numbers (the report shows them).  A cell that fails its principle is listed as `deviates` with
# why; it and every `not_compared` cell stay bounded by a regression band around the committed
# full run (config/regression_bands.yaml), and every cost cell by its physical lower bound (the
# straight-line cost of its leg, arhc/report/cost_bounds.py).
#
# kind:
#   exact         |ours - paper| <= 1e-9 * max(|paper|, 1)            (configured inputs)
#   mc_error      |ours - paper| <= k * sqrt(2) * s / sqrt(n)          (k: the tolerance)
#   single_run    paper's value within our per-seed 2.5-97.5 % range  (the paper shows one run)
#   factor        max(ours / paper, paper / ours) <= tol
#   not_compared  not comparable with the paper; bounded by its regression band
#   deviates      fails the principle of its column (`principle`: the kind and tol it fails);
#                 bounded by its regression band
#
# Keys are table -> column -> {kind, cells (the rows: a list, or row -> tol), reason}, or a list
# of such entries for different rows.  Every cell with a paper value must appear here.

_principles:
  - &mc_error_reason >-
      The paper's value and ours are both means over 100 independent runs of the same scenario
      on different forests and noise: they agree when they differ by less than 3 standard
      errors of the difference of two such means (per-run spread measured on our runs; the
      paper states none).
  - &inputs_reason The value is an input of the reproduction (the paper's table), so it must be the paper's.

table1:
  W_u0: &table1_weights
    kind: exact
    cells: [weights]
    reason: *inputs_reason
  W_nav0: *table1_weights
  W_goal: *table1_weights
  W_safe: *table1_weights
  W_info0: *table1_weights

table2:
  w1: &horizon_weights
    kind: exact
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: *inputs_reason
  w2: *horizon_weights
  w3: *horizon_weights
  cost_there:
    kind: deviates
    principle: {kind: mc_error, tol: 3}
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: >-
      Fails the mc_error principle: our outbound mean is below the paper's by many standard
      errors in every setting, although by little in relative terms (the report gives the
      numbers) and above the straight-line bound.  The outbound cost is set by the physics of a
      near-straight flight; the paper's planner (fmincon on its own forests) flies slightly
      less direct paths than ours, and the paper does not state how its legs end.
  cost_back:
    - kind: deviates
      principle: {kind: mc_error, tol: 3}
      # Adapt0 and Adapt1 passed (within 3 standard errors) until issue 28's re-plan schedule
      # (2 Hz samples) and SLAM gate: 64,836 and 64,877 against the paper's 65,953 and 66,109 now.
      cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
      reason: >-
        Fails the mc_error principle: our return mean is below the paper's.  The return cost
        contains the turn-around at the goal, whose shape depends on the planner and on where
        the outbound leg ended (the paper states neither).
  comp_there: &matlab_seconds
    kind: not_compared
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: >-
      Matlab fmincon CPU seconds on 2007 hardware are not comparable with this implementation;
      the ratios to Short (comp_*_ratio) are compared instead.
  comp_back: *matlab_seconds
  comp_there_ratio:
    - kind: factor
      cells: {Adapt3: 2.0}
      reason: &compute_regime >-
        Compute relative to Short (ratio of mean CPU seconds) removes the machine and the
        language but not the optimiser; a factor of 2 separates "the same compute regime" from
        a different one.
    - kind: deviates
      principle: {kind: factor, tol: 2.0}
      cells: [Long, Adapt0, Adapt1, Adapt2]
      reason: &compute_deviation >-
        Fails the factor-2 principle.  With analytic gradients one re-plan costs little more at
        10 stages than at 3, while Short re-plans 3.3x as often (control horizon 0.3 s vs 1 s);
        fmincon with finite-difference gradients does work proportional to the number of
        stages.  CPU seconds of this implementation therefore cannot test the paper's compute
        ratios; the work counted (evals_*_ratio, stage_evals_*_ratio, machine-independent) can.
  comp_back_ratio:
    kind: deviates
    principle: {kind: factor, tol: 2.0}
    cells: [Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: *compute_deviation
  # The same ratio counted in work instead of seconds (arhc.report.aggregate.COMPUTE_MEASURES): cost
  # evaluations, and stage-evaluations (evaluations x stages), the work of the paper's interpreted
  # cost loop.  Same principle as the CPU-second ratio, stated before the counts existed; the
  # cells that fail it (first full run with the counts) are listed as deviating.
  evals_there_ratio:
    - &work_ratio
      kind: factor
      cells: {Adapt0: 2.0, Adapt1: 2.0, Adapt2: 2.0, Adapt3: 2.0}
      reason: *compute_regime
    - kind: deviates
      principle: {kind: factor, tol: 2.0}
      cells: [Long]
      reason: &evaluations_deviation >-
        Fails the factor-2 principle.  A re-plan's evaluations are mostly its random search,
        whose size barely grows with the horizon (the paper's size is not stated), so the count
        per re-plan hardly depends on the number of stages, and Short re-plans most often.  The
        paper's compute grows with the stages of every evaluation: stage_evals_*_ratio counts that.
  evals_back_ratio:
    kind: deviates
    principle: {kind: factor, tol: 2.0}
    cells: [Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: *evaluations_deviation
  stage_evals_there_ratio:
    - <<: *work_ratio
      cells: {Long: 2.0, Adapt0: 2.0, Adapt1: 2.0, Adapt2: 2.0}
    - kind: deviates
      principle: {kind: factor, tol: 2.0}
      cells: [Adapt3]
      reason: >-
        Fails the factor-2 principle: the paper's Adapt3 outbound compute is barely above Short's,
        which suggests its horizon stayed near the shortest; ours averages about twice Short's
        horizon outbound (summary table), so each re-plan evaluates about twice the stages.  The
        horizon follows the information velocity of eq. 35, whose estimate the paper does not
        specify (docs/readings.md#effective-speed-eq-35).
  stage_evals_back_ratio:
    <<: *work_ratio
    cells: {Long: 2.0, Adapt0: 2.0, Adapt1: 2.0, Adapt2: 2.0, Adapt3: 2.0}

table3:
  W_u0: &table3_weights
    kind: exact
    cells: [weights]
    reason: *inputs_reason
  W_nav0: *table3_weights
  W_goal: *table3_weights
  W_safe: *table3_weights
  W_info0: *table3_weights

table4:
  with_info_there: &mahalanobis_there
    kind: deviates
    principle: {kind: mc_error, tol: 3}
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: >-
      Fails the mc_error principle: with Mahalanobis obstacles our outbound cost stays close to
      the fixed-radius one, while the paper's rises by a fifth or more from dead-end
      backtracking.  Candidate cause: our first-sight range prior from the detection geometry
      gives small ellipses from the first epoch; a wide Gaussian prior (an unstated reading)
      brings back the dead ends.
  without_info_there: *mahalanobis_there
  with_info_back:
    - &mahalanobis_back_deviation
      kind: deviates
      principle: {kind: mc_error, tol: 3}
      # Adapt0 passed at 72,888 (runs of b686653 and before) and fails at 72,417 since the compiled
      # SQP (4de4c51): a Monte Carlo move of 0.4 of its standard error across the threshold.
      # Adapt1 and Adapt2 passed until issue 28's re-plan schedule and SLAM gate (65,957 and
      # 65,824 now, against the paper's 68,143 and 72,253).
      cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
      reason: >-
        Fails the mc_error principle: our return cost with Mahalanobis obstacles is below the
        paper's; the paper's mean of a distribution with backtracking outliers carries a large
        Monte Carlo error of its own, which the per-run spread of our runs may understate.
  without_info_back:
    - kind: mc_error
      cells: {Long: 3}
      reason: *mc_error_reason
    - <<: *mahalanobis_back_deviation
      # Adapt0-2 passed until issue 28's re-plan schedule and SLAM gate (65,906 / 65,958 / 65,824
      # now, against the paper's 74,825 / 73,620 / 68,034).
      cells: [Short, Adapt0, Adapt1, Adapt2, Adapt3]

table5:
  W_u0: &table5_weights
    kind: exact
    cells: [weights]
    reason: *inputs_reason
  W_nav0: *table5_weights
  W_goal: *table5_weights
  W_safe: *table5_weights
  W_info0: *table5_weights

table6:
  W_info0: &intercept_weights
    kind: exact
    cells: [Case1, Case2, Case3, Case4]
    reason: *inputs_reason
  W_nav0: *intercept_weights
  cap_m:
    - &single_run
      kind: single_run
      cells: [Case1, Case2, Case4]
      reason: >-
        The paper reports one run per case: its value is reproduced when it is a plausible single
        run of ours, i.e. inside our per-seed 2.5-97.5 % range.
    - kind: deviates
      principle: {kind: single_run}
      cells: [Case3]
      reason: >-
        Fails the single_run principle: the paper's Case3 run passes farther from the target than
        any plausible run of ours.  Here Cases 2-4 fly the same path (the information term is
        orders of magnitude below the navigation term for every W_nav0 > 0; test_intercept.py
        measures it), so our Case3 intercepts as closely as Case4.
  trace_P_final_m2:
    - <<: *single_run
      cells: [Case1]
    - kind: deviates
      principle: {kind: single_run}
      cells: [Case2, Case3, Case4]
      reason: >-
        Fails the single_run principle: the paper's final covariance is larger than any run of
        ours.  The magnitude is set by the target prior and the estimator's noise, which the
        paper does not state (prior spread assumed 40 m^2), and our Cases 2-4 fly the same path.
