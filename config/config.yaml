# Full reproduction of the paper's Sec. V (Tables 1-6, Figures 4-13).
# `snakemake` runs it; config/README.md explains every key.
# Validated against workflow/schemas/config.schema.yaml before any job runs.

# Title of the report (config/ci.yaml overrides it).
run_label: "Full reproduction (100 seeds per setting)"

# Folder of everything the pipeline writes (results/, report/, logs/, .snakemake/), relative to
# the repository.  Only this full configuration writes into the repository itself, where the
# committed report lives; every other configuration names its own folder (config/ci.yaml:
# output/ci), so running it never touches the committed report.
output_dir: "."

# Seeds of every (scenario, setting).  The paper averages 100 runs (Sec. V.A, V.B).  Seed s flies
# the same forest and the same noise streams in every setting (paired comparison, docs/readings.md#forests-and-paired-seeds).
seeds:
  first: 0
  count: 100

# Seeds per simulation job, by kind of job: 1, 10 or 100.  A job simulates one block of
# consecutive seed numbers (0-99, or 0-9, 10-19, ...) and writes one file per seed, so the seeds
# of its kind must be whole blocks.  A job costs ~1 s of Python start-up and ~0.2 s of Snakemake's
# CPU (docs/design.md#seed-blocks-code-inputs-and-threads): the main grid runs each (scenario, setting) in one job of 100 seeds
# (24 jobs of 4-60 s, 2 cores busy to the end); the readings, with 10 seeds, in blocks of 10,
# every setting of a scenario in one job (41 jobs, not one per setting: one start-up per block);
# traces in blocks of 10 (a block re-runs its unlisted seeds too: 14 short runs here).
batch_size:
  grid: 100
  readings: 10
  traces: 10

# Scenarios and the settings simulated for each.  `params` overrides the scenario's defaults
# (arhc.sim.missions.default_params); an unknown key stops the workflow before any job runs.
# `seeds` (optional) overrides the global seeds for one scenario.
scenarios:
  nav-fixed:        # Sec. V.A.1, Table 2, Figs. 5-6: fixed-radius (4 m) obstacles
    settings: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    params: {}
  nav-mahalanobis:  # Sec. V.A.2, Fig. 7, Table 4 "w/o info": 3-sigma Mahalanobis obstacles
    settings: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    params: {}
  nav-info:         # Sec. V.A.3, Fig. 8, Tables 3-4: Mahalanobis obstacles + information cost
    settings: [Short, Long, Adapt0, Adapt1, Adapt2, Adapt3]
    params: {}
  exploration:      # Sec. V.B, Table 5, Figs. 9-10
    # Adapt1 only: the one setting the paper shows for exploration (Fig. 9, "Example exploration
    # run for Adapt1"), averaged over 100 runs as Sec. V.B says.  The paper compares no horizons
    # here; the other five settings (0.37 s of CPU per run, 185 s of the full run's ~1,550 s) ran
    # until this commit and agreed with Adapt1 (mean landmark error 5.2-5.6 m lower at the end
    # than at the start in every setting, 100 seeds each), and were cut for the 12-minute budget (issue 28, point 6;
    # docs/performance.md#budget-of-a-full-run-with-the-readings-of-issue-28).  List them here to
    # run them again.
    settings: [Adapt1]
    # The paper does not say which safety cost exploration uses.  With prior errors of
    # sigma = 6.3 m the fixed 4 m radius around the estimates cannot keep clear of the true trees
    # (measured: 32-44 % of the 100-seed runs per setting hit a tree); the 3-sigma Mahalanobis
    # barrier of Sec. V.A.2 accounts for the uncertainty (0 collisions in seeds 0-5, Adapt1).
    params: {safety: mahalanobis}
  intercept:        # Sec. V.C, Table 6, Fig. 11 (the paper shows one run per case)
    settings: [Case1, Case2, Case3, Case4]
    params: {}
  standoff:         # Sec. V.D, Figs. 12-13 (the paper shows one run)
    settings: [Adapt]
    params: {}

