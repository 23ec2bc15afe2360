# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.03933132852666706
  - 0.0884954891850009
  table2.Adapt0.comp_back_ratio:
  - 0.5958127254428297
  - 1.3405786322463666
  table2.Adapt0.comp_there:
  - 0.047648657859999666
  - 0.10720948018499925
  table2.Adapt0.comp_there_ratio:
  - 0.7490020013480453
  - 1.6852545030331019
  table2.Adapt0.cost_there:
  - 48727.71932107123
  - 48765.194262674995
  table2.Adapt0.evals_back_ratio:
  - 0.9844465340089699
  - 1.004294872968898
  table2.Adapt1.comp_back:
  - 0.04289215126666623
  - 0.096507340349999
  table2.Adapt1.comp_back_ratio:
  - 0.6497540384116821
  - 1.4619465864262848
  table2.Adapt1.comp_there:
  - 0.05137806468666786
  - 0.11560064554500268
  table2.Adapt1.comp_there_ratio:
  - 0.8076255450630195
  - 1.817157476391794
  table2.Adapt1.cost_there:
  - 48736.047996247544
  - 48787.15829939739
  table2.Adapt1.evals_back_ratio:
  - 0.9848020002096499
  - 1.0064635711215228
  table2.Adapt2.comp_back:
  - 0.043349051879998594
  - 0.09753536672999683
  table2.Adapt2.comp_back_ratio:
  - 0.6566754216927347
  - 1.4775196988086532
  table2.Adapt2.comp_there:
  - 0.05216369111333319
  - 0.11736830500499967
  table2.Adapt2.comp_there_ratio:
  - 0.8199750170589186
  - 1.844943788382567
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
  - 0.03554859672666641
  - 0.07998434263499943
  table2.Adapt3.comp_back_ratio:
  - 0.5385098112570159
  - 1.2116470753282857
  table2.Adapt3.comp_there:
  - 0.04017765534666695
  - 0.09039972453000064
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
  - 0.033655184506667137
  - 0.07572416514000106
  table2.Long.comp_back_ratio:
  - 0.5098273553765936
  - 1.1471115495973356
  table2.Long.comp_there:
  - 0.03380329179333328
  - 0.07605740653499987
  table2.Long.comp_there_ratio:
  - 0.5313629878043905
  - 1.1955667225598787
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
  - 0.04400860297999912
  - 0.09901935670499801
  table2.Short.comp_there:
  - 0.04241079710000076
  - 0.0954242934750017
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
