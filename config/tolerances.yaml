# Tolerance of every compared cell of Tables 1-6: regenerated value ("ours", the mean over seeds
# unless the column says otherwise) against config/paper_values.yaml.  `snakemake check` fails
# and names each cell outside its tolerance.
#
# kind:
#   exact         |ours - paper| <= 1e-9 * max(|paper|, 1)       (configured inputs, not results)
#   relative      |ours - paper| <= tol * |paper|
#   absolute      |ours - paper| <= tol                          (in the column's unit)
#   factor        max(ours / paper, paper / ours) <= tol         (both positive)
#   not_compared  reported beside the paper's value, never fails (reason says why)
#
# Keys are table -> column -> {kind, cells (the rows: a list, or row -> tol), reason}.  Every
# table cell that has a paper value must appear here; a missing one is an error, not a pass.

table1:
  W_u0: &table1_weights
    kind: exact
    cells: [weights]
    reason: The weights are inputs of the reproduction (Table 1), so they must be the paper's.
  W_nav0: *table1_weights
  W_goal: *table1_weights
  W_safe: *table1_weights
  W_info0: *table1_weights

table2:
  w1: &horizon_weights
    kind: exact
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: The adaptive parameters are inputs of the reproduction (Table 2 presets).
  w2: *horizon_weights
  w3: *horizon_weights
  cost_there:
    kind: relative
    cells: {Short: 0.03, Long: 0.03, Adapt0: 0.03, Adapt1: 0.03, Adapt2: 0.03, Adapt3: 0.03}
    reason: >-
      The outbound cost is dominated by the navigation term along a near-straight 270 m flight,
      which is set by the physics (speed, start, goal, W_nav0) rather than by the planner: a
      straight line gives 48.8k against the paper's 49.5k (1.4 %).  Different forests and a
      different optimiser may add a few detours, hence 3 %.
  cost_back:
    kind: relative
    cells: {Short: 0.08, Long: 0.08, Adapt0: 0.08, Adapt1: 0.08, Adapt2: 0.08, Adapt3: 0.08}
    reason: >-
      The return cost contains the turn-around at the goal (about a quarter of it), whose shape
      depends on the planner and on how a leg ends (goal region of 4 m); the paper's own
      settings spread 4.7 % (65.95k-69.11k) for the same physics, hence 8 %.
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
      reason: >-
        Compute relative to Short (ratio of mean CPU seconds) removes the machine and language,
        but not the optimiser: how SQP iterations scale with the number of stages (3 for Short,
        10 for Long) differs between fmincon and this planner, and re-plans are 3.3x more
        frequent for Short.  A factor of 2 separates "same ordering and magnitude" from a
        different compute regime.
    - kind: deviates
      cells: [Long]
      reason: >-
        Not reproduced (full runs, 100 seeds, on two machines): Long uses 0.79-0.84x (outbound)
        and 0.77-0.81x (return) the planner CPU of Short, the paper 3.9x.  With analytic
        gradients (numba) one SLSQP re-plan costs ~3 ms at 10 stages and ~1 ms at 3 stages
        (benchmarks/bench_planner.py), while Short re-plans 3.3x as often (control horizon
        0.3 s vs 1 s); fmincon with finite-difference gradients grows much faster with the
        number of stages.
    - kind: deviates
      cells: [Adapt0, Adapt1, Adapt2]
      reason: >-
        Not reproduced (full runs, 100 seeds, on two machines): the adaptive settings use
        0.98-1.15x the outbound planner CPU of Short, the paper 2.0-2.2x; at the edge of a
        factor 2, which the machine's timing noise crossed.  Same cause as
        table2.Long.comp_there_ratio (Adapt3's 1.0-1.1x against the paper's 1.13x agrees).
  comp_back_ratio:
    - kind: deviates
      cells: [Long, Adapt0, Adapt1, Adapt2, Adapt3]
      reason: >-
        Not reproduced (full runs on two machines): on the return leg every setting with long
        plans uses less planner CPU than Short (ratios 0.77-0.95, paper 2.8-3.9); same cause as
        table2.Long.comp_there_ratio.

