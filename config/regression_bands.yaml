# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.0497568421
  - 0.11195289472499999
  table2.Adapt0.comp_back_ratio:
  - 0.6454078510075639
  - 1.4521676647670188
  table2.Adapt0.comp_there:
  - 0.05584861617333331
  - 0.12565938638999996
  table2.Adapt0.comp_there_ratio:
  - 0.7759707605301626
  - 1.745934211192866
  table2.Adapt0.cost_there:
  - 48727.71932085907
  - 48765.194262025056
  table2.Adapt0.evals_back_ratio:
  - 0.9837153212151917
  - 1.0040458535332049
  table2.Adapt1.comp_back:
  - 0.05063213574666665
  - 0.11392230542999995
  table2.Adapt1.comp_back_ratio:
  - 0.65676149339428
  - 1.47771336013713
  table2.Adapt1.comp_there:
  - 0.05838143472000006
  - 0.13135822812000014
  table2.Adapt1.comp_there_ratio:
  - 0.8111621988970873
  - 1.8251149475184465
  table2.Adapt1.cost_there:
  - 48736.04799636051
  - 48787.158299308845
  table2.Adapt1.evals_back_ratio:
  - 0.9840668455267908
  - 1.0057032643838137
  table2.Adapt2.comp_back:
  - 0.05073503193333335
  - 0.11415382185000003
  table2.Adapt2.comp_back_ratio:
  - 0.6580961843415061
  - 1.4807164147683887
  table2.Adapt2.comp_there:
  - 0.05656682379999988
  - 0.12727535354999972
  table2.Adapt2.comp_there_ratio:
  - 0.7859496670182543
  - 1.768386750791072
  table2.Adapt2.cost_back:
  - 64269.42570704456
  - 65215.20098234241
  table2.Adapt2.cost_there:
  - 48736.32404128905
  - 48782.10029819047
  table2.Adapt2.evals_back_ratio:
  - 0.9862181939863492
  - 1.006875201423472
  table2.Adapt3.comp_back:
  - 0.04893024969333343
  - 0.11009306181000021
  table2.Adapt3.comp_back_ratio:
  - 0.6346859240055719
  - 1.428043329012537
  table2.Adapt3.comp_there:
  - 0.053676031753333235
  - 0.12077107144499977
  table2.Adapt3.cost_back:
  - 64151.08171484828
  - 64946.10394511211
  table2.Adapt3.cost_there:
  - 48729.80590124147
  - 48773.699641323015
  table2.Adapt3.evals_back_ratio:
  - 1.0889041362250034
  - 1.1085892619048046
  table2.Adapt3.stage_evals_there_ratio:
  - 3.046101238822224
  - 3.104302392878602
  table2.Long.comp_back:
  - 0.046918660593333356
  - 0.10556698633500006
  table2.Long.comp_back_ratio:
  - 0.6085931226269795
  - 1.369334525910704
  table2.Long.comp_there:
  - 0.0455910671
  - 0.102579900975
  table2.Long.comp_there_ratio:
  - 0.6334505209792594
  - 1.4252636722033336
  table2.Long.cost_back:
  - 64435.46023908836
  - 65310.37502985
  table2.Long.cost_there:
  - 48720.50787919313
  - 48754.5620645838
  table2.Long.evals_back_ratio:
  - 0.9152824066353845
  - 0.9280778089605637
  table2.Long.evals_there_ratio:
  - 1.0222407911459992
  - 1.0417765935592012
  table2.Short.comp_back:
  - 0.05139576163333332
  - 0.11564046367499997
  table2.Short.comp_there:
  - 0.04798171874000007
  - 0.10795886716500015
  table2.Short.cost_back:
  - 64506.51849848603
  - 65642.90371486345
  table2.Short.cost_there:
  - 48749.60052930487
  - 48798.28500960809
  table4.Adapt0.with_info_there:
  - 49092.45548250567
  - 49396.70040747602
  table4.Adapt0.without_info_there:
  - 49088.24559766827
  - 49389.65771438981
  table4.Adapt1.with_info_there:
  - 49089.925817230665
  - 49392.354619493366
  table4.Adapt1.without_info_there:
  - 49086.541861953294
  - 49386.76171712167
  table4.Adapt2.with_info_there:
  - 49086.88438073838
  - 49399.673217852425
  table4.Adapt2.without_info_there:
  - 49086.97118900842
  - 49399.819960126006
  table4.Adapt3.with_info_back:
  - 71003.19223177109
  - 75936.54755026873
  table4.Adapt3.with_info_there:
  - 49067.50999902409
  - 49356.55235984926
  table4.Adapt3.without_info_back:
  - 70471.77523283548
  - 75102.37154072362
  table4.Adapt3.without_info_there:
  - 49068.7608538474
  - 49380.24881004818
  table4.Long.with_info_back:
  - 70065.2507092221
  - 74915.02191700519
  table4.Long.with_info_there:
  - 49146.238900555654
  - 49464.84040681508
  table4.Long.without_info_there:
  - 49150.822554299186
  - 49472.90561490637
  table4.Short.with_info_back:
  - 65825.67492926354
  - 67660.12644239386
  table4.Short.with_info_there:
  - 49031.07608201882
  - 49365.61321720546
  table4.Short.without_info_back:
  - 65828.28083388157
  - 67660.61339078237
  table4.Short.without_info_there:
  - 49030.86898479769
  - 49365.40136524979
  table6.Case2.trace_P_final_m2:
  - 37.41133138657725
  - 39.17420273371556
  table6.Case3.cap_m:
  - 0.6201690462108694
  - 1.0596452603434998
  table6.Case3.trace_P_final_m2:
  - 37.41628467109336
  - 39.175165960213974
  table6.Case4.trace_P_final_m2:
  - 37.416386151082776
  - 39.17152280206835
