# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.05362934208000015
  - 0.12066601968000035
  table2.Adapt0.comp_back_ratio:
  - 0.510215421602542
  - 1.1479846986057194
  table2.Adapt0.comp_there:
  - 0.06184332130666761
  - 0.13914747294000213
  table2.Adapt0.comp_there_ratio:
  - 0.6292508722119504
  - 1.4158144624768885
  table2.Adapt0.cost_there:
  - 48727.719320821314
  - 48765.194261990626
  table2.Adapt0.evals_back_ratio:
  - 0.9832094438856221
  - 1.0032780216060782
  table2.Adapt1.comp_back:
  - 0.04250978525333304
  - 0.09564701681999935
  table2.Adapt1.comp_back_ratio:
  - 0.40442688953574385
  - 0.9099605014554236
  table2.Adapt1.comp_there:
  - 0.04939747057333388
  - 0.11114430879000123
  table2.Adapt1.comp_there_ratio:
  - 0.5026153315601964
  - 1.130884496010442
  table2.Adapt1.cost_there:
  - 48736.04799671554
  - 48787.15829941132
  table2.Adapt1.evals_back_ratio:
  - 0.9836672960879498
  - 1.0054047948985456
  table2.Adapt2.comp_back:
  - 0.05520340981333175
  - 0.12420767207999645
  table2.Adapt2.comp_back_ratio:
  - 0.5251906870271059
  - 1.1816790458109883
  table2.Adapt2.comp_there:
  - 0.0626944815733342
  - 0.14106258354000192
  table2.Adapt2.comp_there_ratio:
  - 0.6379113601818028
  - 1.4353005604090563
  table2.Adapt2.cost_back:
  - 64265.30082887485
  - 65211.483234570325
  table2.Adapt2.cost_there:
  - 48736.3218141919
  - 48782.09887849891
  table2.Adapt2.evals_back_ratio:
  - 0.9858602347405373
  - 1.0058230065317488
  table2.Adapt3.comp_back:
  - 0.043141421586666645
  - 0.09706819856999996
  table2.Adapt3.comp_back_ratio:
  - 0.41043611108521855
  - 0.9234812499417417
  table2.Adapt3.comp_there:
  - 0.0469570238133337
  - 0.10565330358000083
  table2.Adapt3.cost_back:
  - 64151.08160463225
  - 64946.1038667505
  table2.Adapt3.cost_there:
  - 48729.80590124771
  - 48773.699640867
  table2.Adapt3.evals_back_ratio:
  - 1.088346008690609
  - 1.1082797596832816
  table2.Adapt3.stage_evals_there_ratio:
  - 3.0459818569940937
  - 3.1042437730405177
  table2.Long.comp_back:
  - 0.05913080358000058
  - 0.13304430805500128
  table2.Long.comp_back_ratio:
  - 0.5625548758972768
  - 1.2657484707688726
  table2.Long.comp_there:
  - 0.05926407482666696
  - 0.13334416836000065
  table2.Long.comp_there_ratio:
  - 0.6030072445590638
  - 1.3567663002578938
  table2.Long.cost_back:
  - 64435.46023827153
  - 65310.37503146885
  table2.Long.cost_there:
  - 48720.5078786997
  - 48754.56206445451
  table2.Long.evals_back_ratio:
  - 0.9148460746809096
  - 0.927910513765534
  table2.Long.evals_there_ratio:
  - 1.0224157785742587
  - 1.041865773550335
  table2.Short.comp_back:
  - 0.07007411616000041
  - 0.1576667613600009
  table2.Short.comp_there:
  - 0.0655205780266676
  - 0.14742130056000208
  table2.Short.cost_back:
  - 64557.58779391973
  - 65924.71332062066
  table2.Short.cost_there:
  - 48749.60052930995
  - 48798.28500957166
  table4.Adapt0.with_info_back:
  - 70244.03032859539
  - 74785.61297604734
  table4.Adapt0.with_info_there:
  - 49087.44369313344
  - 49391.60868999253
  table4.Adapt0.without_info_there:
  - 49087.442569690626
  - 49391.60870592565
  table4.Adapt1.with_info_there:
  - 49084.925830060594
  - 49386.7675074798
  table4.Adapt1.without_info_there:
  - 49084.924208756245
  - 49386.7664073126
  table4.Adapt2.with_info_there:
  - 49087.1315021446
  - 49398.15537909444
  table4.Adapt2.without_info_there:
  - 49087.13150715884
  - 49398.15538538206
  table4.Adapt3.with_info_back:
  - 70311.18556252352
  - 75066.40297911728
  table4.Adapt3.with_info_there:
  - 49065.950731100675
  - 49353.10835262852
  table4.Adapt3.without_info_back:
  - 70311.1906453341
  - 75066.402890095
  table4.Adapt3.without_info_there:
  - 49065.95080461865
  - 49353.10839480458
  table4.Long.with_info_back:
  - 70321.32038947099
  - 75067.88605795783
  table4.Long.with_info_there:
  - 49149.3778206525
  - 49467.63025411042
  table4.Long.without_info_there:
  - 49149.377816369844
  - 49467.630251395436
  table4.Short.with_info_back:
  - 65902.70631862567
  - 67811.92208827886
  table4.Short.with_info_there:
  - 49030.91394216444
  - 49365.42139203322
  table4.Short.without_info_back:
  - 65902.70608462895
  - 67811.92294576931
  table4.Short.without_info_there:
  - 49030.91393906796
  - 49365.42141049598
  table6.Case2.trace_P_final_m2:
  - 37.411331386579974
  - 39.174202733716406
  table6.Case3.cap_m:
  - 0.6201690462110163
  - 1.0596452603435875
  table6.Case3.trace_P_final_m2:
  - 37.416284671093216
  - 39.175165960214436
  table6.Case4.trace_P_final_m2:
  - 37.416386151083984
  - 39.17152280206817
