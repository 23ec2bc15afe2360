# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.report.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.026654404533332916
  - 0.05997241019999906
  table2.Adapt0.comp_back_ratio:
  - 0.5618763623462811
  - 1.2642218152791325
  table2.Adapt0.comp_there:
  - 0.03186035125333315
  - 0.07168579031999958
  table2.Adapt0.comp_there_ratio:
  - 0.7040834068156719
  - 1.5841876653352618
  table2.Adapt0.cost_there:
  - 48727.71932107123
  - 48765.194262674995
  table2.Adapt0.evals_back_ratio:
  - 0.9844465340089699
  - 1.004294872968898
  table2.Adapt1.comp_back:
  - 0.026670864693333046
  - 0.060009445559999354
  table2.Adapt1.comp_back_ratio:
  - 0.5622233434545233
  - 1.2650025227726773
  table2.Adapt1.comp_there:
  - 0.032153203599999736
  - 0.0723447080999994
  table2.Adapt1.comp_there_ratio:
  - 0.7105551646533511
  - 1.59874912047004
  table2.Adapt1.cost_there:
  - 48736.047996247544
  - 48787.15829939739
  table2.Adapt1.evals_back_ratio:
  - 0.9848020002096499
  - 1.0064635711215228
  table2.Adapt2.comp_back:
  - 0.026763907433333217
  - 0.060218791724999735
  table2.Adapt2.comp_back_ratio:
  - 0.5641846897013939
  - 1.2694155518281365
  table2.Adapt2.comp_there:
  - 0.03210058670666641
  - 0.07222632008999944
  table2.Adapt2.comp_there_ratio:
  - 0.7093923814429712
  - 1.5961328582466852
  table2.Adapt2.cost_back:
  - 64264.589280367734
  - 65210.94255118305
  table2.Adapt2.cost_there:
  - 48736.32502049386
  - 48782.10036983819
  table2.Adapt2.evals_back_ratio:
  - 0.9866458918948691
  - 1.0064529311606192
  table2.Adapt3.comp_back:
  - 0.027225410153333296
  - 0.061257172844999916
  table2.Adapt3.comp_back_ratio:
  - 0.5739131932664344
  - 1.2913046848494774
  table2.Adapt3.comp_there:
  - 0.030579262333333135
  - 0.06880334024999955
  table2.Adapt3.cost_back:
  - 64151.08162009855
  - 64946.103881848416
  table2.Adapt3.cost_there:
  - 48729.80590124572
  - 48773.6996409527
  table2.Adapt3.evals_back_ratio:
  - 1.0896149612483899
  - 1.1094266923564295
  table2.Adapt3.stage_evals_there_ratio:
  - 3.045948603837962
  - 3.103990805379021
  table2.Long.comp_back:
  - 0.024511686579999904
  - 0.055151294804999786
  table2.Long.comp_back_ratio:
  - 0.5167077461182494
  - 1.1625924287660612
  table2.Long.comp_there:
  - 0.0247851909066666
  - 0.05576667953999985
  table2.Long.comp_there_ratio:
  - 0.5477291042206249
  - 1.2323904844964062
  table2.Long.cost_back:
  - 64435.46023804856
  - 65310.3750314015
  table2.Long.cost_there:
  - 48720.50787869955
  - 48754.56206445447
  table2.Long.evals_back_ratio:
  - 0.9158532267869433
  - 0.9288307705288626
  table2.Long.evals_there_ratio:
  - 1.0224209287819643
  - 1.0418986527843674
  table2.Short.comp_back:
  - 0.03162546818666603
  - 0.07115730341999855
  table2.Short.comp_there:
  - 0.030167213093333745
  - 0.06787622946000094
  table2.Short.cost_back:
  - 64557.587793945626
  - 65924.71331937266
  table2.Short.cost_there:
  - 48749.60052941325
  - 48798.285009783256
  table4.Adapt0.with_info_back:
  - 70244.03001194648
  - 74785.6128644539
  table4.Adapt0.with_info_there:
  - 49087.44369771275
  - 49391.608694469374
  table4.Adapt0.without_info_there:
  - 49087.442569813014
  - 49391.60870586037
  table4.Adapt1.with_info_there:
  - 49084.9258301643
  - 49386.76751662132
  table4.Adapt1.without_info_there:
  - 49084.924208762684
  - 49386.766407295116
  table4.Adapt2.with_info_there:
  - 49087.13149876782
  - 49398.15538548654
  table4.Adapt2.without_info_there:
  - 49087.13150678942
  - 49398.155385336366
  table4.Adapt3.with_info_back:
  - 70311.18555694478
  - 75066.40297953723
  table4.Adapt3.with_info_there:
  - 49065.95073109917
  - 49353.10835262372
  table4.Adapt3.without_info_back:
  - 70311.19065954167
  - 75066.40289442126
  table4.Adapt3.without_info_there:
  - 49065.950804620465
  - 49353.108394805095
  table4.Long.with_info_back:
  - 70321.3205369227
  - 75067.89198592982
  table4.Long.with_info_there:
  - 49149.377820117545
  - 49467.63025309231
  table4.Long.without_info_there:
  - 49149.37781642129
  - 49467.6302514259
  table4.Short.with_info_back:
  - 65902.70631863015
  - 67811.92208828298
  table4.Short.with_info_there:
  - 49030.91394216396
  - 49365.421392033124
  table4.Short.without_info_back:
  - 65902.70608462591
  - 67811.92294577451
  table4.Short.without_info_there:
  - 49030.913939067505
  - 49365.42141049563
  table6.Case2.trace_P_final_m2:
  - 37.411331386589495
  - 39.17420273371844
  table6.Case3.cap_m:
  - 0.620169046211005
  - 1.0596452603435722
  table6.Case3.trace_P_final_m2:
  - 37.41628467109478
  - 39.175165960214365
  table6.Case4.trace_P_final_m2:
  - 37.41638615108365
  - 39.17152280206922
