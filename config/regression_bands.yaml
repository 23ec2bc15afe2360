# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.05905463609333253
  - 0.13287293120999819
  table2.Adapt0.comp_back_ratio:
  - 0.4398919923338683
  - 0.9897569827512036
  table2.Adapt0.comp_there:
  - 0.06619676187333405
  - 0.14894271421500163
  table2.Adapt0.comp_there_ratio:
  - 0.526245105915315
  - 1.1840514883094588
  table2.Adapt0.cost_there:
  - 48727.7193210797
  - 48765.19426268339
  table2.Adapt0.evals_back_ratio:
  - 0.9825797101954513
  - 1.003014755414349
  table2.Adapt1.comp_back:
  - 0.06011103833333311
  - 0.13524983624999948
  table2.Adapt1.comp_back_ratio:
  - 0.4477610254327325
  - 1.0074623072236482
  table2.Adapt1.comp_there:
  - 0.0673852480333335
  - 0.1516168080750004
  table2.Adapt1.comp_there_ratio:
  - 0.5356932270536957
  - 1.2053097608708152
  table2.Adapt1.cost_there:
  - 48736.04799245257
  - 48787.158297523376
  table2.Adapt1.evals_back_ratio:
  - 0.9831080930207198
  - 1.0049738157440085
  table2.Adapt2.comp_back:
  - 0.09349139703333086
  - 0.2103556433249944
  table2.Adapt2.comp_back_ratio:
  - 0.6964079304810395
  - 1.566917843582339
  table2.Adapt2.comp_there:
  - 0.10417153250000057
  - 0.2343859481250013
  table2.Adapt2.comp_there_ratio:
  - 0.8281335461501849
  - 1.863300478837916
  table2.Adapt2.cost_back:
  - 64269.566450109705
  - 65214.74235251086
  table2.Adapt2.cost_there:
  - 48736.32360689226
  - 48782.10026640586
  table2.Adapt2.evals_back_ratio:
  - 0.9852478301783052
  - 1.005358930368578
  table2.Adapt3.comp_back:
  - 0.07994609624666525
  - 0.17987871655499682
  table2.Adapt3.comp_back_ratio:
  - 0.5955103592828898
  - 1.339898308386502
  table2.Adapt3.comp_there:
  - 0.085608027813335
  - 0.19261806258000375
  table2.Adapt3.cost_back:
  - 64142.5062968013
  - 64863.30647847234
  table2.Adapt3.cost_there:
  - 48729.80590124268
  - 48773.69964131948
  table2.Adapt3.evals_back_ratio:
  - 1.0873974158865634
  - 1.1074498035369469
  table2.Adapt3.stage_evals_there_ratio:
  - 3.0461917653849233
  - 3.1043882590567446
  table2.Long.comp_back:
  - 0.06822816823333376
  - 0.15351337852500097
  table2.Long.comp_back_ratio:
  - 0.5082247024605763
  - 1.1435055805362966
  table2.Long.comp_there:
  - 0.0649696305266669
  - 0.14618166868500054
  table2.Long.comp_there_ratio:
  - 0.5164897667231273
  - 1.1621019751270363
  table2.Long.cost_back:
  - 64435.46023641616
  - 65310.37502795925
  table2.Long.cost_there:
  - 48720.50787958053
  - 48754.56206557334
  table2.Long.evals_back_ratio:
  - 0.9143263502989964
  - 0.9274363781470247
  table2.Long.evals_there_ratio:
  - 1.022299825433877
  - 1.0418258491584598
  table2.Short.comp_back:
  - 0.08949869077333476
  - 0.2013720542400032
  table2.Short.comp_there:
  - 0.08386049406666486
  - 0.18868611164999594
  table2.Short.cost_back:
  - 64557.5807012366
  - 65924.7899728451
  table2.Short.cost_there:
  - 48749.6005298669
  - 48798.285010702086
  table4.Adapt0.with_info_there:
  - 49096.69172985546
  - 49420.29121710413
  table4.Adapt0.without_info_there:
  - 49087.771474097106
  - 49389.62529907178
  table4.Adapt1.with_info_there:
  - 49092.0170688726
  - 49418.73078197435
  table4.Adapt1.without_info_there:
  - 49086.890382840575
  - 49386.801114413494
  table4.Adapt2.with_info_there:
  - 49089.52772787184
  - 49401.477515697785
  table4.Adapt2.without_info_there:
  - 49082.90228071009
  - 49395.07691696744
  table4.Adapt3.with_info_back:
  - 70608.68287762406
  - 75393.28632414102
  table4.Adapt3.with_info_there:
  - 49072.76275282214
  - 49384.0696136802
  table4.Adapt3.without_info_back:
  - 70667.88336087912
  - 75538.42522224458
  table4.Adapt3.without_info_there:
  - 49064.31979188222
  - 49372.129547846045
  table4.Long.with_info_back:
  - 70039.77610090745
  - 74739.57842413578
  table4.Long.with_info_there:
  - 49149.928566071394
  - 49469.24341569066
  table4.Long.without_info_there:
  - 49144.173037953115
  - 49461.310009606954
  table4.Short.with_info_back:
  - 65830.89391785185
  - 67666.34365674717
  table4.Short.with_info_there:
  - 49030.89345210084
  - 49365.42485509973
  table4.Short.without_info_back:
  - 65828.1560243375
  - 67666.80169831011
  table4.Short.without_info_there:
  - 49031.01047630357
  - 49365.53858532717
  table6.Case2.trace_P_final_m2:
  - 37.41133138658539
  - 39.17420273371664
  table6.Case3.cap_m:
  - 0.6201690462110185
  - 1.0596452603435587
  table6.Case3.trace_P_final_m2:
  - 37.4162846710924
  - 39.17516596021349
  table6.Case4.trace_P_final_m2:
  - 37.41638615108305
  - 39.17152280206878
