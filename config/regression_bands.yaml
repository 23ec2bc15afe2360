# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.report.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.027273266093333557
  - 0.0613648487100005
  table2.Adapt0.comp_back_ratio:
  - 0.7493885174059631
  - 1.686124164163417
  table2.Adapt0.comp_there:
  - 0.025218852346667
  - 0.05674241778000075
  table2.Adapt0.comp_there_ratio:
  - 0.7761033588722972
  - 1.7462325574626687
  table2.Adapt0.cost_back:
  - 64398.42070831671
  - 65333.749752756994
  table2.Adapt0.cost_there:
  - 48742.00111940636
  - 48805.58673171949
  table2.Adapt0.evals_back_ratio:
  - 1.4836904097497
  - 1.4992581094903241
  table2.Adapt1.comp_back:
  - 0.026696548566667092
  - 0.060067234275000964
  table2.Adapt1.comp_back_ratio:
  - 0.7335420290979032
  - 1.6504695654702823
  table2.Adapt1.comp_there:
  - 0.023977753753332942
  - 0.05394994594499912
  table2.Adapt1.comp_there_ratio:
  - 0.7379088853991398
  - 1.6602949921480645
  table2.Adapt1.cost_back:
  - 64446.25336708214
  - 65357.1716915856
  table2.Adapt1.cost_there:
  - 48742.1230121901
  - 48805.37023919408
  table2.Adapt1.evals_back_ratio:
  - 1.484344579545898
  - 1.499984830657853
  table2.Adapt2.comp_back:
  - 0.028043650473333816
  - 0.06309821356500109
  table2.Adapt2.comp_back_ratio:
  - 0.7705563968372506
  - 1.7337518928838138
  table2.Adapt2.comp_there:
  - 0.025587749819999756
  - 0.05757243709499945
  table2.Adapt2.comp_there_ratio:
  - 0.7874560788215416
  - 1.7717761773484686
  table2.Adapt2.cost_back:
  - 64486.59403531134
  - 65284.83359210204
  table2.Adapt2.cost_there:
  - 48745.59830479387
  - 48810.97719217505
  table2.Adapt2.evals_back_ratio:
  - 1.4855710702792595
  - 1.5020253893548445
  table2.Adapt3.comp_back:
  - 0.022507027660000425
  - 0.050640812235000957
  table2.Adapt3.comp_back_ratio:
  - 0.6184264118431135
  - 1.3914594266470055
  table2.Adapt3.comp_there:
  - 0.02133851109333339
  - 0.04801164996000013
  table2.Adapt3.cost_back:
  - 64325.35383327351
  - 65195.73657829504
  table2.Adapt3.cost_there:
  - 48733.22432912436
  - 48785.37882808884
  table2.Adapt3.evals_back_ratio:
  - 1.5350239349904617
  - 1.5587450945032735
  table2.Adapt3.stage_evals_there_ratio:
  - 3.4347148294402294
  - 3.548628992213541
  table2.Long.comp_back:
  - 0.028956859946666413
  - 0.06515293487999943
  table2.Long.comp_back_ratio:
  - 0.7956486865160827
  - 1.790209544661186
  table2.Long.comp_there:
  - 0.029385483246666736
  - 0.06611733730500016
  table2.Long.comp_there_ratio:
  - 0.9043302976805685
  - 2.034743169781279
  table2.Long.cost_back:
  - 64600.41243822257
  - 65512.22146805251
  table2.Long.cost_there:
  - 48725.27448769856
  - 48792.52259657593
  table2.Long.evals_back_ratio:
  - 1.5591135995768766
  - 1.5832524730000894
  table2.Long.evals_there_ratio:
  - 1.8885259191742627
  - 1.9358745771694905
  table2.Short.comp_back:
  - 0.024262684806666112
  - 0.05459104081499875
  table2.Short.comp_there:
  - 0.021662795346666878
  - 0.04874128953000048
  table2.Short.cost_back:
  - 64293.29983765826
  - 65275.372798307966
  table2.Short.cost_there:
  - 48757.66800051517
  - 48810.296297956775
  table4.Adapt0.with_info_back:
  - 65048.98940527303
  - 66964.75070393474
  table4.Adapt0.with_info_there:
  - 49100.125324754845
  - 49376.48857896243
  table4.Adapt0.without_info_back:
  - 65048.98847430656
  - 66964.74977031634
  table4.Adapt0.without_info_there:
  - 49100.12534436499
  - 49376.488579781166
  table4.Adapt1.with_info_back:
  - 65096.457518261675
  - 67023.01976363901
  table4.Adapt1.with_info_there:
  - 49096.33139405978
  - 49370.922848276554
  table4.Adapt1.without_info_back:
  - 65096.47998486956
  - 67025.66332217904
  table4.Adapt1.without_info_there:
  - 49096.33875942662
  - 49370.93021984765
  table4.Adapt2.with_info_back:
  - 64971.1778309067
  - 66903.99656750311
  table4.Adapt2.with_info_there:
  - 49109.96042862613
  - 49388.0134354237
  table4.Adapt2.without_info_back:
  - 64971.1766465052
  - 66903.99594183228
  table4.Adapt2.without_info_there:
  - 49109.96044914878
  - 49388.01344253954
  table4.Adapt3.with_info_back:
  - 65172.765508378056
  - 67125.79746075293
  table4.Adapt3.with_info_there:
  - 49089.82564816038
  - 49354.91812029713
  table4.Adapt3.without_info_back:
  - 65172.76458291573
  - 67125.80055712185
  table4.Adapt3.without_info_there:
  - 49089.82567753012
  - 49354.918125900615
  table4.Long.with_info_back:
  - 68727.0504799296
  - 72998.70109567378
  table4.Long.with_info_there:
  - 49153.32881761673
  - 49498.933039276344
  table4.Long.without_info_there:
  - 49153.32881711066
  - 49498.932972060065
  table4.Short.with_info_back:
  - 65219.25171645527
  - 67219.91753600998
  table4.Short.with_info_there:
  - 49112.02731015976
  - 49404.54356624522
  table4.Short.without_info_back:
  - 65219.251927911784
  - 67219.91727356584
  table4.Short.without_info_there:
  - 49112.02729077515
  - 49404.543539367216
  table6.Case2.trace_P_final_m2:
  - 30.87747959418038
  - 32.86371969595805
  table6.Case3.cap_m:
  - 0.3201992652147035
  - 0.6143342689685319
  table6.Case3.trace_P_final_m2:
  - 30.88580926116088
  - 32.876082804526696
  table6.Case4.trace_P_final_m2:
  - 30.88694820668303
  - 32.87380054916541
