# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.06142642083333338
  - 0.13820944687500009
  table2.Adapt0.comp_back_ratio:
  - 0.5358347731860569
  - 1.205628239668628
  table2.Adapt0.comp_there:
  - 0.07117843505333343
  - 0.16015147887000022
  table2.Adapt0.comp_there_ratio:
  - 0.6456087633598409
  - 1.4526197175596418
  table2.Adapt0.cost_there:
  - 48727.71932085907
  - 48765.194262025056
  table2.Adapt1.comp_back:
  - 0.06443916154666672
  - 0.14498811348000012
  table2.Adapt1.comp_back_ratio:
  - 0.5621155040978821
  - 1.2647598842202348
  table2.Adapt1.comp_there:
  - 0.0764290567133334
  - 0.17196537760500016
  table2.Adapt1.comp_there_ratio:
  - 0.6932334035228761
  - 1.5597751579264711
  table2.Adapt1.cost_there:
  - 48736.04799636051
  - 48787.158299308845
  table2.Adapt2.comp_back:
  - 0.06238442294666671
  - 0.1403649516300001
  table2.Adapt2.comp_back_ratio:
  - 0.5441916143977976
  - 1.2244311323950448
  table2.Adapt2.comp_there:
  - 0.0700399286066667
  - 0.1575898393650001
  table2.Adapt2.comp_there_ratio:
  - 0.635282184269433
  - 1.429384914606224
  table2.Adapt2.cost_back:
  - 64269.42570704456
  - 65215.20098234241
  table2.Adapt2.cost_there:
  - 48736.32404128905
  - 48782.10029819047
  table2.Adapt3.comp_back:
  - 0.05926625566666655
  - 0.13334907524999975
  table2.Adapt3.comp_back_ratio:
  - 0.5169912267703227
  - 1.163230260233226
  table2.Adapt3.comp_there:
  - 0.06566142959333333
  - 0.14773821658500003
  table2.Adapt3.cost_back:
  - 64151.08171484828
  - 64946.10394511211
  table2.Adapt3.cost_there:
  - 48729.80590124147
  - 48773.699641323015
  table2.Long.comp_back:
  - 0.05589768030000004
  - 0.12576978067500008
  table2.Long.comp_back_ratio:
  - 0.4876064800592072
  - 1.097114580133216
  table2.Long.comp_there:
  - 0.05468654473999996
  - 0.12304472566499991
  table2.Long.comp_there_ratio:
  - 0.49602260144606153
  - 1.1160508532536384
  table2.Long.cost_back:
  - 64435.46023908836
  - 65310.37502985
  table2.Long.cost_there:
  - 48720.50787919313
  - 48754.5620645838
  table2.Short.comp_back:
  - 0.07642457949999996
  - 0.1719553038749999
  table2.Short.comp_there:
  - 0.07350007113999983
  - 0.16537516006499964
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
