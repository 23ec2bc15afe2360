# The numbers of the paper's Tables 1-6 (Frew, Langelaan & Joo, Sec. V), transcribed exactly as
# printed.  Row and column keys are the ones the regenerated tables use (report/tables/*.csv).
# Units: costs are dimensionless trajectory costs, "comp" is Matlab CPU seconds, CAP in m,
# trace(P_final) in m^2.  Derived comparisons (e.g. compute ratios to Short) are computed from
# these numbers by arhc.report.aggregate, never typed in here.

table1:  # Weights, navigation with control and navigation costs only (Sec. V.A.1)
  weights: {W_u0: 0.5, W_nav0: 0.0037, W_goal: 0.0037, W_safe: 1.0e+10, W_info0: 0.0}

table2:  # Adaptive parameters and results, navigation with fixed-radius obstacles (Sec. V.A.1)
  Short:  {w1: 0.3, w2: 0.3, w3: 0.0,   cost_there: 49603.14349, comp_there: 16.9078, cost_back: 68901.87951, comp_back: 40.6015}
  Long:   {w1: 1.0, w2: 1.0, w3: 0.0,   cost_there: 49579.29843, comp_there: 66.5034, cost_back: 67156.60450, comp_back: 158.3957}
  Adapt0: {w1: 0.3, w2: 1.0, w3: 0.0,   cost_there: 49507.74310, comp_there: 35.2758, cost_back: 65953.23309, comp_back: 127.2858}
  Adapt1: {w1: 0.3, w2: 1.0, w3: -0.1,  cost_there: 49469.96601, comp_there: 37.2773, cost_back: 66109.01196, comp_back: 128.8650}
  Adapt2: {w1: 0.3, w2: 1.0, w3: -1.0,  cost_there: 49497.94139, comp_there: 33.8358, cost_back: 66198.47719, comp_back: 138.5768}
  Adapt3: {w1: 0.3, w2: 1.0, w3: -10.0, cost_there: 49488.86392, comp_there: 19.1661, cost_back: 69108.62187, comp_back: 114.0332}

table3:  # Weights, navigation with information cost (Sec. V.A.3)
  weights: {W_u0: 0.5, W_nav0: 0.0037, W_goal: 0.0037, W_safe: 1.0e+10, W_info0: 2.0e-5}

table4:  # Navigation plus control costs with (nav-info) and without (nav-mahalanobis) information cost
  Short:  {with_info_there: 60165.4129, with_info_back: 86761.8653, without_info_there: 59723.3446, without_info_back: 79918.5642}
  Long:   {with_info_there: 59162.0455, with_info_back: 79866.1791, without_info_there: 58575.1626, without_info_back: 72661.2957}
  Adapt0: {with_info_there: 62908.9870, with_info_back: 77391.6527, without_info_there: 64982.1420, without_info_back: 74825.1412}
  Adapt1: {with_info_there: 64293.4725, with_info_back: 68142.6702, without_info_there: 63237.3960, without_info_back: 73619.9793}
  Adapt2: {with_info_there: 60818.6930, with_info_back: 72252.9765, without_info_there: 59380.8093, without_info_back: 68034.3710}
  Adapt3: {with_info_there: 60447.7105, with_info_back: 83779.7672, without_info_there: 59040.0368, without_info_back: 78702.0819}

table5:  # Weights, exploration (Sec. V.B)
  weights: {W_u0: 0.0, W_nav0: 0.0, W_goal: 0.0, W_safe: 1.0e+10, W_info0: 2.0e-5}

table6:  # Target prosecution results (Sec. V.C); one run per case in the paper
  Case1: {W_info0: 2.0e-5, W_nav0: 0.0,     cap_m: 1.087732115, trace_P_final_m2: 33.80919093}
  Case2: {W_info0: 2.0e-5, W_nav0: 3.7e-7,  cap_m: 2.293602561, trace_P_final_m2: 80.99330756}
  Case3: {W_info0: 2.0e-5, W_nav0: 3.7e-5,  cap_m: 5.791082359, trace_P_final_m2: 172.9369641}
  Case4: {W_info0: 2.0e-5, W_nav0: 3.7e-3,  cap_m: 0.175401541, trace_P_final_m2: 158.5912546}
