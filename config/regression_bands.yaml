# Regression bands of the cells that are not compared with the paper or do not reproduce it
# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:
# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that
# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate
# this file (`python -m arhc.tolerance bands`) only in the commit that regenerates the report.
bands:
  table2.Adapt0.comp_back:
  - 0.07228034444000007
  - 0.16263077499000017
  table2.Adapt0.comp_back_ratio:
  - 0.608110078268187
  - 1.3682476761034206
  table2.Adapt0.comp_there:
  - 0.08691396321333329
  - 0.19555641722999992
  table2.Adapt0.cost_there:
  - 48727.71932085907
  - 48765.194262025056
  table2.Adapt1.comp_back:
  - 0.06869843181333349
  - 0.15457147158000034
  table2.Adapt1.comp_back_ratio:
  - 0.5779746772179036
  - 1.300443023740283
  table2.Adapt1.comp_there:
  - 0.08173757964666675
  - 0.1839095542050002
  table2.Adapt1.comp_there_ratio:
  - 0.7258806405381201
  - 1.6332314412107702
  table2.Adapt1.cost_there:
  - 48736.04799636051
  - 48787.158299308845
  table2.Adapt2.comp_back:
  - 0.0758645661333334
  - 0.17069527380000013
  table2.Adapt2.comp_back_ratio:
  - 0.638264905992794
  - 1.4360960384837864
  table2.Adapt2.comp_there:
  - 0.08680680241999993
  - 0.1953153054449998
  table2.Adapt2.cost_back:
  - 64269.42570704456
  - 65215.20098234241
  table2.Adapt2.cost_there:
  - 48736.32404128905
  - 48782.10029819047
  table2.Adapt3.comp_back:
  - 0.07261794824666683
  - 0.16339038355500038
  table2.Adapt3.comp_back_ratio:
  - 0.6109504116795224
  - 1.3746384262789253
  table2.Adapt3.comp_there:
  - 0.0823676655266667
  - 0.1853272474350001
  table2.Adapt3.cost_back:
  - 64151.08171484828
  - 64946.10394511211
  table2.Adapt3.cost_there:
  - 48729.80590124147
  - 48773.699641323015
  table2.Long.comp_back:
  - 0.06965111929999994
  - 0.15671501842499985
  table2.Long.comp_back_ratio:
  - 0.5859898418739432
  - 1.318477144216372
  table2.Long.comp_there:
  - 0.06751361511333355
  - 0.15190563400500048
  table2.Long.comp_there_ratio:
  - 0.5995629720791366
  - 1.3490166871780571
  table2.Long.cost_back:
  - 64435.46023908836
  - 65310.37502985
  table2.Long.cost_there:
  - 48720.50787919313
  - 48754.5620645838
  table2.Short.comp_back:
  - 0.07924041717999966
  - 0.17829093865499923
  table2.Short.comp_there:
  - 0.07506980724000013
  - 0.1689070662900003
  table2.Short.cost_back:
  - 64506.51849848603
  - 65642.90371486345
  table2.Short.cost_there:
  - 48749.60052930487
  - 48798.28500960809
  table4.Adapt0.with_info_there:
  - 49092.45959873464
  - 49396.71269178796
  table4.Adapt0.without_info_there:
  - 49088.24559766827
  - 49389.65771438981
  table4.Adapt1.with_info_there:
  - 49089.93780192525
  - 49392.3779896478
  table4.Adapt1.without_info_there:
  - 49086.541861953294
  - 49386.76171712167
  table4.Adapt2.with_info_there:
  - 49086.89655648589
  - 49399.67382924021
  table4.Adapt2.without_info_there:
  - 49086.9711893096
  - 49399.819977801206
  table4.Adapt3.with_info_back:
  - 70726.5450552699
  - 75560.90367480509
  table4.Adapt3.with_info_there:
  - 49067.59488665798
  - 49356.972141562495
  table4.Adapt3.without_info_back:
  - 70471.7752328354
  - 75102.37154072362
  table4.Adapt3.without_info_there:
  - 49068.76085384741
  - 49380.24881004818
  table4.Long.with_info_back:
  - 70081.59475373456
  - 74926.65538809281
  table4.Long.with_info_there:
  - 49146.03927798708
  - 49464.766657968175
  table4.Long.without_info_there:
  - 49150.80784880665
  - 49472.89162675501
  table4.Short.with_info_back:
  - 65825.67492925929
  - 67660.1264423937
  table4.Short.with_info_there:
  - 49031.07608201937
  - 49365.61321720602
  table4.Short.without_info_back:
  - 65830.56536713924
  - 67666.36035679847
  table4.Short.without_info_there:
  - 49030.86898479737
  - 49365.40136524933