# Readings: values the paper does not state, swept so that the report can say which verdicts
# are robust and which depend on our choice (report/readings.md; config/README.md#readings).
# Each quantity names the value the main grid uses (`default`, the reading chosen by the paper's
# text and the filter's consistency, never by the numbers it prints), why the alternatives span
# what the paper allows (`why`), the scenarios it affects, and its alternatives: parameter
# overrides on top of `scenarios.<scenario>.params`, checked like them.  An alternative name is a
# `reading` wildcard: results/readings/{reading}/{scenario}/{setting}/seed{NNNN}.json.  Every
# alternative runs on `seeds` (or its quantity's own), paired by seed with the same seeds of the
# main grid, which stays as it is.
readings:
  # 10 seeds (one block of batch_size.readings) per reading: with ~25 readings, 20 seeds would take
  # the full run past its 12-minute budget on 2 cores (issue 28 point 6; docs/performance.md).
  seeds: {first: 0, count: 10}
  quantities:
    first-sight-range-prior:
      # The paper's words ("the estimates of new obstacles are always highly uncertain") favour a
      # wide prior; range-floor-5 keeps the geometry's band and floors its sigma at the band's width.
      # Not the default: with it, under sigma = 0.1 rad, 4 of 20 Short return legs were lost
      # (docs/readings.md#first-sight-prior-and-bearing-noise).
      default: "from the detection geometry (arhc/sim/slam.py): a tree first seen lies in the band just inside the 50 m range"
      why: >-
        The paper does not say how a landmark is initialised from its first bearing.  A Gaussian
        range prior is the usual alternative; centred 1.5 sigma inside the 50 m range it keeps
        93 % of its mass within sensing range.  sigma 3 m is about as tight as the detection
        geometry, 10 m is wider than a tree can plausibly be.
      scenarios: [nav-fixed, nav-mahalanobis, nav-info]
      seeds: {first: 0, count: 10}
      alternatives:
        range-floor-5: {first_sight_sigma_floor_m: 5.0}
        range-gauss3:  {first_sight_prior: gaussian, first_sight_range_m: 45.5, first_sight_sigma_m: 3.0}
        range-gauss5:  {first_sight_prior: gaussian, first_sight_range_m: 42.5, first_sight_sigma_m: 5.0}
        range-gauss10: {first_sight_prior: gaussian, first_sight_range_m: 35.0, first_sight_sigma_m: 10.0}
    bearing-noise:
      default: "sigma = 0.01 rad: the paper's sigma_v = 0.01 rad read as a standard deviation (symbol and unit)"
      why: >-
        Sec. V: "the bearing measurement noise variance is sigma_v = 0.01 rad".  The symbol sigma and
        the unit rad make 0.01 rad a standard deviation (and eq. 32 writes the variance as
        E[v^2] = sigma_theta^2); the word "variance" makes it sigma^2 = 0.01 rad^2, sigma = 0.1 rad.
        Every mission's camera has this noise (the filter, the first-sight prior and the planner's
        information use it).
      scenarios: [nav-fixed, nav-mahalanobis, nav-info, exploration, intercept, standoff]
      seeds: {first: 0, count: 10}
      alternatives:
        bearing-variance: {bearing_sigma_rad: 0.1}
    # The re-plan schedule (docs/readings.md#re-plan-schedule).  The default re-plans only at the
    # planner's 2 Hz samples: "the sample time used by the ARHC planner is the vision rate of 2 Hz"
    # (Sec. V), so T_c = 0.2 T_plan is counted in whole 0.5 s stages, to the nearest as the plan's
    # stages are (at least one).  Chosen from those words and from what the planner knows between
    # camera epochs (no new bearing, only the IMU prediction), never from the numbers it prints;
    # tc-steps, this project's earlier default, re-plans 0.3 s after a 3-stage plan, between epochs.
    control-horizon-clock:
      default: "T_c = 0.2 T_plan in whole 0.5 s planner stages, to the nearest (at least one): re-plans only at the planner's 2 Hz samples, which are the camera epochs"
      why: >-
        "The simulation itself is integrated at 20 Hz although the sample time used by the ARHC
        planner is the vision rate of 2 Hz" (Sec. V) makes the planner a 2 Hz controller; "For all
        cases the control horizon is fixed at 20 % of the planning horizon" gives Short (1.5 s)
        0.3 s, less than one sample.  Counted in 20 Hz steps instead, a triggered 3-stage plan is
        replaced 0.3 s later by a fresh plan made between camera epochs.
      scenarios: [nav-fixed, nav-mahalanobis, nav-info]
      seeds: {first: 0, count: 10}
      alternatives:
        tc-steps: {control_horizon_rounding: step}
    replan-schedule:
      default: "T_c to the nearest stage; a trigger re-plan starts a new control horizon; a never-seen tree coming into view triggers every setting, Short and Long too; eq. 35's rate over the trees in view at two consecutive epochs; eq. 34 as read"
      why: >-
        Sec. IV: "A re-plan is triggered by one of two conditions: (a) a new obstacle comes into
        view; (b) the end of the control horizon is reached" says neither whether (a) restarts the
        clock of (b) nor whether a tree seen before and coming back into view is "new" (the next
        sentence: "The appearance of a previously unseen landmark triggers a re-plan of minimum time
        horizon").  Sec. V.A.1 calls Short and Long "short and long fixed horizons", which need no
        trigger.  Eq. 35 is "the average rate of change of the uncertainty of estimated obstacle
        positions" while "only obstacles in view will contribute", so the average may run over the
        mapped trees.  Eq. 34 as printed, "max(w1 r_sense/u_eff, w2 r_sense/u_hat)" with "w2 defines
        the minimum planning horizon", makes every adaptive setting of Table 2 Long.  T_c rounded up
        is the other whole-stage count.
      scenarios: [nav-fixed]
      seeds: {first: 0, count: 10}
      alternatives:
        tc-stage-up:         {control_horizon_rounding: stage-up}
        trigger-keeps-clock: {trigger_clock: keep}
        fixed-no-trigger:    {fixed_horizon_triggers: ignore}
        trigger-enters-view: {replan_trigger: enters-view}
        rate-over-mapped:    {uncertainty_rate_landmarks: mapped}
        eq34-as-printed:     {eq34_form: as-printed}
    gradients:
      default: "analytic gradients and constraint Jacobians (backend sqp)"
      why: >-
        The paper optimises with Matlab's fmincon, whose default gradients are forward finite
        differences: N extra cost evaluations per gradient, so its compute grows with the stages.
        The same compiled SQP differences objective and constraints at the same N points, as
        fmincon does.
      scenarios: [nav-fixed]
      alternatives:
        gradients-fd: {backend: sqp-fd}
    initial-guess-search:
      default: "128 random sequences beside a 5^4 lattice of manoeuvres and the swerve-then-pursue family"
      why: >-
        The paper starts fmincon "from an initial condition determined by random search" (ref. 10)
        without its size or form; our structured candidates are an addition.  A plain random
        search of 128 sequences (and the warm start) is the paper's text taken literally; it
        also changes how many evaluations a re-plan costs.
      scenarios: [nav-fixed]
      alternatives:
        search-random: {initial_search: random}
    forest-geometry:
      default: "trunk radius 0.5 m, trees at least 8 m apart (2 r_safe)"
      why: >-
        The paper gives 100 trees in the forest but neither trunk size nor spacing.  A 1 m trunk
        makes a collision easier; 6 m spacing lets safety discs merge into walls (dead ends).
      scenarios: [nav-mahalanobis]
      alternatives:
        trunk-1m:   {trunk_radius_m: 1.0}
        spacing-6m: {min_tree_spacing_m: 6.0}
    intercept-target-prior:
      default: "estimate offset ~ N(0, 40 I) m^2 with P0 = 40 I (the exploration prior of Sec. V.B)"
      why: >-
        Sec. V.C gives the target's position but not its prior; 100 and 200 m^2 are wider
        initial guesses, an estimate at the truth removes the offset and keeps P0.
      scenarios: [intercept]
      alternatives:
        target-prior-100: {target_prior_sigma2_m2: 100.0}
        target-prior-200: {target_prior_sigma2_m2: 200.0}
        target-at-truth:  {target_prior_offset: none}
    standoff-aircraft:
      default: "aircraft at 20 m/s, standoff radius 40 m"
      why: >-
        Sec. V.D gives the target's speed (15 m/s) but not the aircraft's nor the standoff radius.
        16 m/s is barely faster than the target, 30 m/s twice as fast; 80 m doubles the radius.
      scenarios: [standoff]
      alternatives:
        standoff-speed-16:  {speed: 16.0}
        standoff-speed-30:  {speed: 30.0}
        standoff-radius-80: {standoff_radius: 80.0}

# The closest reading (docs/readings.md#the-closest-reading): `snakemake closest_reading`, not part
# of the default run, searches combinations of the readings above by coordinate descent from the
# default for the best agreement score with the paper's Tables 2, 4 and 6, on `search_seeds`, and
# writes report/data/closest_reading.csv (every combination scored) and config/closest_reading.yaml
# (the best, as the reading `closest`), which the default run then simulates on `seeds`.  It is a
# finding about what the paper probably did, never a default.
closest:
  search_seeds: {first: 0, count: 2}   # 2 seeds: the machine is shared (15 min of CPU at most)
  seeds: {first: 0, count: 10}
  max_sweeps: 3
  scenarios: [nav-fixed, nav-mahalanobis, nav-info, intercept]
  quantities:   # in search order; each value a reading above, `default` first
    schedule: [default, tc-steps, tc-stage-up, trigger-keeps-clock, fixed-no-trigger, trigger-enters-view, rate-over-mapped, eq34-as-printed]
    gradients: [default, gradients-fd]
    initial-guess-search: [default, search-random]
    first-sight-range-prior: [default, range-floor-5, range-gauss3, range-gauss5, range-gauss10]
    bearing-noise: [default, bearing-variance]

# Runs re-simulated with a trace (.npz) for the snapshot and time-series figures and the
# trace-based claims.  Only these runs write traces (a trace of a 100 s run is ~1 MB).
traces:
  nav-fixed:   {settings: [Adapt1], seeds: [0]}                      # Fig. 5
  exploration: {settings: [Adapt1], seeds: [0, 1, 2, 3, 4]}          # Figs. 9-10; claim "info cost non-monotone"
  intercept:   {settings: [Case1, Case2, Case3, Case4], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}  # Fig. 11 (seed 0); claims on the flown path and the estimation errors (20 paired runs; a run takes ~0.2 s)
  standoff:    {settings: [Adapt], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}  # Figs. 12-13; claim "horizon short early, long late" (20 runs: its only evidence)

# The run each trace figure draws (must be one of `traces`) and the snapshot times, as fractions
# of the run's duration (the paper does not give its snapshot times).
figures:
  dpi: 150
  reading_beside: range-gauss5   # Figs. 6-8: this reading's settings beside the default (issue: sigma_r = 5 m)
  fig05: {setting: Adapt1, seed: 0, snapshots: [0.12, 0.25, 0.4, 0.55, 0.75, 1.0]}
  fig09: {setting: Adapt1, seed: 0, snapshots: [0.1, 0.35, 0.65, 1.0]}
  fig10: {setting: Adapt1, seed: 0}
  fig11: {seed: 0}
  fig12: {seed: 0, snapshots: [0.1, 0.3, 0.6, 1.0]}
  fig13: {seed: 0}

# Percentile bootstrap over seeds for every confidence interval (tables and claims).
bootstrap:
  resamples: 4000
  confidence: 0.95
  seed: 20070820     # the resampling is seeded: the report is reproducible to the digit

# Thresholds of the claims that are not numbers of the paper (arhc/report/claims.py).
claims:
  intercept_cap_m: 10.0          # "intercepts the target": median closest approach below this
  peak_tolerance_s: 1.0          # "peaks at CAP": information-velocity peak within this of the CAP time
  peak_just_past_s: 5.0          # "at or just past the closest approach point": a peak up to this after CAP (a tenth of the 50 s approach; the paper gives no number)
  order_of_magnitude: 10.0       # "an order of magnitude better effect": a factor of 10
  in_view_majority: 0.5          # "target in view most of the time": mean in-view fraction above this
  early_late_fraction: 0.25      # standoff horizon: first vs last quarter of the run
  monotone_rel_tol: 0.001        # an increase (decrease) larger than this fraction of the range breaks monotonicity; slack of the Fig. 4 checks
  min_samples: 5                 # a test over fewer seeds (or traced runs) is inconclusive whatever its interval

# Inputs of the comparison with the paper.
paper_values: config/paper_values.yaml
tolerances: config/tolerances.yaml
regression_bands: config/regression_bands.yaml   # made from the committed full run (python -m arhc.report.tolerance bands)

# Choices of this reproduction where the paper is silent or ambiguous (listed in report/index.md
# beside the effective parameters of every scenario, which carry the remaining assumed values).
assumptions:
  - "Eq. 34 is read as T_plan = max(w1 r_sense/u_hat, w2 r_sense/u_eff) with a new landmark forcing w1 r_sense/u_hat: the printed form makes Adapt0-Adapt3 identical to Long (docs/readings.md#adaptive-horizon-eq-34-table-2)."
  - "Re-plans only at the planner's 2 Hz samples (the camera epochs): T_c = 0.2 T_plan rounded to the nearest whole 0.5 s stage, at least one; a trigger re-plan (a never-seen tree in view, every setting) starts a new control horizon (docs/readings.md#re-plan-schedule; the alternatives are swept as readings)."
  - "u_eff (eq. 35) uses the backward difference of mean sqrt(trace P_rel,i) over the landmarks in view at two consecutive vision epochs, clamped to u_eff >= u_hat (docs/readings.md#effective-speed-eq-35)."
  - "sinc(0) = 1 (eq. 3 prints 0)."
  - "Speed is fixed at 10 m/s; the decision variables are turn rates |u2| <= 1 rad/s."
  - "Final trajectory cost (Tables 2, 4) = sum over the 20 Hz steps of the true path of W_u0 u2^2 + W_nav0 ||p - p_goal||^2 with the unscaled weights; compute = planner CPU seconds (random search + SQP) per leg, and counted: cost-function evaluations and stage-evaluations (evaluations x stages, the measure of the paper's interpreted cost loop; docs/readings.md#compute-counted)."
  - "A leg ends when the estimated position is within 4 m of its goal or at the leg time limit (then recorded as not reached); the return leg starts where the outbound leg ended."
  - "Obstacles enter the optimiser as inequality constraints (the exact-penalty equivalent of W_safe = 1e10); the reported cost is the paper's J (docs/readings.md#safety-barrier-eqs-10-11-38-39)."
  - "Forest (trunk radius and spacing swept as readings): 100 (exploration 50) trees uniform over [0, 300] x [-100, 100] m, 8 m apart, none within 10 m of start or goal, trunk radius 0.5 m (collision) and r_safe 4 m (safety)."
  - "All settings of one seed share the forest and the noise streams; navigation variants share forests seed by seed, so cross-scenario comparisons (Table 4) are paired too."
  - "Compute is compared as ratios between settings, never in seconds (the paper's are Matlab on 2007 hardware)."
  - "Intercept and standoff are run over the same seeds as the other scenarios although the paper shows one run each; tables report the mean, median and bootstrap CI over seeds."
  - "Snapshot times of Figs. 5, 9 and 12 are fractions of the run (the paper does not give them)."
  - "SLAM (arhc/sim/slam.py): 2D vehicle state [x, y, psi, u, v, b_ax, b_ay, b_g] (8 states; the paper's 3D estimator had 10) driven by the IMU at 20 Hz; bearings fused at 2 Hz with known data association.  Vehicle prior: start pose sigma 0.1 m / 0.01 rad, speed 0.1 m/s."
  - "Landmark initialisation (swept as readings, report/readings.md): unscented transform of the inverse bearing with a range prior from the detection geometry (a tree first seen was not visible from the previous epoch's pose, so it usually lies in the 5 m band inside the 50 m range); a tree entering through the field-of-view edge gets a wide prior over the swept wedge; until its own linearity ratio passes the gate it only updates itself (consider update)."
  - "Linearity gate of the bearing update: distance / largest relative-position sigma above 4 updates the whole state, 2-4 only the landmark (Schmidt consider update), below 2 the bearing is skipped, judged on the current covariance at every epoch (with 10, and wide landmarks map-only for life, no bearing corrected the vehicle under the wide readings and sigma = 0.1 rad: legs ended at the 120 s limit, docs/readings.md#slam-estimator).  A heading process noise of 0.002 rad/sqrt(s) is added (tuned for NEES consistency, tests/test_slam.py).  Bearings closer than 1 m are not used."
  - "IMU (arhc/sim/sensors.py): gyro noise 0.003 rad/s and accelerometer noise 0.02 m/s^2 per 20 Hz sample, bias random walks 1e-4 rad/s/sqrt(s) and 1e-3 m/s^2/sqrt(s), residual turn-on biases 0.001 rad/s and 0.005 m/s^2 (calibrated at take-off).  With uncalibrated MEMS biases (0.01 rad/s, 0.1 m/s^2) straight flight leaves them unobservable and the estimate drifted by tens of metres within one leg (seed 0: 75 m), so legs were not reached."
  - "The goal is a terminal set in the planner (Sec. II): navigation terms stop at the first planned stage inside the 4 m goal region.  Without it a vehicle with a 10 m turn radius that misses the region can orbit it (seen: every return leg of seeds 0-3 timed out at 120 s)."
  - "Exploration: Adapt1 only (the setting of Fig. 9; the paper compares no horizons there), 100 runs, 90 s, 3-sigma Mahalanobis safety cost (the fixed 4 m radius let 32-44 % of runs hit a tree: the prior errors, sigma 6.3 m, exceed it), W_u0 = W_nav0 = 0 (Table 5); prior map offset by N(0, 40 I) m^2 with P0 = 40 I."
  - "Intercept (target prior swept as readings): true target at (100, 50) m, its estimate offset by N(0, 40 I) m^2 with P0 = 40 I (the paper gives neither); W_u0 = 0 and no safety cost (Table 6 lists only W_info0 and W_nav0); the 4 m region around the target estimate is the planner's terminal set, as the navigation goal region (without it the squared-distance cost makes the 10 m-radius vehicle orbit the estimate: CAP 10.0 m median in Case4 even with a zero prior offset, 20 seeds), but the run always lasts 13 s; CAP = closest true distance in 13 s; trace(P_final) = trace of the relative covariance P_rel of the target."
  - "Standoff (aircraft speed and standoff radius swept as readings): aircraft speed 20 m/s (above the target's 15 m/s), turn rate 1 rad/s, camera range 100 m (r_sense of eq. 34, so T_plan lies between 2.7 s and 13.3 s), field of view 100 deg in the simulated measurements but ignored in planning, standoff radius 40 m as a constraint (checked every 0.25 s against 40.4 m, a margin that keeps the path between checkpoints outside 40 m; without it the minimum over 100 seeds was 39.82 m), both aircraft start heading east; u_eff uses P_rel = the target position covariance, and its rate enters by magnitude, u_eff = u_hat + |w3| |d/dt sqrt(trace P_rel)| (param uncertainty_rate): out of view the uncertainty grows (eq. 36 does not hold for a moving target) and Sec. V.D says the horizon then shrinks, which eq. 35 with w3 < 0 and the clamp contradicts; the target coming into an aircraft's view triggers a short-horizon re-plan (trigger (a) of Sec. IV)."
  - "Bearings-only example (Fig. 4): measurements at 2 Hz, prior P0 = 100^2 I m^2, 150 s."
  - "Planner (initial-guess search and gradients swept as readings): random search over a 625-sequence block-constant lattice, swerve-then-pursue sequences, the shifted previous plan and 128 random sequences, then SLSQP (ftol 1e-9, <= 300 iterations) from the best 2 distinct candidates (1 when warm-started); a failed or worsening solve falls back to the best candidate and is counted."