table3:
  W_u0: &table3_weights
    kind: exact
    cells: [weights]
    reason: The weights are inputs of the reproduction (Table 3), so they must be the paper's.
  W_nav0: *table3_weights
  W_goal: *table3_weights
  W_safe: *table3_weights
  W_info0: *table3_weights

table4:
  with_info_there: &mahalanobis_there
    kind: deviates
    cells: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    reason: >-
      Not reproduced (full run, 100 seeds): our outbound navigation + control cost with
      Mahalanobis obstacles is 49.2k-49.3k in every setting (medians 48.9k), 1 % above our
      fixed-radius runs, against the paper's 58.6k-65.0k.  The dead-end backtracking the paper
      describes is rare outbound here (mean-median gap ~0.3k).  Why is not established;
      candidate causes: our first-sight range prior from the detection geometry (small
      ellipses from the first epoch) and the 8 m tree spacing (assumed).
  without_info_there: *mahalanobis_there
  with_info_back:
    - &mahalanobis_back
      kind: relative
      cells: {Long: 0.15, Adapt0: 0.15, Adapt1: 0.15, Adapt2: 0.15, Adapt3: 0.15}
      reason: >-
        With 3-sigma Mahalanobis obstacles the mean is dominated by backtracking outliers
        (Sec. V.A.2); the paper's own return means spread 27 % across settings (68.0k-86.8k)
        for nearly the same physics, so its 100-run means carry several % of Monte Carlo
        error; hence 15 %.
    - &short_back_deviation
      kind: deviates
      cells: [Short]
      reason: >-
        Not reproduced (full run): Short's return cost is 66.7k, the paper's 86.8k (with info)
        and 79.9k (without).  Ours is the lowest of the six settings on the return leg (the
        others 71.0k-73.4k, inside 15 % of the paper), the paper's the highest.

  without_info_back:
    - *mahalanobis_back
    - *short_back_deviation

table5:
  W_u0: &table5_weights
    kind: exact
    cells: [weights]
    reason: The weights are inputs of the reproduction (Table 5), so they must be the paper's.
  W_nav0: *table5_weights
  W_goal: *table5_weights
  W_safe: *table5_weights
  W_info0: *table5_weights

table6:
  W_info0: &intercept_weights
    kind: exact
    cells: [Case1, Case2, Case3, Case4]
    reason: The intercept weights are inputs of the reproduction (Table 6).
  W_nav0: *intercept_weights
  cap_m:
    kind: absolute
    cells: {Case1: 5.0, Case2: 5.0, Case3: 5.0, Case4: 5.0}
    reason: >-
      The paper reports one run per case; its CAPs (0.2-5.8 m) are single draws of a quantity
      that depends on the noise realisation.  Within 5 m of the paper's value (ours: mean over
      seeds) means the run still intercepts the target as the paper's did.  Full run (100
      seeds): Case1 1.25 m, Cases 2-4 0.82-0.85 m (medians 0.92 and 0.44-0.45 m).
  trace_P_final_m2:
    - kind: factor
      cells: {Case1: 2.0}
      reason: >-
        One run per case in the paper, and the final covariance depends on the estimator's
        process noise and the target prior, which the paper does not state (its filter had a
        10-state 3D vehicle, ours a 2D one; prior spread assumed 40 m^2).  A factor of 2 checks
        the magnitude, not the digits.
    - kind: deviates
      cells: [Case2, Case3, Case4]
      reason: >-
        Not reproduced (full run, 100 seeds): trace(P_rel,final) is 38 m^2 in Cases 2-4, the
        paper's 81-173 m^2 (2-4.5x smaller here); Case1 24 m^2 against 34 m^2 is within the
        factor.  Our relative covariance after 13 s of bearings is smaller than the paper's
        (its prior and filter noise are not stated); the ordering (Case1 lowest, by 14 m^2)
        does hold.
