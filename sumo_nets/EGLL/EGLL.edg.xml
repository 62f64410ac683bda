<?xml version='1.0' encoding='UTF-8'?>
<edges version="1.20">
    <edge id="S_103.1" from="0" to="521" name="103" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="660.21,360.54 660.12,410.84 641.31,451.93" />
    <edge id="-S_103.1" from="521" to="0" name="103" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="641.31,451.93 660.12,410.84 660.21,360.54" />
    <edge id="S_104.1" from="1" to="429" name="104" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="790.16,316.74 807.99,275.33 829.46,247.66" />
    <edge id="-S_104.1" from="429" to="1" name="104" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="829.46,247.66 807.99,275.33 790.16,316.74" />
    <edge id="S_105.1" from="2" to="522" name="105" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="706.03,366.17 705.94,416.47 708.76,451.36" />
    <edge id="-S_105.1" from="522" to="2" name="105" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="708.76,451.36 705.94,416.47 706.03,366.17" />
    <edge id="S_106.1" from="3" to="429" name="106" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="825.30,340.72 843.14,299.31 829.46,247.66" />
    <edge id="-S_106.1" from="429" to="3" name="106" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="829.46,247.66 843.14,299.31 825.30,340.72" />
    <edge id="S_117.1" from="4" to="432" name="117" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="883.31,177.38 865.63,218.96 879.81,281.80" />
    <edge id="-S_117.1" from="432" to="4" name="117" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="879.81,281.80 865.63,218.96 883.31,177.38" />
    <edge id="S_119.1" from="5" to="432" name="119" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="918.16,204.55 900.48,246.13 879.81,281.80" />
    <edge id="-S_119.1" from="432" to="5" name="119" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="879.81,281.80 900.48,246.13 918.16,204.55" />
    <edge id="S_120.1" from="6" to="428" name="120" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="981.42,145.09 1012.83,145.22 1027.96,90.92" />
    <edge id="-S_120.1" from="428" to="6" name="120" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1027.96,90.92 1012.83,145.22 981.42,145.09" />
    <edge id="S_121R.1" from="7" to="431" name="121R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="960.79,225.51 943.20,267.18 947.25,328.43" />
    <edge id="-S_121R.1" from="431" to="7" name="121R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="947.25,328.43 943.20,267.18 960.79,225.51" />
    <edge id="S_121.1" from="8" to="431" name="121" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="959.94,230.24 967.40,279.09 947.25,328.43" />
    <edge id="-S_121.1" from="431" to="8" name="121" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="947.25,328.43 967.40,279.09 959.94,230.24" />
    <edge id="S_121L.1" from="9" to="431" name="121L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="995.49,262.00 978.20,304.00 947.25,328.43" />
    <edge id="-S_121L.1" from="431" to="9" name="121L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="947.25,328.43 978.20,304.00 995.49,262.00" />
    <edge id="S_122.1" from="10" to="428" name="122" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="949.73,49.65 977.59,72.88 1027.96,90.92" />
    <edge id="-S_122.1" from="428" to="10" name="122" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1027.96,90.92 977.59,72.88 949.73,49.65" />
    <edge id="S_139.1" from="11" to="427" name="139" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1087.34,14.82 1069.75,56.49 1062.05,110.76" />
    <edge id="-S_139.1" from="427" to="11" name="139" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1062.05,110.76 1069.75,56.49 1087.34,14.82" />
    <edge id="S_141.1" from="12" to="427" name="141" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1135.24,45.76 1117.68,87.46 1062.05,110.76" />
    <edge id="-S_141.1" from="427" to="12" name="141" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1062.05,110.76 1117.68,87.46 1135.24,45.76" />
    <edge id="S_216.1" from="13" to="417" name="216" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="975.21,-95.50 1006.62,-95.41 1069.71,-90.43" />
    <edge id="-S_216.1" from="417" to="13" name="216" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.71,-90.43 1006.62,-95.41 975.21,-95.50" />
    <edge id="S_217.1" from="14" to="418" name="217" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="978.92,-139.90 1010.33,-139.81 1070.02,-118.67" />
    <edge id="-S_217.1" from="418" to="14" name="217" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.02,-118.67 1010.33,-139.81 978.92,-139.90" />
    <edge id="S_218R.1" from="15" to="419" name="218R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="945.82,-189.33 977.16,-185.81 1070.03,-195.27" />
    <edge id="-S_218R.1" from="419" to="15" name="218R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.03,-195.27 977.16,-185.81 945.82,-189.33" />
    <edge id="S_218.1" from="16" to="419" name="218" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="950.01,-206.53 981.43,-206.33 1070.03,-195.27" />
    <edge id="-S_218.1" from="419" to="16" name="218" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.03,-195.27 981.43,-206.33 950.01,-206.53" />
    <edge id="S_218L.1" from="17" to="420" name="218L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="978.66,-230.05 1010.04,-227.73 1069.52,-225.50" />
    <edge id="-S_218L.1" from="420" to="17" name="218L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.52,-225.50 1010.04,-227.73 978.66,-230.05" />
    <edge id="S_219.1" from="18" to="421" name="219" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="976.29,-295.21 1007.67,-292.89 1070.58,-289.59" />
    <edge id="-S_219.1" from="421" to="18" name="219" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-289.59 1007.67,-292.89 976.29,-295.21" />
    <edge id="S_220.1" from="19" to="422" name="220" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="977.02,-337.39 1008.40,-335.07 1070.58,-326.59" />
    <edge id="-S_220.1" from="422" to="19" name="220" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-326.59 1008.40,-335.07 977.02,-337.39" />
    <edge id="S_221R.1" from="20" to="480" name="221R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="859.21,-292.22 863.00,-342.15 873.80,-412.40" />
    <edge id="-S_221R.1" from="480" to="20" name="221R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="873.80,-412.40 863.00,-342.15 859.21,-292.22" />
    <edge id="S_221.1" from="21" to="481" name="221" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="844.65,-291.00 844.77,-341.30 834.46,-411.57" />
    <edge id="-S_221.1" from="481" to="21" name="221" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="834.46,-411.57 844.77,-341.30 844.65,-291.00" />
    <edge id="S_221L.1" from="22" to="481" name="221L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="819.08,-315.75 823.01,-365.65 834.46,-411.57" />
    <edge id="-S_221L.1" from="481" to="22" name="221L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="834.46,-411.57 823.01,-365.65 819.08,-315.75" />
    <edge id="S_223.1" from="23" to="482" name="223" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="776.60,-315.08 776.69,-365.37 787.44,-413.66" />
    <edge id="-S_223.1" from="482" to="23" name="223" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="787.44,-413.66 776.69,-365.37 776.60,-315.08" />
    <edge id="S_224.1" from="24" to="483" name="224" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="731.79,-315.46 731.88,-365.76 712.81,-413.41" />
    <edge id="-S_224.1" from="483" to="24" name="224" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="712.81,-413.41 731.88,-365.76 731.79,-315.46" />
    <edge id="S_225.1" from="25" to="483" name="225" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="683.39,-316.44 683.49,-366.73 712.81,-413.41" />
    <edge id="-S_225.1" from="483" to="25" name="225" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="712.81,-413.41 683.49,-366.73 683.39,-316.44" />
    <edge id="S_226.1" from="26" to="484" name="226" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="636.03,-318.24 636.12,-368.54 647.43,-413.16" />
    <edge id="-S_226.1" from="484" to="26" name="226" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="647.43,-413.16 636.12,-368.54 636.03,-318.24" />
    <edge id="S_231.1" from="27" to="426" name="231" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1188.09,326.37 1156.68,326.14 1069.13,322.99" />
    <edge id="-S_231.1" from="426" to="27" name="231" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.13,322.99 1156.68,326.14 1188.09,326.37" />
    <edge id="S_232.1" from="28" to="425" name="232" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1187.77,242.35 1156.36,242.12 1069.15,241.42" />
    <edge id="-S_232.1" from="425" to="28" name="232" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.15,241.42 1156.36,242.12 1187.77,242.35" />
    <edge id="S_233L.1" from="29" to="424" name="233L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1165.74,183.38 1134.33,183.15 1069.90,168.67" />
    <edge id="-S_233L.1" from="424" to="29" name="233L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.90,168.67 1134.33,183.15 1165.74,183.38" />
    <edge id="S_233.1" from="30" to="424" name="233" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1191.04,160.82 1159.63,160.59 1069.90,168.67" />
    <edge id="-S_233.1" from="424" to="30" name="233" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.90,168.67 1159.63,160.59 1191.04,160.82" />
    <edge id="S_233R.1" from="31" to="423" name="233R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1198.54,144.10 1167.13,143.87 1068.86,128.04" />
    <edge id="-S_233R.1" from="423" to="31" name="233R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1068.86,128.04 1167.13,143.87 1198.54,144.10" />
    <edge id="S_236L.1" from="32" to="417" name="236L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1163.11,-93.58 1131.75,-96.58 1069.71,-90.43" />
    <edge id="-S_236L.1" from="417" to="32" name="236L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1069.71,-90.43 1131.75,-96.58 1163.11,-93.58" />
    <edge id="S_236.1" from="33" to="418" name="236" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1194.09,-116.47 1162.68,-116.47 1070.02,-118.67" />
    <edge id="-S_236.1" from="418" to="33" name="236" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.02,-118.67 1162.68,-116.47 1194.09,-116.47" />
    <edge id="S_236R.1" from="34" to="418" name="236R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1196.10,-134.10 1164.76,-137.56 1070.02,-118.67" />
    <edge id="-S_236R.1" from="418" to="34" name="236R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.02,-118.67 1164.76,-137.56 1196.10,-134.10" />
    <edge id="S_238.1" from="35" to="419" name="238" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1196.87,-205.40 1165.46,-205.26 1070.03,-195.27" />
    <edge id="-S_238.1" from="419" to="35" name="238" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.03,-195.27 1165.46,-205.26 1196.87,-205.40" />
    <edge id="S_239.1" from="36" to="421" name="239" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1194.29,-286.80 1162.88,-286.66 1070.58,-289.59" />
    <edge id="-S_239.1" from="421" to="36" name="239" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-289.59 1162.88,-286.66 1194.29,-286.80" />
    <edge id="S_241.1" from="37" to="406" name="241" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1298.49,-284.44 1329.90,-284.18 1417.75,-266.28" />
    <edge id="-S_241.1" from="406" to="37" name="241" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1417.75,-266.28 1329.90,-284.18 1298.49,-284.44" />
    <edge id="S_242.1" from="38" to="405" name="242" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1296.69,-204.74 1328.10,-204.47 1416.26,-199.41" />
    <edge id="-S_242.1" from="405" to="38" name="242" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.26,-199.41 1328.10,-204.47 1296.69,-204.74" />
    <edge id="S_243L.1" from="39" to="404" name="243L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1325.13,-138.57 1356.47,-135.26 1416.24,-131.07" />
    <edge id="-S_243L.1" from="404" to="39" name="243L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1356.47,-135.26 1325.13,-138.57" />
    <edge id="S_243.1" from="40" to="404" name="243" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1293.59,-115.87 1325.00,-115.48 1416.24,-131.07" />
    <edge id="-S_243.1" from="404" to="40" name="243" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1325.00,-115.48 1293.59,-115.87" />
    <edge id="S_243R.1" from="41" to="403" name="243R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1291.38,-98.05 1322.73,-94.84 1415.71,-94.76" />
    <edge id="-S_243R.1" from="403" to="41" name="243R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1415.71,-94.76 1322.73,-94.84 1291.38,-98.05" />
    <edge id="S_244.1" from="42" to="416" name="244" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1293.50,-26.91 1324.91,-26.67 1416.95,-29.66" />
    <edge id="-S_244.1" from="416" to="42" name="244" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1324.91,-26.67 1293.50,-26.91" />
    <edge id="S_246L.1" from="43" to="415" name="246L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1326.46,49.31 1357.81,52.51 1418.98,62.59" />
    <edge id="-S_246L.1" from="415" to="43" name="246L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1357.81,52.51 1326.46,49.31" />
    <edge id="S_246.1" from="44" to="415" name="246" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1294.62,72.14 1326.03,72.14 1418.98,62.59" />
    <edge id="-S_246.1" from="415" to="44" name="246" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1326.03,72.14 1294.62,72.14" />
    <edge id="S_246R.1" from="45" to="415" name="246R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1292.73,89.98 1324.07,93.33 1418.98,62.59" />
    <edge id="-S_246R.1" from="415" to="45" name="246R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1324.07,93.33 1292.73,89.98" />
    <edge id="S_247L.1" from="46" to="516" name="247L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1322.28,138.47 1353.69,138.48 1419.11,144.51" />
    <edge id="-S_247L.1" from="516" to="46" name="247L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1353.69,138.48 1322.28,138.47" />
    <edge id="S_247.1" from="47" to="516" name="247" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1292.20,161.40 1323.61,161.40 1419.11,144.51" />
    <edge id="-S_247.1" from="516" to="47" name="247" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1323.61,161.40 1292.20,161.40" />
    <edge id="S_247R.1" from="48" to="516" name="247R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1292.51,178.95 1323.85,182.20 1419.11,144.51" />
    <edge id="-S_247R.1" from="516" to="48" name="247R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1323.85,182.20 1292.51,178.95" />
    <edge id="S_248.1" from="49" to="515" name="248" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1291.88,242.14 1323.29,242.45 1417.61,229.75" />
    <edge id="-S_248.1" from="515" to="49" name="248" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1417.61,229.75 1323.29,242.45 1291.88,242.14" />
    <edge id="S_249.1" from="50" to="514" name="249" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1291.36,326.34 1322.77,326.64 1416.85,326.75" />
    <edge id="-S_249.1" from="514" to="50" name="249" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1322.77,326.64 1291.36,326.34" />
    <edge id="S_251.1" from="51" to="406" name="251" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1535.87,-270.13 1504.46,-270.01 1417.75,-266.28" />
    <edge id="-S_251.1" from="406" to="51" name="251" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1417.75,-266.28 1504.46,-270.01 1535.87,-270.13" />
    <edge id="S_252.1" from="52" to="405" name="252" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1540.71,-196.02 1509.29,-195.89 1416.26,-199.41" />
    <edge id="-S_252.1" from="405" to="52" name="252" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.26,-199.41 1509.29,-195.89 1540.71,-196.02" />
    <edge id="S_253R.1" from="53" to="404" name="253R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1545.52,-132.12 1514.17,-135.30 1416.24,-131.07" />
    <edge id="-S_253R.1" from="404" to="53" name="253R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1514.17,-135.30 1545.52,-132.12" />
    <edge id="S_253.1" from="54" to="404" name="253" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1546.09,-114.59 1514.67,-114.80 1416.24,-131.07" />
    <edge id="-S_253.1" from="404" to="54" name="253" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1514.67,-114.80 1546.09,-114.59" />
    <edge id="S_253L.1" from="55" to="403" name="253L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1512.87,-91.50 1481.53,-94.84 1415.71,-94.76" />
    <edge id="-S_253L.1" from="403" to="55" name="253L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1415.71,-94.76 1481.53,-94.84 1512.87,-91.50" />
    <edge id="S_254R.1" from="56" to="416" name="254R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1547.35,-43.06 1516.02,-46.59 1416.95,-29.66" />
    <edge id="-S_254R.1" from="416" to="56" name="254R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1516.02,-46.59 1547.35,-43.06" />
    <edge id="S_254.1" from="57" to="416" name="254" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1547.74,-25.24 1516.33,-25.60 1416.95,-29.66" />
    <edge id="-S_254.1" from="416" to="57" name="254" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1516.33,-25.60 1547.74,-25.24" />
    <edge id="S_254L.1" from="58" to="416" name="254L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1514.07,-2.32 1482.74,-5.92 1416.95,-29.66" />
    <edge id="-S_254L.1" from="416" to="58" name="254L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1482.74,-5.92 1514.07,-2.32" />
    <edge id="S_255R.1" from="59" to="415" name="255R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1546.51,55.41 1515.13,52.95 1418.98,62.59" />
    <edge id="-S_255R.1" from="415" to="59" name="255R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1515.13,52.95 1546.51,55.41" />
    <edge id="S_255.1" from="60" to="415" name="255" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1546.66,73.98 1515.25,73.80 1418.98,62.59" />
    <edge id="-S_255.1" from="415" to="60" name="255" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1515.25,73.80 1546.66,73.98" />
    <edge id="S_255L.1" from="61" to="415" name="255L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1513.87,96.88 1482.51,94.03 1418.98,62.59" />
    <edge id="-S_255L.1" from="415" to="61" name="255L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1482.51,94.03 1513.87,96.88" />
    <edge id="S_256.1" from="62" to="516" name="256" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1542.17,154.98 1510.76,154.71 1419.11,144.51" />
    <edge id="-S_256.1" from="516" to="62" name="256" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1510.76,154.71 1542.17,154.98" />
    <edge id="S_257.1" from="63" to="515" name="257" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1541.17,228.98 1509.76,228.72 1417.61,229.75" />
    <edge id="-S_257.1" from="515" to="63" name="257" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1417.61,229.75 1509.76,228.72 1541.17,228.98" />
    <edge id="S_258R.1" from="64" to="514" name="258R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1531.04,297.88 1499.63,297.61 1416.85,326.75" />
    <edge id="-S_258R.1" from="514" to="64" name="258R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1499.63,297.61 1531.04,297.88" />
    <edge id="S_258.1" from="65" to="514" name="258" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1544.70,320.89 1513.29,320.63 1416.85,326.75" />
    <edge id="-S_258.1" from="514" to="65" name="258" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1513.29,320.63 1544.70,320.89" />
    <edge id="S_258L.1" from="66" to="514" name="258L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1530.65,343.03 1499.24,342.77 1416.85,326.75" />
    <edge id="-S_258L.1" from="514" to="66" name="258L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1499.24,342.77 1530.65,343.03" />
    <edge id="S_301.1" from="67" to="485" name="301" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="452.70,-291.71 452.97,-342.00 490.97,-414.57" />
    <edge id="-S_301.1" from="485" to="67" name="301" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="490.97,-414.57 452.97,-342.00 452.70,-291.71" />
    <edge id="S_303L.1" from="68" to="486" name="303L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="341.24,-326.10 341.50,-376.39 364.28,-415.15" />
    <edge id="-S_303L.1" from="486" to="68" name="303L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 341.50,-376.39 341.24,-326.10" />
    <edge id="S_303R.1" from="69" to="486" name="303R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="383.17,-293.90 383.44,-344.19 364.28,-415.15" />
    <edge id="-S_303R.1" from="486" to="69" name="303R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 383.44,-344.19 383.17,-293.90" />
    <edge id="S_303.1" from="70" to="486" name="303" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="363.80,-292.30 364.06,-342.59 364.28,-415.15" />
    <edge id="-S_303.1" from="486" to="70" name="303" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 364.06,-342.59 363.80,-292.30" />
    <edge id="S_305L.1" from="71" to="487" name="305L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="252.18,-323.24 252.44,-373.54 223.47,-416.00" />
    <edge id="-S_305L.1" from="487" to="71" name="305L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 252.44,-373.54 252.18,-323.24" />
    <edge id="S_305R.1" from="72" to="486" name="305R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="294.16,-292.05 294.42,-342.35 364.28,-415.15" />
    <edge id="-S_305R.1" from="486" to="72" name="305R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 294.42,-342.35 294.16,-292.05" />
    <edge id="S_305.1" from="73" to="487" name="305" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="274.93,-292.78 275.19,-343.08 223.47,-416.00" />
    <edge id="-S_305.1" from="487" to="73" name="305" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 275.19,-343.08 274.93,-292.78" />
    <edge id="S_307.1" from="74" to="487" name="307" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="186.03,-292.79 186.29,-343.08 223.47,-416.00" />
    <edge id="-S_307.1" from="487" to="74" name="307" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 186.29,-343.08 186.03,-292.79" />
    <edge id="S_309.1" from="75" to="401" name="309" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="123.21,-240.74 96.99,-268.46 78.50,-329.88" />
    <edge id="-S_309.1" from="401" to="75" name="309" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="78.50,-329.88 96.99,-268.46 123.21,-240.74" />
    <edge id="S_311.1" from="76" to="402" name="311" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="97.36,-203.56 71.14,-231.25 23.85,-249.98" />
    <edge id="-S_311.1" from="402" to="76" name="311" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="23.85,-249.98 71.14,-231.25 97.36,-203.56" />
    <edge id="S_313.1" from="77" to="402" name="313" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-55.06,-325.68 -29.24,-297.03 23.85,-249.98" />
    <edge id="-S_313.1" from="402" to="77" name="313" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="23.85,-249.98 -29.24,-297.03 -55.06,-325.68" />
    <edge id="S_316.1" from="78" to="489" name="316" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-156.05,-291.20 -182.28,-318.88 -170.24,-418.01" />
    <edge id="-S_316.1" from="489" to="78" name="316" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-170.24,-418.01 -182.28,-318.88 -156.05,-291.20" />
    <edge id="S_317.1" from="79" to="448" name="317" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-198.86,-228.54 -224.86,-256.77 -225.29,-389.10" />
    <edge id="-S_317.1" from="448" to="79" name="317" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-225.29,-389.10 -224.86,-256.77 -198.86,-228.54" />
    <edge id="S_318.1" from="80" to="445" name="318" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-160.42,-172.57 -134.37,-144.47 -104.31,-49.32" />
    <edge id="-S_318.1" from="445" to="80" name="318" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-104.31,-49.32 -134.37,-144.47 -160.42,-172.57" />
    <edge id="S_319.1" from="81" to="452" name="319" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-242.40,-165.51 -268.46,-193.59 -279.68,-310.05" />
    <edge id="-S_319.1" from="452" to="81" name="319" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-279.68,-310.05 -268.46,-193.59 -242.40,-165.51" />
    <edge id="S_320.1" from="82" to="447" name="320" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-203.53,-108.96 -177.69,-80.35 -168.41,43.28" />
    <edge id="-S_320.1" from="447" to="82" name="320" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-168.41,43.28 -177.69,-80.35 -203.53,-108.96" />
    <edge id="S_321.1" from="83" to="451" name="321" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-284.91,-103.49 -311.14,-131.17 -334.92,-228.61" />
    <edge id="-S_321.1" from="451" to="83" name="321" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-334.92,-228.61 -311.14,-131.17 -284.91,-103.49" />
    <edge id="S_322.1" from="84" to="443" name="322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-246.83,-46.04 -221.00,-17.43 -218.59,116.37" />
    <edge id="-S_322.1" from="443" to="84" name="322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-218.59,116.37 -221.00,-17.43 -246.83,-46.04" />
    <edge id="S_323.1" from="85" to="444" name="323" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="31.06,-59.68 4.92,-87.59 -57.91,-117.38" />
    <edge id="-S_323.1" from="444" to="85" name="323" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-57.91,-117.38 4.92,-87.59 31.06,-59.68" />
    <edge id="S_325.1" from="86" to="444" name="325" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-8.47,-1.96 -34.60,-29.86 -57.91,-117.38" />
    <edge id="-S_325.1" from="444" to="86" name="325" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-57.91,-117.38 -34.60,-29.86 -8.47,-1.96" />
    <edge id="S_326.1" from="87" to="439" name="326" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-40.47,173.59 -14.40,201.65 -8.61,316.19" />
    <edge id="-S_326.1" from="439" to="87" name="326" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-8.61,316.19 -14.40,201.65 -40.47,173.59" />
    <edge id="S_327.1" from="88" to="445" name="327" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-48.16,56.08 -74.30,28.18 -104.31,-49.32" />
    <edge id="-S_327.1" from="445" to="88" name="327" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-104.31,-49.32 -74.30,28.18 -48.16,56.08" />
    <edge id="S_328.1" from="89" to="440" name="328" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-80.53,231.48 -54.55,259.75 -33.17,352.49" />
    <edge id="-S_328.1" from="440" to="89" name="328" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-33.17,352.49 -54.55,259.75 -80.53,231.48" />
    <edge id="S_329.1" from="90" to="446" name="329" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-87.26,113.54 -113.39,85.63 -139.93,2.57" />
    <edge id="-S_329.1" from="446" to="90" name="329" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-139.93,2.57 -113.39,85.63 -87.26,113.54" />
    <edge id="S_330.1" from="91" to="436" name="330" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-119.89,289.25 -93.91,317.52 -66.96,402.43" />
    <edge id="-S_330.1" from="436" to="91" name="330" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-66.96,402.43 -93.91,317.52 -119.89,289.25" />
    <edge id="S_331.1" from="92" to="447" name="331" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-126.35,171.58 -152.49,143.67 -168.41,43.28" />
    <edge id="-S_331.1" from="447" to="92" name="331" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-168.41,43.28 -152.49,143.67 -126.35,171.58" />
    <edge id="S_332.1" from="93" to="436" name="332" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-148.71,327.66 -135.91,373.59 -66.96,402.43" />
    <edge id="-S_332.1" from="436" to="93" name="332" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-66.96,402.43 -135.91,373.59 -148.71,327.66" />
    <edge id="S_334.1" from="94" to="527" name="334" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-209.05,322.14 -208.87,372.44 -202.02,437.07" />
    <edge id="-S_334.1" from="527" to="94" name="334" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-202.02,437.07 -208.87,372.44 -209.05,322.14" />
    <edge id="S_335.1" from="95" to="443" name="335" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-206.99,235.99 -220.24,190.38 -218.59,116.37" />
    <edge id="-S_335.1" from="443" to="95" name="335" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-218.59,116.37 -220.24,190.38 -206.99,235.99" />
    <edge id="S_336.1" from="96" to="526" name="336" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-286.70,322.47 -286.87,372.76 -295.17,436.66" />
    <edge id="-S_336.1" from="526" to="96" name="336" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-295.17,436.66 -286.87,372.76 -286.70,322.47" />
    <edge id="S_340.1" from="97" to="525" name="340" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-348.76,334.62 -373.84,364.89 -415.87,436.09" />
    <edge id="-S_340.1" from="525" to="97" name="340" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-415.87,436.09 -373.84,364.89 -348.76,334.62" />
    <edge id="S_340R.1" from="98" to="453" name="340R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-314.11,282.63 -345.51,281.97 -437.55,287.00" />
    <edge id="-S_340R.1" from="453" to="98" name="340R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-437.55,287.00 -345.51,281.97 -314.11,282.63" />
    <edge id="S_351.1" from="99" to="437" name="351" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="141.25,286.49 115.42,257.86 54.65,223.07" />
    <edge id="-S_351.1" from="437" to="99" name="351" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="54.65,223.07 115.42,257.86 141.25,286.49" />
    <edge id="S_353.1" from="100" to="437" name="353" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="98.74,342.57 72.92,313.94 54.65,223.07" />
    <edge id="-S_353.1" from="437" to="100" name="353" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="54.65,223.07 72.92,313.94 98.74,342.57" />
    <edge id="S_355.1" from="101" to="438" name="355" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="54.58,382.35 26.76,359.01 12.60,284.88" />
    <edge id="-S_355.1" from="438" to="101" name="355" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="12.60,284.88 26.76,359.01 54.58,382.35" />
    <edge id="S_357R.1" from="102" to="524" name="357R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="141.40,351.34 135.21,400.65 176.36,439.84" />
    <edge id="-S_357R.1" from="524" to="102" name="357R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="176.36,439.84 135.21,400.65 141.40,351.34" />
    <edge id="S_357.1" from="103" to="524" name="357" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="158.84,328.09 158.69,378.38 176.36,439.84" />
    <edge id="-S_357.1" from="524" to="103" name="357" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="176.36,439.84 158.69,378.38 158.84,328.09" />
    <edge id="S_357L.1" from="104" to="524" name="357L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="184.76,348.06 184.44,398.35 176.36,439.84" />
    <edge id="-S_357L.1" from="524" to="104" name="357L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="176.36,439.84 184.44,398.35 184.76,348.06" />
    <edge id="S_342.1" from="105" to="454" name="342" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-308.51,216.84 -339.38,207.54 -437.56,201.98" />
    <edge id="-S_342.1" from="454" to="105" name="342" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-437.56,201.98 -339.38,207.54 -308.51,216.84" />
    <edge id="S_363.1" from="106" to="450" name="363" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-326.82,-39.19 -353.54,-65.62 -387.96,-152.18" />
    <edge id="-S_363.1" from="450" to="106" name="363" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-152.18 -353.54,-65.62 -326.82,-39.19" />
    <edge id="S_364.1" from="107" to="441" name="364" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-290.17,16.83 -263.96,44.58 -245.41,129.46" />
    <edge id="-S_364.1" from="441" to="107" name="364" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-245.41,129.46 -263.96,44.58 -290.17,16.83" />
    <edge id="S_365.1" from="108" to="450" name="365" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-326.88,3.89 -358.08,9.65 -387.96,-152.18" />
    <edge id="-S_365.1" from="450" to="108" name="365" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-152.18 -358.08,9.65 -326.88,3.89" />
    <edge id="S_401.1" from="109" to="350" name="401" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="849.39,-1437.06 865.24,-1480.49 906.12,-1525.67" />
    <edge id="-S_401.1" from="350" to="109" name="401" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="906.12,-1525.67 865.24,-1480.49 849.39,-1437.06" />
    <edge id="S_402.1" from="110" to="352" name="402" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="788.58,-1470.86 804.43,-1514.29 839.94,-1562.82" />
    <edge id="-S_402.1" from="352" to="110" name="402" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="839.94,-1562.82 804.43,-1514.29 788.58,-1470.86" />
    <edge id="S_403.1" from="111" to="351" name="403" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="726.27,-1506.36 742.13,-1549.79 765.35,-1605.49" />
    <edge id="-S_403.1" from="351" to="111" name="403" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="765.35,-1605.49 742.13,-1549.79 726.27,-1506.36" />
    <edge id="S_405.1" from="112" to="370" name="405" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="697.60,-1430.93 674.32,-1397.13 651.18,-1296.59" />
    <edge id="-S_405.1" from="370" to="112" name="405" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="651.18,-1296.59 674.32,-1397.13 697.60,-1430.93" />
    <edge id="S_406.1" from="113" to="369" name="406" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="756.81,-1364.55 733.54,-1330.76 721.28,-1218.31" />
    <edge id="-S_406.1" from="369" to="113" name="406" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="721.28,-1218.31 733.54,-1330.76 756.81,-1364.55" />
    <edge id="S_407.1" from="114" to="367" name="407" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="812.94,-1301.57 789.67,-1267.77 772.47,-1160.29" />
    <edge id="-S_407.1" from="367" to="114" name="407" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="772.47,-1160.29 789.67,-1267.77 812.94,-1301.57" />
    <edge id="S_408.1" from="115" to="366" name="408" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="864.73,-1243.63 841.46,-1209.83 826.47,-1101.20" />
    <edge id="-S_408.1" from="366" to="115" name="408" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="826.47,-1101.20 841.46,-1209.83 864.73,-1243.63" />
    <edge id="S_409.1" from="116" to="365" name="409" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="916.82,-1185.53 893.55,-1151.73 891.79,-1027.26" />
    <edge id="-S_409.1" from="365" to="116" name="409" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="891.79,-1027.26 893.55,-1151.73 916.82,-1185.53" />
    <edge id="S_410.1" from="117" to="364" name="410" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="968.64,-1127.32 945.37,-1093.52 931.74,-981.20" />
    <edge id="-S_410.1" from="364" to="117" name="410" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="931.74,-981.20 945.37,-1093.52 968.64,-1127.32" />
    <edge id="S_411.1" from="118" to="363" name="411" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1020.70,-1068.90 997.42,-1035.10 998.32,-906.59" />
    <edge id="-S_411.1" from="363" to="118" name="411" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="998.32,-906.59 997.42,-1035.10 1020.70,-1068.90" />
    <edge id="S_412.1" from="119" to="363" name="412" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1071.02,-1012.01 1047.75,-978.22 998.32,-906.59" />
    <edge id="-S_412.1" from="363" to="119" name="412" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="998.32,-906.59 1047.75,-978.22 1071.02,-1012.01" />
    <edge id="S_414.1" from="120" to="349" name="414" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1179.74,-957.88 1209.22,-975.29 1279.20,-992.21" />
    <edge id="-S_414.1" from="349" to="120" name="414" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1279.20,-992.21 1209.22,-975.29 1179.74,-957.88" />
    <edge id="S_415.1" from="121" to="348" name="415" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1164.29,-1011.04 1193.09,-1031.15 1243.05,-1075.73" />
    <edge id="-S_415.1" from="348" to="121" name="415" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1193.09,-1031.15 1164.29,-1011.04" />
    <edge id="S_416.1" from="122" to="348" name="416" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1159.94,-1015.81 1188.74,-1035.93 1243.05,-1075.73" />
    <edge id="-S_416.1" from="348" to="122" name="416" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1188.74,-1035.93 1159.94,-1015.81" />
    <edge id="S_417.1" from="123" to="348" name="417" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1161.09,-1053.46 1189.91,-1073.51 1243.05,-1075.73" />
    <edge id="-S_417.1" from="348" to="123" name="417" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1189.91,-1073.51 1161.09,-1053.46" />
    <edge id="S_419.1" from="124" to="347" name="419" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1143.30,-1089.93 1171.27,-1112.85 1209.58,-1152.56" />
    <edge id="-S_419.1" from="347" to="124" name="419" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1209.58,-1152.56 1171.27,-1112.85 1143.30,-1089.93" />
    <edge id="S_420.1" from="125" to="347" name="420" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1114.10,-1123.36 1142.89,-1143.52 1209.58,-1152.56" />
    <edge id="-S_420.1" from="347" to="125" name="420" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1209.58,-1152.56 1142.89,-1143.52 1114.10,-1123.36" />
    <edge id="S_421.1" from="126" to="346" name="421" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1091.51,-1177.32 1120.30,-1197.48 1184.71,-1211.47" />
    <edge id="-S_421.1" from="346" to="126" name="421" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1184.71,-1211.47 1120.30,-1197.48 1091.51,-1177.32" />
    <edge id="S_422.1" from="127" to="346" name="422" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1285.76,-1253.09 1256.95,-1233.01 1184.71,-1211.47" />
    <edge id="-S_422.1" from="346" to="127" name="422" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1184.71,-1211.47 1256.95,-1233.01 1285.76,-1253.09" />
    <edge id="S_423.1" from="128" to="347" name="423" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1316.34,-1187.67 1287.52,-1167.59 1209.58,-1152.56" />
    <edge id="-S_423.1" from="347" to="128" name="423" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1209.58,-1152.56 1287.52,-1167.59 1316.34,-1187.67" />
    <edge id="S_424.1" from="129" to="348" name="424" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1343.49,-1120.28 1314.68,-1100.21 1243.05,-1075.73" />
    <edge id="-S_424.1" from="348" to="129" name="424" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1314.68,-1100.21 1343.49,-1120.28" />
    <edge id="S_425.1" from="130" to="349" name="425" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1372.97,-1052.37 1344.16,-1032.29 1279.20,-992.21" />
    <edge id="-S_425.1" from="349" to="130" name="425" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1279.20,-992.21 1344.16,-1032.29 1372.97,-1052.37" />
    <edge id="S_440.1" from="131" to="370" name="440" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="624.51,-1150.34 647.92,-1183.90 651.18,-1296.59" />
    <edge id="-S_440.1" from="370" to="131" name="440" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="651.18,-1296.59 647.92,-1183.90 624.51,-1150.34" />
    <edge id="S_441.1" from="132" to="369" name="441" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="674.35,-1093.36 697.76,-1126.91 721.28,-1218.31" />
    <edge id="-S_441.1" from="369" to="132" name="441" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="721.28,-1218.31 697.76,-1126.91 674.35,-1093.36" />
    <edge id="S_449.1" from="133" to="359" name="449" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="426.07,-1433.17 457.49,-1434.06 533.47,-1428.00" />
    <edge id="-S_449.1" from="359" to="133" name="449" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="533.47,-1428.00 457.49,-1434.06 426.07,-1433.17" />
    <edge id="S_450.1" from="134" to="359" name="450" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="421.09,-1422.15 452.50,-1423.04 533.47,-1428.00" />
    <edge id="-S_450.1" from="359" to="134" name="450" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="533.47,-1428.00 452.50,-1423.04 421.09,-1422.15" />
    <edge id="S_451.1" from="135" to="360" name="451" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="427.14,-1356.89 458.56,-1357.78 535.32,-1345.61" />
    <edge id="-S_451.1" from="360" to="135" name="451" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="535.32,-1345.61 458.56,-1357.78 427.14,-1356.89" />
    <edge id="S_452.1" from="136" to="360" name="452" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="422.90,-1347.03 454.32,-1347.91 535.32,-1345.61" />
    <edge id="-S_452.1" from="360" to="136" name="452" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="535.32,-1345.61 454.32,-1347.91 422.90,-1347.03" />
    <edge id="S_453.1" from="137" to="361" name="453" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="424.69,-1272.17 456.10,-1273.06 536.69,-1269.87" />
    <edge id="-S_453.1" from="361" to="137" name="453" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="536.69,-1269.87 456.10,-1273.06 424.69,-1272.17" />
    <edge id="S_454.1" from="138" to="343" name="454" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="414.14,-1197.32 440.09,-1168.96 442.54,-1028.48" />
    <edge id="-S_454.1" from="343" to="138" name="454" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="442.54,-1028.48 440.09,-1168.96 414.14,-1197.32" />
    <edge id="S_455.1" from="139" to="344" name="455" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="371.52,-1134.88 397.47,-1106.52 423.07,-1000.00" />
    <edge id="-S_455.1" from="344" to="139" name="455" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="423.07,-1000.00 397.47,-1106.52 371.52,-1134.88" />
    <edge id="S_456.1" from="140" to="345" name="456" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="328.99,-1072.60 354.93,-1044.21 382.38,-941.63" />
    <edge id="-S_456.1" from="345" to="140" name="456" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="382.38,-941.63 354.93,-1044.21 328.99,-1072.60" />
    <edge id="S_457R.1" from="141" to="382" name="457R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="284.48,-960.47 309.69,-930.46 324.45,-885.66" />
    <edge id="-S_457R.1" from="382" to="141" name="457R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="324.45,-885.66 309.69,-930.46 284.48,-960.47" />
    <edge id="S_457_Royal_Suite.1" from="142" to="382" name="457_Royal_Suite" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="280.80,-967.08 310.52,-983.41 324.45,-885.66" />
    <edge id="-S_457_Royal_Suite.1" from="382" to="142" name="457_Royal_Suite" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="324.45,-885.66 310.52,-983.41 280.80,-967.08" />
    <edge id="S_457L.1" from="143" to="394" name="457L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="312.64,-1004.30 338.49,-975.72 346.08,-887.82" />
    <edge id="-S_457L.1" from="394" to="143" name="457L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="346.08,-887.82 338.49,-975.72 312.64,-1004.30" />
    <edge id="S_458.1" from="144" to="382" name="458" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="291.43,-936.61 309.01,-978.30 324.45,-885.66" />
    <edge id="-S_458.1" from="382" to="144" name="458" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="324.45,-885.66 309.01,-978.30 291.43,-936.61" />
    <edge id="S_461.1" from="145" to="358" name="461" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="618.20,-1515.77 592.01,-1487.97 532.36,-1483.66" />
    <edge id="-S_461.1" from="358" to="145" name="461" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="532.36,-1483.66 592.01,-1487.97 618.20,-1515.77" />
    <edge id="S_501.1" from="146" to="312" name="501" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1984.05,314.57 -1984.18,364.87 -1968.25,423.35" />
    <edge id="-S_501.1" from="312" to="146" name="501" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1968.25,423.35 -1984.18,364.87 -1984.05,314.57" />
    <edge id="S_502.1" from="147" to="313" name="502" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1940.98,302.51 -1941.12,352.81 -1939.11,408.13" />
    <edge id="-S_502.1" from="313" to="147" name="502" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1939.11,408.13 -1941.12,352.81 -1940.98,302.51" />
    <edge id="S_503.1" from="148" to="314" name="503" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1897.98,296.76 -1898.12,347.06 -1910.09,404.02" />
    <edge id="-S_503.1" from="314" to="148" name="503" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1910.09,404.02 -1898.12,347.06 -1897.98,296.76" />
    <edge id="S_505.1" from="149" to="572" name="505" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1848.18,297.49 -1848.32,347.78 -1845.30,402.99" />
    <edge id="-S_505.1" from="572" to="149" name="505" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1845.30,402.99 -1848.32,347.78 -1848.18,297.49" />
    <edge id="S_506.1" from="150" to="570" name="506" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1740.83,307.43 -1709.42,307.58 -1652.44,314.47" />
    <edge id="-S_506.1" from="570" to="150" name="506" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1652.44,314.47 -1709.42,307.58 -1740.83,307.43" />
    <edge id="S_507.1" from="151" to="569" name="507" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1739.59,264.40 -1708.18,264.55 -1652.46,249.67" />
    <edge id="-S_507.1" from="569" to="151" name="507" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1652.46,249.67 -1708.18,264.55 -1739.59,264.40" />
    <edge id="S_508.1" from="152" to="568" name="508" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1748.72,214.43 -1717.30,214.58 -1651.84,215.56" />
    <edge id="-S_508.1" from="568" to="152" name="508" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1651.84,215.56 -1717.30,214.58 -1748.72,214.43" />
    <edge id="S_509.1" from="153" to="567" name="509" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1739.95,165.19 -1708.54,165.35 -1651.04,163.50" />
    <edge id="-S_509.1" from="567" to="153" name="509" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1651.04,163.50 -1708.54,165.35 -1739.95,165.19" />
    <edge id="S_511.1" from="154" to="566" name="511" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1739.40,122.22 -1707.99,122.37 -1651.16,97.35" />
    <edge id="-S_511.1" from="566" to="154" name="511" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1651.16,97.35 -1707.99,122.37 -1739.40,122.22" />
    <edge id="S_512.1" from="155" to="565" name="512" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1738.49,72.24 -1707.08,72.40 -1650.71,72.27" />
    <edge id="-S_512.1" from="565" to="155" name="512" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1650.71,72.27 -1707.08,72.40 -1738.49,72.24" />
    <edge id="S_513.1" from="156" to="564" name="513" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1759.29,12.30 -1727.88,12.46 -1649.85,4.49" />
    <edge id="-S_513.1" from="564" to="156" name="513" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1649.85,4.49 -1727.88,12.46 -1759.29,12.30" />
    <edge id="S_514.1" from="157" to="564" name="514" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1758.99,4.45 -1727.58,4.60 -1649.85,4.49" />
    <edge id="-S_514.1" from="564" to="157" name="514" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1649.85,4.49 -1727.58,4.60 -1758.99,4.45" />
    <edge id="S_515.1" from="158" to="563" name="515" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1739.59,-39.59 -1708.18,-39.44 -1649.83,-80.67" />
    <edge id="-S_515.1" from="563" to="158" name="515" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1708.18,-39.44 -1739.59,-39.59" />
    <edge id="S_516.1" from="159" to="563" name="516" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1760.48,-69.61 -1729.06,-69.46 -1649.83,-80.67" />
    <edge id="-S_516.1" from="563" to="159" name="516" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1729.06,-69.46 -1760.48,-69.61" />
    <edge id="S_517.1" from="160" to="563" name="517" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1736.13,-82.73 -1704.72,-82.57 -1649.83,-80.67" />
    <edge id="-S_517.1" from="563" to="160" name="517" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1704.72,-82.57 -1736.13,-82.73" />
    <edge id="S_518.1" from="161" to="562" name="518" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1760.70,-143.99 -1729.29,-143.84 -1650.57,-139.81" />
    <edge id="-S_518.1" from="562" to="161" name="518" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1650.57,-139.81 -1729.29,-143.84 -1760.70,-143.99" />
    <edge id="S_519.1" from="162" to="337" name="519" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1720.43,-205.60 -1720.33,-255.90 -1765.74,-273.33" />
    <edge id="-S_519.1" from="337" to="162" name="519" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1720.33,-255.90 -1720.43,-205.60" />
    <edge id="S_520.1" from="163" to="337" name="520" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1772.02,-206.27 -1771.92,-256.57 -1765.74,-273.33" />
    <edge id="-S_520.1" from="337" to="163" name="520" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1771.92,-256.57 -1772.02,-206.27" />
    <edge id="S_521.1" from="164" to="336" name="521" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1819.01,-206.31 -1818.90,-256.61 -1843.57,-273.69" />
    <edge id="-S_521.1" from="336" to="164" name="521" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1843.57,-273.69 -1818.90,-256.61 -1819.01,-206.31" />
    <edge id="S_522.1" from="165" to="336" name="522" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1869.11,-206.87 -1869.00,-257.17 -1843.57,-273.69" />
    <edge id="-S_522.1" from="336" to="165" name="522" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1843.57,-273.69 -1869.00,-257.17 -1869.11,-206.87" />
    <edge id="S_523.1" from="166" to="335" name="523" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1919.04,-206.64 -1918.94,-256.94 -1934.07,-274.79" />
    <edge id="-S_523.1" from="335" to="166" name="523" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1934.07,-274.79 -1918.94,-256.94 -1919.04,-206.64" />
    <edge id="S_524.1" from="167" to="335" name="524" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1933.84,-341.71 -1933.82,-291.41 -1934.07,-274.79" />
    <edge id="-S_524.1" from="335" to="167" name="524" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1934.07,-274.79 -1933.82,-291.41 -1933.84,-341.71" />
    <edge id="S_525.1" from="168" to="335" name="525" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1890.73,-341.72 -1890.71,-291.43 -1934.07,-274.79" />
    <edge id="-S_525.1" from="335" to="168" name="525" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1934.07,-274.79 -1890.71,-291.43 -1890.73,-341.72" />
    <edge id="S_526.1" from="169" to="337" name="526" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1795.59,-340.91 -1795.58,-290.61 -1765.74,-273.33" />
    <edge id="-S_526.1" from="337" to="169" name="526" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1795.58,-290.61 -1795.59,-340.91" />
    <edge id="S_527.1" from="170" to="337" name="527" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1752.98,-336.52 -1752.96,-286.22 -1765.74,-273.33" />
    <edge id="-S_527.1" from="337" to="170" name="527" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1752.96,-286.22 -1752.98,-336.52" />
    <edge id="S_531.1" from="171" to="477" name="531" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1460.91,287.65 -1492.32,287.66 -1570.75,260.33" />
    <edge id="-S_531.1" from="477" to="171" name="531" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1570.75,260.33 -1492.32,287.66 -1460.91,287.65" />
    <edge id="S_532.1" from="172" to="477" name="532" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1460.40,213.54 -1491.82,213.55 -1570.75,260.33" />
    <edge id="-S_532.1" from="477" to="172" name="532" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1570.75,260.33 -1491.82,213.55 -1460.40,213.54" />
    <edge id="S_533.1" from="173" to="476" name="533" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1460.13,139.69 -1491.54,139.70 -1570.73,162.96" />
    <edge id="-S_533.1" from="476" to="173" name="533" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1570.73,162.96 -1491.54,139.70 -1460.13,139.69" />
    <edge id="S_534.1" from="174" to="474" name="534" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1459.52,65.89 -1490.93,65.90 -1570.25,64.02" />
    <edge id="-S_534.1" from="474" to="174" name="534" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1570.25,64.02 -1490.93,65.90 -1459.52,65.89" />
    <edge id="S_535.1" from="175" to="473" name="535" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1459.11,-8.33 -1490.52,-8.32 -1570.16,-13.57" />
    <edge id="-S_535.1" from="473" to="175" name="535" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1570.16,-13.57 -1490.52,-8.32 -1459.11,-8.33" />
    <edge id="S_536.1" from="176" to="472" name="536" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1458.87,-82.60 -1490.28,-82.59 -1569.77,-80.18" />
    <edge id="-S_536.1" from="472" to="176" name="536" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1569.77,-80.18 -1490.28,-82.59 -1458.87,-82.60" />
    <edge id="S_537.1" from="177" to="471" name="537" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1458.52,-156.87 -1489.94,-156.86 -1568.87,-177.92" />
    <edge id="-S_537.1" from="471" to="177" name="537" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1568.87,-177.92 -1489.94,-156.86 -1458.52,-156.87" />
    <edge id="S_538.1" from="178" to="470" name="538" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1457.91,-230.14 -1489.33,-230.13 -1568.58,-272.16" />
    <edge id="-S_538.1" from="470" to="178" name="538" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1568.58,-272.16 -1489.33,-230.13 -1457.91,-230.14" />
    <edge id="S_539.1" from="179" to="498" name="539" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1457.74,-304.04 -1489.15,-304.03 -1471.06,-422.95" />
    <edge id="-S_539.1" from="498" to="179" name="539" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1471.06,-422.95 -1489.15,-304.03 -1457.74,-304.04" />
    <edge id="S_541.1" from="180" to="544" name="541" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1357.50,-306.72 -1326.09,-306.57 -1230.65,-308.95" />
    <edge id="-S_541.1" from="544" to="180" name="541" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1230.65,-308.95 -1326.09,-306.57 -1357.50,-306.72" />
    <edge id="S_542.1" from="181" to="543" name="542" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1358.08,-233.03 -1326.67,-232.88 -1230.63,-222.10" />
    <edge id="-S_542.1" from="543" to="181" name="542" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1230.63,-222.10 -1326.67,-232.88 -1358.08,-233.03" />
    <edge id="S_543.1" from="182" to="542" name="543" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1358.23,-158.92 -1326.81,-158.77 -1231.44,-158.27" />
    <edge id="-S_543.1" from="542" to="182" name="543" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1231.44,-158.27 -1326.81,-158.77 -1358.23,-158.92" />
    <edge id="S_544L.1" from="183" to="540" name="544L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1332.58,-98.12 -1301.16,-97.97 -1232.05,-80.09" />
    <edge id="-S_544L.1" from="540" to="183" name="544L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.05,-80.09 -1301.16,-97.97 -1332.58,-98.12" />
    <edge id="S_544.1" from="184" to="540" name="544" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1359.00,-77.37 -1327.59,-77.22 -1232.05,-80.09" />
    <edge id="-S_544.1" from="540" to="184" name="544" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.05,-80.09 -1327.59,-77.22 -1359.00,-77.37" />
    <edge id="S_544R.1" from="185" to="539" name="544R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1356.61,-57.06 -1325.20,-56.92 -1231.93,-41.73" />
    <edge id="-S_544R.1" from="539" to="185" name="544R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1231.93,-41.73 -1325.20,-56.92 -1356.61,-57.06" />
    <edge id="S_545L.1" from="186" to="539" name="545L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1331.70,-8.83 -1300.29,-8.68 -1231.93,-41.73" />
    <edge id="-S_545L.1" from="539" to="186" name="545L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1231.93,-41.73 -1300.29,-8.68 -1331.70,-8.83" />
    <edge id="S_545R.1" from="187" to="538" name="545R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1358.25,32.41 -1326.84,32.56 -1232.58,42.45" />
    <edge id="-S_545R.1" from="538" to="187" name="545R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.58,42.45 -1326.84,32.56 -1358.25,32.41" />
    <edge id="S_545.1" from="188" to="538" name="545" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1359.31,11.38 -1327.89,11.53 -1232.58,42.45" />
    <edge id="-S_545.1" from="538" to="188" name="545" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.58,42.45 -1327.89,11.53 -1359.31,11.38" />
    <edge id="S_546L.1" from="189" to="538" name="546L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1334.43,80.05 -1303.02,80.20 -1232.58,42.45" />
    <edge id="-S_546L.1" from="538" to="189" name="546L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.58,42.45 -1303.02,80.20 -1334.43,80.05" />
    <edge id="S_546.1" from="190" to="537" name="546" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1359.81,100.56 -1328.40,100.71 -1232.56,121.28" />
    <edge id="-S_546.1" from="537" to="190" name="546" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.56,121.28 -1328.40,100.71 -1359.81,100.56" />
    <edge id="S_546R.1" from="191" to="537" name="546R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1360.52,122.08 -1329.11,122.23 -1232.56,121.28" />
    <edge id="-S_546R.1" from="537" to="191" name="546R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.56,121.28 -1329.11,122.23 -1360.52,122.08" />
    <edge id="S_547L.1" from="192" to="536" name="547L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1331.49,185.87 -1300.08,186.02 -1232.54,212.14" />
    <edge id="-S_547L.1" from="536" to="192" name="547L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1300.08,186.02 -1331.49,185.87" />
    <edge id="S_547.1" from="193" to="536" name="547" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1360.41,206.46 -1329.00,206.61 -1232.54,212.14" />
    <edge id="-S_547.1" from="536" to="193" name="547" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1329.00,206.61 -1360.41,206.46" />
    <edge id="S_547R.1" from="194" to="536" name="547R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1349.03,229.39 -1317.62,229.54 -1232.54,212.14" />
    <edge id="-S_547R.1" from="536" to="194" name="547R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1317.62,229.54 -1349.03,229.39" />
    <edge id="S_548L.1" from="195" to="535" name="548L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1329.46,285.32 -1298.05,285.47 -1232.52,292.30" />
    <edge id="-S_548L.1" from="535" to="195" name="548L" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1298.05,285.47 -1329.46,285.32" />
    <edge id="S_548.1" from="196" to="535" name="548" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1360.75,305.66 -1329.34,305.81 -1232.52,292.30" />
    <edge id="-S_548.1" from="535" to="196" name="548" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1329.34,305.81 -1360.75,305.66" />
    <edge id="S_548R.1" from="197" to="535" name="548R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1352.92,326.71 -1321.51,326.86 -1232.52,292.30" />
    <edge id="-S_548R.1" from="535" to="197" name="548R" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1321.51,326.86 -1352.92,326.71" />
    <edge id="S_551.1" from="198" to="544" name="551" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1104.18,-302.43 -1135.60,-302.33 -1230.65,-308.95" />
    <edge id="-S_551.1" from="544" to="198" name="551" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1230.65,-308.95 -1135.60,-302.33 -1104.18,-302.43" />
    <edge id="S_552.1" from="199" to="543" name="552" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1104.47,-228.53 -1135.88,-228.43 -1230.63,-222.10" />
    <edge id="-S_552.1" from="543" to="199" name="552" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1230.63,-222.10 -1135.88,-228.43 -1104.47,-228.53" />
    <edge id="S_553.1" from="200" to="542" name="553" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1104.98,-154.89 -1136.39,-154.79 -1231.44,-158.27" />
    <edge id="-S_553.1" from="542" to="200" name="553" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1231.44,-158.27 -1136.39,-154.79 -1104.98,-154.89" />
    <edge id="S_554.1" from="201" to="540" name="554" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1105.33,-80.67 -1136.74,-80.57 -1232.05,-80.09" />
    <edge id="-S_554.1" from="540" to="201" name="554" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.05,-80.09 -1136.74,-80.57 -1105.33,-80.67" />
    <edge id="S_555.1" from="202" to="539" name="555" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1103.39,0.66 -1134.80,0.76 -1231.93,-41.73" />
    <edge id="-S_555.1" from="539" to="202" name="555" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1231.93,-41.73 -1134.80,0.76 -1103.39,0.66" />
    <edge id="S_556.1" from="203" to="537" name="556" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1103.93,108.78 -1135.34,108.88 -1232.56,121.28" />
    <edge id="-S_556.1" from="537" to="203" name="556" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.56,121.28 -1135.34,108.88 -1103.93,108.78" />
    <edge id="S_557.1" from="204" to="536" name="557" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1104.50,214.67 -1135.91,214.77 -1232.54,212.14" />
    <edge id="-S_557.1" from="536" to="204" name="557" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1135.91,214.77 -1104.50,214.67" />
    <edge id="S_558.1" from="205" to="535" name="558" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1105.01,303.69 -1136.42,303.80 -1232.52,292.30" />
    <edge id="-S_558.1" from="535" to="205" name="558" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1136.42,303.80 -1105.01,303.69" />
    <edge id="S_561.1" from="206" to="546" name="561" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1000.72,305.26 -969.30,305.43 -873.09,309.53" />
    <edge id="-S_561.1" from="546" to="206" name="561" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-873.09,309.53 -969.30,305.43 -1000.72,305.26" />
    <edge id="S_562.1" from="207" to="548" name="562" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1000.40,216.29 -968.99,216.46 -873.11,218.58" />
    <edge id="-S_562.1" from="548" to="207" name="562" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-873.11,218.58 -968.99,216.46 -1000.40,216.29" />
    <edge id="S_563.1" from="208" to="550" name="563" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-999.79,111.78 -968.38,111.95 -872.23,130.56" />
    <edge id="-S_563.1" from="550" to="208" name="563" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-872.23,130.56 -968.38,111.95 -999.79,111.78" />
    <edge id="S_564.1" from="209" to="551" name="564" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-998.98,23.45 -967.57,23.62 -872.25,25.01" />
    <edge id="-S_564.1" from="551" to="209" name="564" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-872.25,25.01 -967.57,23.62 -998.98,23.45" />
    <edge id="S_565.1" from="210" to="552" name="565" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-999.00,-75.39 -967.59,-75.22 -871.74,-72.76" />
    <edge id="-S_565.1" from="552" to="210" name="565" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-871.74,-72.76 -967.59,-75.22 -999.00,-75.39" />
    <edge id="S_566.1" from="211" to="554" name="566" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-998.22,-157.14 -966.81,-156.97 -870.80,-152.81" />
    <edge id="-S_566.1" from="554" to="211" name="566" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-870.80,-152.81 -966.81,-156.97 -998.22,-157.14" />
    <edge id="S_567.1" from="212" to="555" name="567" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-997.90,-231.05 -966.49,-230.88 -870.95,-222.84" />
    <edge id="-S_567.1" from="555" to="212" name="567" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-870.95,-222.84 -966.49,-230.88 -997.90,-231.05" />
    <edge id="S_568.1" from="213" to="556" name="568" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-997.32,-305.37 -965.91,-305.20 -870.29,-304.35" />
    <edge id="-S_568.1" from="556" to="213" name="568" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-870.29,-304.35 -965.91,-305.20 -997.32,-305.37" />
    <edge id="S_572.1" from="214" to="549" name="572" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-754.27,168.82 -785.68,168.44 -872.64,172.15" />
    <edge id="-S_572.1" from="549" to="214" name="572" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-872.64,172.15 -785.68,168.44 -754.27,168.82" />
    <edge id="S_573.1" from="215" to="550" name="573" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-753.89,95.61 -785.30,95.23 -872.23,130.56" />
    <edge id="-S_573.1" from="550" to="215" name="573" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-872.23,130.56 -785.30,95.23 -753.89,95.61" />
    <edge id="S_575.1" from="216" to="552" name="575" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-744.50,-84.77 -775.91,-85.15 -871.74,-72.76" />
    <edge id="-S_575.1" from="552" to="216" name="575" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-871.74,-72.76 -775.91,-85.15 -744.50,-84.77" />
    <edge id="S_576.1" from="217" to="555" name="576" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-743.89,-204.40 -775.30,-204.78 -870.95,-222.84" />
    <edge id="-S_576.1" from="555" to="217" name="576" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-870.95,-222.84 -775.30,-204.78 -743.89,-204.40" />
    <edge id="S_581.1" from="218" to="495" name="581" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-764.18,-307.59 -764.19,-357.89 -767.35,-418.05" />
    <edge id="-S_581.1" from="495" to="218" name="581" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-767.35,-418.05 -764.19,-357.89 -764.18,-307.59" />
    <edge id="S_582.1" from="219" to="494" name="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-697.41,-295.02 -697.42,-345.32 -699.56,-418.49" />
    <edge id="-S_582.1" from="494" to="219" name="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-699.56,-418.49 -697.42,-345.32 -697.41,-295.02" />
    <edge id="S_583.1" from="220" to="493" name="583" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-621.14,-295.40 -621.14,-345.70 -619.25,-417.64" />
    <edge id="-S_583.1" from="493" to="220" name="583" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-619.25,-417.64 -621.14,-345.70 -621.14,-295.40" />
    <edge id="S_590.1" from="221" to="463" name="590" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-646.58,-227.12 -615.16,-227.12 -532.45,-227.30" />
    <edge id="-S_590.1" from="463" to="221" name="590" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-532.45,-227.30 -615.16,-227.12 -646.58,-227.12" />
    <edge id="S_591.1" from="222" to="461" name="591" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-647.53,-152.74 -616.12,-152.74 -532.87,-149.79" />
    <edge id="-S_591.1" from="461" to="222" name="591" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-532.87,-149.79 -616.12,-152.74 -647.53,-152.74" />
    <edge id="S_592.1" from="223" to="460" name="592" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-647.75,-77.14 -616.34,-77.14 -533.12,-76.13" />
    <edge id="-S_592.1" from="460" to="223" name="592" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-533.12,-76.13 -616.34,-77.14 -647.75,-77.14" />
    <edge id="S_594.1" from="224" to="459" name="594" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-658.43,98.30 -627.02,98.31 -534.19,128.27" />
    <edge id="-S_594.1" from="459" to="224" name="594" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-534.19,128.27 -627.02,98.31 -658.43,98.30" />
    <edge id="S_595.1" from="225" to="458" name="595" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-664.28,188.01 -632.87,188.02 -534.39,192.26" />
    <edge id="-S_595.1" from="458" to="225" name="595" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-534.39,192.26 -632.87,188.02 -664.28,188.01" />
    <edge id="S_596.1" from="226" to="557" name="596" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-671.05,276.00 -639.64,276.17 -621.54,411.62" />
    <edge id="-S_596.1" from="557" to="226" name="596" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-621.54,411.62 -639.64,276.17 -671.05,276.00" />
    <edge id="S_601.1" from="227" to="383" name="601" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="171.08,-1000.35 171.08,-950.05 166.41,-886.77" />
    <edge id="-S_601.1" from="383" to="227" name="601" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="166.41,-886.77 171.08,-950.05 171.08,-1000.35" />
    <edge id="S_602.1" from="228" to="384" name="602" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="96.52,-1000.40 96.51,-950.10 63.27,-887.19" />
    <edge id="-S_602.1" from="384" to="228" name="602" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="63.27,-887.19 96.51,-950.10 96.52,-1000.40" />
    <edge id="S_603.1" from="229" to="385" name="603" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="21.82,-1001.31 21.82,-951.01 15.28,-887.95" />
    <edge id="-S_603.1" from="385" to="229" name="603" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="15.28,-887.95 21.82,-951.01 21.82,-1001.31" />
    <edge id="S_604.1" from="230" to="386" name="604" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-52.85,-1000.99 -52.84,-950.69 -54.42,-888.02" />
    <edge id="-S_604.1" from="386" to="230" name="604" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-54.42,-888.02 -52.84,-950.69 -52.85,-1000.99" />
    <edge id="S_605.1" from="231" to="387" name="605" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-135.79,-1000.50 -135.79,-950.21 -135.70,-888.99" />
    <edge id="-S_605.1" from="387" to="231" name="605" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-135.70,-888.99 -135.79,-950.21 -135.79,-1000.50" />
    <edge id="S_606.1" from="232" to="388" name="606" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-196.93,-1001.87 -196.93,-951.57 -204.97,-889.68" />
    <edge id="-S_606.1" from="388" to="232" name="606" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-204.97,-889.68 -196.93,-951.57 -196.93,-1001.87" />
    <edge id="S_607.1" from="233" to="389" name="607" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-277.53,-1056.68 -277.53,-1006.39 -278.32,-888.99" />
    <edge id="-S_607.1" from="389" to="233" name="607" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-278.32,-888.99 -277.53,-1006.39 -277.53,-1056.68" />
    <edge id="S_608.1" from="234" to="390" name="608" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-350.77,-1056.84 -350.77,-1006.54 -360.92,-890.08" />
    <edge id="-S_608.1" from="390" to="234" name="608" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-360.92,-890.08 -350.77,-1006.54 -350.77,-1056.84" />
    <edge id="S_609.1" from="235" to="391" name="609" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-423.62,-1057.04 -423.61,-1006.75 -420.42,-889.50" />
    <edge id="-S_609.1" from="391" to="235" name="609" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-420.42,-889.50 -423.61,-1006.75 -423.62,-1057.04" />
    <edge id="S_611.1" from="236" to="330" name="611" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-722.88,-1080.78 -754.29,-1081.18 -809.13,-1087.46" />
    <edge id="-S_611.1" from="330" to="236" name="611" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-809.13,-1087.46 -754.29,-1081.18 -722.88,-1080.78" />
    <edge id="S_612.1" from="237" to="329" name="612" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-723.35,-1136.16 -754.77,-1136.56 -809.23,-1136.19" />
    <edge id="-S_612.1" from="329" to="237" name="612" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-809.23,-1136.19 -754.77,-1136.56 -723.35,-1136.16" />
    <edge id="S_613.1" from="238" to="328" name="613" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-723.85,-1207.20 -755.27,-1207.95 -808.46,-1217.19" />
    <edge id="-S_613.1" from="328" to="238" name="613" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-808.46,-1217.19 -755.27,-1207.95 -723.85,-1207.20" />
    <edge id="S_614.1" from="239" to="328" name="614" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-903.19,-1233.22 -877.36,-1204.57 -808.46,-1217.19" />
    <edge id="-S_614.1" from="328" to="239" name="614" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-808.46,-1217.19 -877.36,-1204.57 -903.19,-1233.22" />
    <edge id="S_615.1" from="240" to="329" name="615" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-908.01,-1140.80 -882.18,-1112.15 -809.23,-1136.19" />
    <edge id="-S_615.1" from="329" to="240" name="615" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-809.23,-1136.19 -882.18,-1112.15 -908.01,-1140.80" />
    <edge id="S_616.1" from="241" to="331" name="616" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-906.20,-1040.75 -880.37,-1012.10 -809.16,-1030.27" />
    <edge id="-S_616.1" from="331" to="241" name="616" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-809.16,-1030.27 -880.37,-1012.10 -906.20,-1040.75" />
    <edge id="S_Maintenance_Area.1" from="242" to="284" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2421.86,-12.12 2390.51,-15.17 2318.02,-43.11" />
    <edge id="-S_Maintenance_Area.1" from="284" to="242" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2318.02,-43.11 2390.51,-15.17 2421.86,-12.12" />
    <edge id="S_Maintenance_Area.2" from="243" to="285" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2449.76,-63.86 2420.50,-82.13 2357.93,-146.28" />
    <edge id="-S_Maintenance_Area.2" from="285" to="243" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2357.93,-146.28 2420.50,-82.13 2449.76,-63.86" />
    <edge id="S_Maintenance_Area.3" from="244" to="285" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2479.67,-129.43 2450.41,-147.70 2357.93,-146.28" />
    <edge id="-S_Maintenance_Area.3" from="285" to="244" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2357.93,-146.28 2450.41,-147.70 2479.67,-129.43" />
    <edge id="S_Maintenance_Area.4" from="245" to="286" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2507.29,-195.86 2477.92,-213.67 2391.99,-209.34" />
    <edge id="-S_Maintenance_Area.4" from="286" to="245" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2391.99,-209.34 2477.92,-213.67 2507.29,-195.86" />
    <edge id="S_Maintenance_Area.5" from="246" to="288" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2921.75,-21.09 2949.91,-43.40 2956.20,-37.63" />
    <edge id="-S_Maintenance_Area.5" from="288" to="246" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2956.20,-37.63 2949.91,-43.40 2921.75,-21.09" />
    <edge id="S_Maintenance_Area.6" from="247" to="297" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2896.12,390.71 2923.57,415.11 2897.30,334.38" />
    <edge id="-S_Maintenance_Area.6" from="297" to="247" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2897.30,334.38 2923.57,415.11 2896.12,390.71" />
    <edge id="S_Maintenance_Area.7" from="248" to="298" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2852.24,470.39 2842.36,422.65 2844.73,362.12" />
    <edge id="-S_Maintenance_Area.7" from="298" to="248" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2844.73,362.12 2842.36,422.65 2852.24,470.39" />
    <edge id="S_Maintenance_Area.8" from="249" to="300" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2783.04,484.84 2774.18,436.60 2756.85,385.85" />
    <edge id="-S_Maintenance_Area.8" from="300" to="249" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2756.85,385.85 2774.18,436.60 2783.04,484.84" />
    <edge id="S_Maintenance_Area.9" from="250" to="301" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2637.43,446.98 2656.50,407.01 2666.13,362.04" />
    <edge id="-S_Maintenance_Area.9" from="301" to="250" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2666.13,362.04 2656.50,407.01 2637.43,446.98" />
    <edge id="S_Maintenance_Area.10" from="251" to="303" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2499.50,283.82 2499.40,334.12 2506.21,349.52" />
    <edge id="-S_Maintenance_Area.10" from="303" to="251" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2506.21,349.52 2499.40,334.12 2499.50,283.82" />
    <edge id="S_Maintenance_Area.11" from="252" to="301" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2667.17,285.95 2667.06,336.25 2666.13,362.04" />
    <edge id="-S_Maintenance_Area.11" from="301" to="252" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2666.13,362.04 2667.06,336.25 2667.17,285.95" />
    <edge id="S_Maintenance_Area.12" from="253" to="302" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2586.92,455.41 2586.81,405.12 2589.39,349.18" />
    <edge id="-S_Maintenance_Area.12" from="302" to="253" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2589.39,349.18 2586.81,405.12 2586.92,455.41" />
    <edge id="S_Maintenance_Area.13" from="254" to="303" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2510.29,457.27 2510.19,406.98 2506.21,349.52" />
    <edge id="-S_Maintenance_Area.13" from="303" to="254" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2506.21,349.52 2510.19,406.98 2510.29,457.27" />
    <edge id="S_Maintenance_Area.14" from="255" to="304" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2452.00,455.35 2439.77,409.03 2425.30,360.41" />
    <edge id="-S_Maintenance_Area.14" from="304" to="255" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2425.30,360.41 2439.77,409.03 2452.00,455.35" />
    <edge id="S_Maintenance_Area.15" from="256" to="306" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2229.20,300.60 2219.11,348.24 2159.00,432.30" />
    <edge id="-S_Maintenance_Area.15" from="306" to="256" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2159.00,432.30 2219.11,348.24 2229.20,300.60" />
    <edge id="S_Maintenance_Area.16" from="257" to="271" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1929.84,-411.55 1899.23,-400.22 1843.66,-387.60" />
    <edge id="-S_Maintenance_Area.16" from="271" to="257" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1843.66,-387.60 1899.23,-400.22 1929.84,-411.55" />
    <edge id="S_Maintenance_Area.17" from="258" to="272" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1903.29,-332.29 1872.68,-320.96 1812.67,-310.83" />
    <edge id="-S_Maintenance_Area.17" from="272" to="258" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1812.67,-310.83 1872.68,-320.96 1903.29,-332.29" />
    <edge id="S_Maintenance_Area.18" from="259" to="271" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1915.54,-361.85 1886.44,-380.78 1843.66,-387.60" />
    <edge id="-S_Maintenance_Area.18" from="271" to="259" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1843.66,-387.60 1886.44,-380.78 1915.54,-361.85" />
    <edge id="S_Maintenance_Area.19" from="260" to="277" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1894.33,-82.12 1912.43,-41.03 1893.69,30.12" />
    <edge id="-S_Maintenance_Area.19" from="277" to="260" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1893.69,30.12 1912.43,-41.03 1894.33,-82.12" />
    <edge id="S_Maintenance_Area.20" from="261" to="278" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1985.31,-110.17 1983.66,-59.94 1976.80,8.62" />
    <edge id="-S_Maintenance_Area.20" from="278" to="261" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1976.80,8.62 1983.66,-59.94 1985.31,-110.17" />
    <edge id="S_Maintenance_Area.21" from="262" to="279" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2013.43,-161.21 2042.31,-141.42 2032.92,-23.21" />
    <edge id="-S_Maintenance_Area.21" from="279" to="262" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2032.92,-23.21 2042.31,-141.42 2013.43,-161.21" />
    <edge id="S_Maintenance_Area.22" from="263" to="274" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2041.54,-230.22 2070.41,-210.42 2146.55,-192.14" />
    <edge id="-S_Maintenance_Area.22" from="274" to="263" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2146.55,-192.14 2070.41,-210.42 2041.54,-230.22" />
    <edge id="S_Maintenance_Area.23" from="264" to="275" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2074.85,-304.93 2103.72,-285.14 2185.68,-290.02" />
    <edge id="-S_Maintenance_Area.23" from="275" to="264" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2185.68,-290.02 2103.72,-285.14 2074.85,-304.93" />
    <edge id="S_Maintenance_Area.24" from="265" to="287" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2348.87,-290.53 2378.11,-272.18 2420.89,-282.00" />
    <edge id="-S_Maintenance_Area.24" from="287" to="265" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2420.89,-282.00 2378.11,-272.18 2348.87,-290.53" />
    <edge id="S_Maintenance_Area.25" from="266" to="282" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2237.68,-205.95 2266.93,-187.59 2276.15,-17.20" />
    <edge id="-S_Maintenance_Area.25" from="282" to="266" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2276.15,-17.20 2266.93,-187.59 2237.68,-205.95" />
    <edge id="S_Maintenance_Area.26" from="267" to="283" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2272.74,-116.84 2295.13,-81.58 2301.28,-22.11" />
    <edge id="-S_Maintenance_Area.26" from="283" to="267" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2301.28,-22.11 2295.13,-81.58 2272.74,-116.84" />
    <edge id="S_Maintenance_Area.27" from="268" to="280" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2213.46,-77.70 2184.14,-95.70 2161.09,-17.77" />
    <edge id="-S_Maintenance_Area.27" from="280" to="268" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2161.09,-17.77 2184.14,-95.70 2213.46,-77.70" />
    <edge id="S_Maintenance_Area.28" from="269" to="275" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2295.63,-276.45 2266.30,-294.45 2185.68,-290.02" />
    <edge id="-S_Maintenance_Area.28" from="275" to="269" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2185.68,-290.02 2266.30,-294.45 2295.63,-276.45" />
    <edge id="S_Maintenance_Area.29" from="270" to="287" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2515.32,-253.17 2486.00,-271.18 2420.89,-282.00" />
    <edge id="-S_Maintenance_Area.29" from="287" to="270" name="Maintenance_Area" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2420.89,-282.00 2486.00,-271.18 2515.32,-253.17" />
    <edge id="TW.1" from="271" to="272" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1843.66,-387.60 1812.67,-310.83" />
    <edge id="-TW.1" from="272" to="271" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1812.67,-310.83 1843.66,-387.60" />
    <edge id="TW.2" from="271" to="321" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1843.66,-387.60 1829.65,-414.07" />
    <edge id="-TW.2" from="321" to="271" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1829.65,-414.07 1843.66,-387.60" />
    <edge id="TW.3" from="272" to="597" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1812.67,-310.83 1738.24,-286.78" />
    <edge id="-TW.3" from="597" to="272" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1738.24,-286.78 1812.67,-310.83" />
    <edge id="TW.4" from="274" to="281" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2146.55,-192.14 2110.33,-100.49 2078.91,-21.82" />
    <edge id="-TW.4" from="281" to="274" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2078.91,-21.82 2110.33,-100.49 2146.55,-192.14" />
    <edge id="TW.5" from="274" to="275" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2146.55,-192.14 2185.68,-290.02" />
    <edge id="-TW.5" from="275" to="274" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2185.68,-290.02 2146.55,-192.14" />
    <edge id="TW.6" from="277" to="414" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1893.69,30.12 1830.30,43.22 1785.69,77.15" />
    <edge id="-TW.6" from="414" to="277" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1785.69,77.15 1830.30,43.22 1893.69,30.12" />
    <edge id="TW.7" from="277" to="278" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1893.69,30.12 1976.80,8.62" />
    <edge id="-TW.7" from="278" to="277" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1976.80,8.62 1893.69,30.12" />
    <edge id="TW.8" from="278" to="279" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1976.80,8.62 2032.92,-23.21" />
    <edge id="-TW.8" from="279" to="278" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2032.92,-23.21 1976.80,8.62" />
    <edge id="TW.9" from="279" to="281" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2032.92,-23.21 2078.91,-21.82" />
    <edge id="-TW.9" from="281" to="279" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2078.91,-21.82 2032.92,-23.21" />
    <edge id="TW.10" from="280" to="281" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2161.09,-17.77 2078.91,-21.82" />
    <edge id="-TW.10" from="281" to="280" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2078.91,-21.82 2161.09,-17.77" />
    <edge id="TW.11" from="280" to="282" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2161.09,-17.77 2276.15,-17.20" />
    <edge id="-TW.11" from="282" to="280" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2276.15,-17.20 2161.09,-17.77" />
    <edge id="TW.12" from="282" to="283" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2276.15,-17.20 2301.28,-22.11" />
    <edge id="-TW.12" from="283" to="282" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2301.28,-22.11 2276.15,-17.20" />
    <edge id="TW.13" from="283" to="284" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2301.28,-22.11 2318.02,-43.11" />
    <edge id="-TW.13" from="284" to="283" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2318.02,-43.11 2301.28,-22.11" />
    <edge id="TW.14" from="284" to="285" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2318.02,-43.11 2357.93,-146.28" />
    <edge id="-TW.14" from="285" to="284" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2357.93,-146.28 2318.02,-43.11" />
    <edge id="TW.15" from="285" to="286" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2357.93,-146.28 2391.99,-209.34" />
    <edge id="-TW.15" from="286" to="285" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2391.99,-209.34 2357.93,-146.28" />
    <edge id="TW.16" from="286" to="287" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2391.99,-209.34 2420.89,-282.00" />
    <edge id="-TW.16" from="287" to="286" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2420.89,-282.00 2391.99,-209.34" />
    <edge id="TW.17" from="288" to="297" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2956.20,-37.63 2975.41,-46.35 2995.69,-47.62 3111.94,49.09 3130.49,66.35 3139.45,86.79 3129.40,114.88 3056.78,202.53 2978.15,293.78 2897.30,334.38" />
    <edge id="-TW.17" from="297" to="288" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2897.30,334.38 2978.15,293.78 3056.78,202.53 3129.40,114.88 3139.45,86.79 3130.49,66.35 3111.94,49.09 2995.69,-47.62 2975.41,-46.35 2956.20,-37.63" />
    <edge id="TW.18" from="297" to="298" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2897.30,334.38 2844.73,362.12" />
    <edge id="-TW.18" from="298" to="297" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2844.73,362.12 2897.30,334.38" />
    <edge id="TW.19" from="298" to="300" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2844.73,362.12 2822.28,370.04 2756.85,385.85" />
    <edge id="-TW.19" from="300" to="298" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2756.85,385.85 2822.28,370.04 2844.73,362.12" />
    <edge id="TW.20" from="300" to="301" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2756.85,385.85 2666.13,362.04" />
    <edge id="-TW.20" from="301" to="300" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2666.13,362.04 2756.85,385.85" />
    <edge id="TW.21" from="301" to="302" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2666.13,362.04 2589.39,349.18" />
    <edge id="-TW.21" from="302" to="301" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2589.39,349.18 2666.13,362.04" />
    <edge id="TW.22" from="302" to="303" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2589.39,349.18 2506.21,349.52" />
    <edge id="-TW.22" from="303" to="302" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2506.21,349.52 2589.39,349.18" />
    <edge id="TW.23" from="303" to="304" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2506.21,349.52 2425.30,360.41" />
    <edge id="-TW.23" from="304" to="303" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2425.30,360.41 2506.21,349.52" />
    <edge id="TW.24" from="304" to="306" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2425.30,360.41 2332.67,381.11 2159.00,432.30" />
    <edge id="-TW.24" from="306" to="304" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2159.00,432.30 2332.67,381.11 2425.30,360.41" />
    <edge id="TW.25" from="306" to="410" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2159.00,432.30 2117.20,439.89" />
    <edge id="-TW.25" from="410" to="306" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2117.20,439.89 2159.00,432.30" />
    <edge id="LINK56.1" from="311" to="728" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2014.44,504.00 -2035.36,547.56 -2043.25,566.06 -2045.88,582.72" />
    <edge id="-LINK56.1" from="728" to="311" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2045.88,582.72 -2043.25,566.06 -2035.36,547.56 -2014.44,504.00" />
    <edge id="LINK56.2" from="311" to="312" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2014.44,504.00 -1987.96,448.74 -1968.25,423.35" />
    <edge id="-LINK56.2" from="312" to="311" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1968.25,423.35 -1987.96,448.74 -2014.44,504.00" />
    <edge id="LINK57.1" from="311" to="622" name="LINK57" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2014.44,504.00 -1652.67,505.74" />
    <edge id="-LINK57.1" from="622" to="311" name="LINK57" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.67,505.74 -2014.44,504.00" />
    <edge id="LINK56.3" from="312" to="313" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1968.25,423.35 -1939.11,408.13" />
    <edge id="-LINK56.3" from="313" to="312" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1939.11,408.13 -1968.25,423.35" />
    <edge id="LINK56.4" from="313" to="314" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1939.11,408.13 -1910.09,404.02" />
    <edge id="-LINK56.4" from="314" to="313" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1910.09,404.02 -1939.11,408.13" />
    <edge id="LINK56.5" from="314" to="572" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1910.09,404.02 -1845.30,402.99" />
    <edge id="-LINK56.5" from="572" to="314" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1845.30,402.99 -1910.09,404.02" />
    <edge id="Y.1" from="315" to="668" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.28,-524.66 -1842.38,-543.82 -1849.29,-563.70 -1860.98,-598.28" />
    <edge id="-Y.1" from="668" to="315" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1860.98,-598.28 -1849.29,-563.70 -1842.38,-543.82 -1842.28,-524.66" />
    <edge id="Y.2" from="315" to="338" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.28,-524.66 -1842.88,-424.85" />
    <edge id="-Y.2" from="338" to="315" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.88,-424.85 -1842.28,-524.66" />
    <edge id="LINK52.1" from="315" to="559" name="LINK52" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.28,-524.66 -1647.31,-524.19" />
    <edge id="-LINK52.1" from="559" to="315" name="LINK52" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.31,-524.19 -1842.28,-524.66" />
    <edge id="LINK28.1" from="321" to="629" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1829.65,-414.07 1849.20,-465.97 1849.19,-556.07 1849.39,-580.38" />
    <edge id="-LINK28.1" from="629" to="321" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1849.39,-580.38 1849.19,-556.07 1849.20,-465.97 1829.65,-414.07" />
    <edge id="LINK28.2" from="321" to="594" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1829.65,-414.07 1816.82,-397.07 1802.97,-390.38 1731.44,-390.43" />
    <edge id="-LINK28.2" from="594" to="321" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.44,-390.43 1802.97,-390.38 1816.82,-397.07 1829.65,-414.07" />
    <edge id="LINK23.1" from="325" to="408" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1916.44,370.53 1975.51,438.03 1975.03,505.80 1976.43,545.11" />
    <edge id="-LINK23.1" from="408" to="325" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1976.43,545.11 1975.03,505.80 1975.51,438.03 1916.44,370.53" />
    <edge id="LINK23.2" from="325" to="326" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1916.44,370.53 1859.41,306.25" />
    <edge id="-LINK23.2" from="326" to="325" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.41,306.25 1916.44,370.53" />
    <edge id="LINK21.1" from="325" to="692" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1916.44,370.53 1859.15,369.95" />
    <edge id="-LINK21.1" from="692" to="325" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.15,369.95 1916.44,370.53" />
    <edge id="LINK23.3" from="326" to="606" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.41,306.25 1741.93,174.50" />
    <edge id="-LINK23.3" from="606" to="326" name="LINK23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1741.93,174.50 1859.41,306.25" />
    <edge id="LINK22.1" from="326" to="692" name="LINK22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.41,306.25 1859.15,369.95" />
    <edge id="-LINK22.1" from="692" to="326" name="LINK22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.15,369.95 1859.41,306.25" />
    <edge id="Z.1" from="328" to="329" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-808.46,-1217.19 -809.23,-1136.19" />
    <edge id="-Z.1" from="329" to="328" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.23,-1136.19 -808.46,-1217.19" />
    <edge id="Z.2" from="329" to="330" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.23,-1136.19 -809.13,-1087.46" />
    <edge id="-Z.2" from="330" to="329" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.13,-1087.46 -809.23,-1136.19" />
    <edge id="Z.3" from="330" to="331" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.13,-1087.46 -809.16,-1030.27" />
    <edge id="-Z.3" from="331" to="330" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.16,-1030.27 -809.13,-1087.46" />
    <edge id="Z.4" from="331" to="393" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-809.16,-1030.27 -810.16,-986.37 -810.55,-892.34" />
    <edge id="-Z.4" from="393" to="331" name="Z" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-810.55,-892.34 -810.16,-986.37 -809.16,-1030.27" />
    <edge id="Y.3" from="335" to="336" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1934.07,-274.79 -1843.57,-273.69" />
    <edge id="-Y.3" from="336" to="335" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1843.57,-273.69 -1934.07,-274.79" />
    <edge id="Y.4" from="336" to="337" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1843.57,-273.69 -1765.74,-273.33" />
    <edge id="-Y.4" from="337" to="336" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1843.57,-273.69" />
    <edge id="Y.5" from="336" to="338" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1843.57,-273.69 -1842.88,-424.85" />
    <edge id="-Y.5" from="338" to="336" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.88,-424.85 -1843.57,-273.69" />
    <edge id="Y.6" from="337" to="561" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1765.74,-273.33 -1648.62,-272.74" />
    <edge id="-Y.6" from="561" to="337" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1648.62,-272.74 -1765.74,-273.33" />
    <edge id="LINK53.1" from="338" to="560" name="LINK53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1842.88,-424.85 -1647.84,-423.87" />
    <edge id="-LINK53.1" from="560" to="338" name="LINK53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.84,-423.87 -1842.88,-424.85" />
    <edge id="W.1" from="340" to="362" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="487.91,-1094.67 539.05,-1169.24 538.07,-1214.95" />
    <edge id="-W.1" from="362" to="340" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="538.07,-1214.95 539.05,-1169.24 487.91,-1094.67" />
    <edge id="W.2" from="340" to="343" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="487.91,-1094.67 465.88,-1064.49 442.54,-1028.48" />
    <edge id="-W.2" from="343" to="340" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="442.54,-1028.48 465.88,-1064.49 487.91,-1094.67" />
    <edge id="LINK43.1" from="340" to="342" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="487.91,-1094.67 547.16,-1028.20" />
    <edge id="-LINK43.1" from="342" to="340" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="547.16,-1028.20 487.91,-1094.67" />
    <edge id="LINK44.1" from="342" to="343" name="LINK44" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="547.16,-1028.20 442.54,-1028.48" />
    <edge id="-LINK44.1" from="343" to="342" name="LINK44" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="442.54,-1028.48 547.16,-1028.20" />
    <edge id="LINK44.2" from="342" to="365" name="LINK44" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="547.16,-1028.20 891.79,-1027.26" />
    <edge id="-LINK44.2" from="365" to="342" name="LINK44" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="891.79,-1027.26 547.16,-1028.20" />
    <edge id="LINK43.2" from="342" to="399" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="547.16,-1028.20 672.18,-887.95" />
    <edge id="-LINK43.2" from="399" to="342" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="672.18,-887.95 547.16,-1028.20" />
    <edge id="W.3" from="343" to="344" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="442.54,-1028.48 423.07,-1000.00" />
    <edge id="-W.3" from="344" to="343" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="423.07,-1000.00 442.54,-1028.48" />
    <edge id="W.4" from="344" to="345" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="423.07,-1000.00 382.38,-941.63" />
    <edge id="-W.4" from="345" to="344" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.38,-941.63 423.07,-1000.00" />
    <edge id="W.5" from="345" to="394" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.38,-941.63 346.08,-887.82" />
    <edge id="-W.5" from="394" to="345" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="346.08,-887.82 382.38,-941.63" />
    <edge id="V.1" from="346" to="347" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1184.71,-1211.47 1209.58,-1152.56" />
    <edge id="-V.1" from="347" to="346" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1209.58,-1152.56 1184.71,-1211.47" />
    <edge id="V.2" from="347" to="348" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1209.58,-1152.56 1243.05,-1075.73" />
    <edge id="-V.2" from="348" to="347" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1209.58,-1152.56" />
    <edge id="V.3" from="348" to="349" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1243.05,-1075.73 1279.20,-992.21" />
    <edge id="-V.3" from="349" to="348" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1279.20,-992.21 1243.05,-1075.73" />
    <edge id="V.4" from="349" to="397" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1279.20,-992.21 1325.26,-884.72" />
    <edge id="-V.4" from="397" to="349" name="V" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1325.26,-884.72 1279.20,-992.21" />
    <edge id="T.1" from="350" to="352" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="906.12,-1525.67 839.94,-1562.82" />
    <edge id="-T.1" from="352" to="350" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="839.94,-1562.82 906.12,-1525.67" />
    <edge id="T.2" from="351" to="352" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="765.35,-1605.49 839.94,-1562.82" />
    <edge id="-T.2" from="352" to="351" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="839.94,-1562.82 765.35,-1605.49" />
    <edge id="T.3" from="351" to="358" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="765.35,-1605.49 662.41,-1613.35 620.08,-1604.87 582.88,-1584.09 554.81,-1553.23 539.09,-1521.40 532.36,-1483.66" />
    <edge id="-T.3" from="358" to="351" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="532.36,-1483.66 539.09,-1521.40 554.81,-1553.23 582.88,-1584.09 620.08,-1604.87 662.41,-1613.35 765.35,-1605.49" />
    <edge id="T.4" from="358" to="359" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="532.36,-1483.66 533.47,-1428.00" />
    <edge id="-T.4" from="359" to="358" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="533.47,-1428.00 532.36,-1483.66" />
    <edge id="W.6" from="359" to="360" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="533.47,-1428.00 535.32,-1345.61" />
    <edge id="-W.6" from="360" to="359" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="535.32,-1345.61 533.47,-1428.00" />
    <edge id="T.5" from="359" to="370" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="533.47,-1428.00 613.20,-1340.01 651.18,-1296.59" />
    <edge id="-T.5" from="370" to="359" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="651.18,-1296.59 613.20,-1340.01 533.47,-1428.00" />
    <edge id="W.7" from="360" to="361" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="535.32,-1345.61 536.69,-1269.87" />
    <edge id="-W.7" from="361" to="360" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="536.69,-1269.87 535.32,-1345.61" />
    <edge id="W.8" from="361" to="362" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="536.69,-1269.87 538.07,-1214.95" />
    <edge id="-W.8" from="362" to="361" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="538.07,-1214.95 536.69,-1269.87" />
    <edge id="LINK42.1" from="362" to="370" name="LINK42" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="538.07,-1214.95 564.41,-1218.56 651.18,-1296.59" />
    <edge id="-LINK42.1" from="370" to="362" name="LINK42" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="651.18,-1296.59 564.41,-1218.56 538.07,-1214.95" />
    <edge id="T.6" from="363" to="364" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="998.32,-906.59 931.74,-981.20" />
    <edge id="-T.6" from="364" to="363" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="931.74,-981.20 998.32,-906.59" />
    <edge id="T.7" from="363" to="398" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="998.32,-906.59 1008.25,-886.36" />
    <edge id="-T.7" from="398" to="363" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1008.25,-886.36 998.32,-906.59" />
    <edge id="T.8" from="364" to="365" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="931.74,-981.20 891.79,-1027.26" />
    <edge id="-T.8" from="365" to="364" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="891.79,-1027.26 931.74,-981.20" />
    <edge id="T.9" from="365" to="366" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="891.79,-1027.26 826.47,-1101.20" />
    <edge id="-T.9" from="366" to="365" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="826.47,-1101.20 891.79,-1027.26" />
    <edge id="T.10" from="366" to="367" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="826.47,-1101.20 772.47,-1160.29" />
    <edge id="-T.10" from="367" to="366" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="772.47,-1160.29 826.47,-1101.20" />
    <edge id="T.11" from="367" to="369" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="772.47,-1160.29 748.13,-1188.06 721.28,-1218.31" />
    <edge id="-T.11" from="369" to="367" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="721.28,-1218.31 748.13,-1188.06 772.47,-1160.29" />
    <edge id="T.12" from="369" to="370" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="721.28,-1218.31 651.18,-1296.59" />
    <edge id="-T.12" from="370" to="369" name="T" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="651.18,-1296.59 721.28,-1218.31" />
    <edge id="S.1" from="379" to="661" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-968.03,-872.74 -1064.41,-872.83 -1233.80,-969.00 -1697.74,-971.70 -1742.91,-964.06 -1773.65,-948.85 -1807.03,-920.02 -1820.85,-900.16" />
    <edge id="-S.1" from="661" to="379" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1820.85,-900.16 -1807.03,-920.02 -1773.65,-948.85 -1742.91,-964.06 -1697.74,-971.70 -1233.80,-969.00 -1064.41,-872.83 -968.03,-872.74" />
    <edge id="S.2" from="379" to="393" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-968.03,-872.74 -923.44,-872.32 -859.82,-890.50 -846.98,-892.49 -810.55,-892.34" />
    <edge id="-S.2" from="393" to="379" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-810.55,-892.34 -846.98,-892.49 -859.82,-890.50 -923.44,-872.32 -968.03,-872.74" />
    <edge id="S7.1" from="379" to="hp32" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-968.03,-872.74 -968.42,-834.49 -968.74,-802.34" />
    <edge id="-S7.1" from="678" to="hp32" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-969.61,-712.34 -968.74,-802.34" />
    <edge id="S.3" from="382" to="383" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="324.45,-885.66 166.41,-886.77" />
    <edge id="-S.3" from="383" to="382" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="166.41,-886.77 324.45,-885.66" />
    <edge id="S.4" from="382" to="394" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="324.45,-885.66 346.08,-887.82" />
    <edge id="-S.4" from="394" to="382" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="346.08,-887.82 324.45,-885.66" />
    <edge id="S.5" from="383" to="384" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="166.41,-886.77 63.27,-887.19" />
    <edge id="-S.5" from="384" to="383" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="63.27,-887.19 166.41,-886.77" />
    <edge id="S.6" from="384" to="385" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="63.27,-887.19 15.28,-887.95" />
    <edge id="-S.6" from="385" to="384" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="15.28,-887.95 63.27,-887.19" />
    <edge id="S.7" from="385" to="386" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="15.28,-887.95 -54.42,-888.02" />
    <edge id="-S.7" from="386" to="385" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-54.42,-888.02 15.28,-887.95" />
    <edge id="S.8" from="386" to="387" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-54.42,-888.02 -135.70,-888.99" />
    <edge id="-S.8" from="387" to="386" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-135.70,-888.99 -54.42,-888.02" />
    <edge id="S.9" from="387" to="388" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-135.70,-888.99 -204.97,-889.68" />
    <edge id="-S.9" from="388" to="387" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-204.97,-889.68 -135.70,-888.99" />
    <edge id="S.10" from="388" to="389" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-204.97,-889.68 -278.32,-888.99" />
    <edge id="-S.10" from="389" to="388" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-278.32,-888.99 -204.97,-889.68" />
    <edge id="S.11" from="389" to="390" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-278.32,-888.99 -360.92,-890.08" />
    <edge id="-S.11" from="390" to="389" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-360.92,-890.08 -278.32,-888.99" />
    <edge id="S.12" from="390" to="391" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-360.92,-890.08 -420.42,-889.50" />
    <edge id="-S.12" from="391" to="390" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-420.42,-889.50 -360.92,-890.08" />
    <edge id="S.13" from="391" to="392" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-420.42,-889.50 -466.61,-890.38" />
    <edge id="-S.13" from="392" to="391" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-466.61,-890.38 -420.42,-889.50" />
    <edge id="S.14" from="392" to="393" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-466.61,-890.38 -810.55,-892.34" />
    <edge id="-S.14" from="393" to="392" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-810.55,-892.34 -466.61,-890.38" />
    <edge id="S6.1" from="392" to="hp31" name="S6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-466.61,-890.38 -469.76,-857.74 -461.60,-820.84 -417.24,-799.36" />
    <edge id="-S6.1" from="680" to="hp31" name="S6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-191.97,-708.14 -320.82,-752.68 -417.24,-799.36" />
    <edge id="S.15" from="394" to="399" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="346.08,-887.82 370.27,-889.50 672.18,-887.95" />
    <edge id="-S.15" from="399" to="394" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="672.18,-887.95 370.27,-889.50 346.08,-887.82" />
    <edge id="W.9" from="394" to="643" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="346.08,-887.82 320.23,-850.10" />
    <edge id="-W.9" from="643" to="394" name="W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="320.23,-850.10 346.08,-887.82" />
    <edge id="S.16" from="396" to="397" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1377.20,-884.57 1325.26,-884.72" />
    <edge id="-S.16" from="397" to="396" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1325.26,-884.72 1377.20,-884.57" />
    <edge id="S.17" from="397" to="398" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1325.26,-884.72 1008.25,-886.36" />
    <edge id="-S.17" from="398" to="397" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1008.25,-886.36 1325.26,-884.72" />
    <edge id="S3.1" from="397" to="hp28" name="S3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1325.26,-884.72 1332.48,-876.86 1344.11,-856.81 1365.21,-819.62 1382.38,-789.65" />
    <edge id="-S3.1" from="685" to="hp28" name="S3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.07,-699.46 1398.66,-761.20 1382.38,-789.65" />
    <edge id="S.18" from="398" to="399" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1008.25,-886.36 672.18,-887.95" />
    <edge id="-S.18" from="399" to="398" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="672.18,-887.95 1008.25,-886.36" />
    <edge id="LINK43.3" from="399" to="641" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="672.18,-887.95 703.20,-853.21" />
    <edge id="-LINK43.3" from="641" to="399" name="LINK43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="703.20,-853.21 672.18,-887.95" />
    <edge id="R.1" from="401" to="402" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.50,-329.88 23.85,-249.98" />
    <edge id="-R.1" from="402" to="401" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="23.85,-249.98 78.50,-329.88" />
    <edge id="R.2" from="401" to="488" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.50,-329.88 78.91,-416.64" />
    <edge id="-R.2" from="488" to="401" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.91,-416.64 78.50,-329.88" />
    <edge id="L.1" from="403" to="404" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.71,-94.76 1416.24,-131.07" />
    <edge id="-L.1" from="404" to="403" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1415.71,-94.76" />
    <edge id="L.2" from="403" to="416" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.71,-94.76 1416.95,-29.66" />
    <edge id="-L.2" from="416" to="403" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1415.71,-94.76" />
    <edge id="L.3" from="404" to="405" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.24,-131.07 1416.26,-199.41" />
    <edge id="-L.3" from="405" to="404" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.26,-199.41 1416.24,-131.07" />
    <edge id="L.4" from="405" to="406" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.26,-199.41 1417.75,-266.28" />
    <edge id="-L.4" from="406" to="405" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1417.75,-266.28 1416.26,-199.41" />
    <edge id="L.5" from="406" to="500" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1417.75,-266.28 1417.75,-352.58 1418.88,-400.06" />
    <edge id="-L.5" from="500" to="406" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.88,-400.06 1417.75,-352.58 1417.75,-266.28" />
    <edge id="M.1" from="408" to="410" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1976.43,545.11 2035.22,525.58 2117.20,439.89" />
    <edge id="-M.1" from="410" to="408" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2117.20,439.89 2035.22,525.58 1976.43,545.11" />
    <edge id="M.2" from="408" to="688" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1976.43,545.11 1975.21,572.18" />
    <edge id="-M.2" from="688" to="408" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1975.21,572.18 1976.43,545.11" />
    <edge id="M.3" from="410" to="414" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2117.20,439.89 2067.85,382.69 1992.32,308.71 1785.69,77.15" />
    <edge id="-M.3" from="414" to="410" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1785.69,77.15 1992.32,308.71 2067.85,382.69 2117.20,439.89" />
    <edge id="M.4" from="414" to="602" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1785.69,77.15 1752.47,40.00 1742.64,40.49" />
    <edge id="-M.4" from="602" to="414" name="M" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1742.64,40.49 1752.47,40.00 1785.69,77.15" />
    <edge id="L.6" from="415" to="416" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1416.95,-29.66" />
    <edge id="-L.6" from="416" to="415" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.95,-29.66 1418.98,62.59" />
    <edge id="L.7" from="415" to="516" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.98,62.59 1419.11,144.51" />
    <edge id="-L.7" from="516" to="415" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1418.98,62.59" />
    <edge id="K.1" from="417" to="418" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.71,-90.43 1070.02,-118.67" />
    <edge id="-K.1" from="418" to="417" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.02,-118.67 1069.71,-90.43" />
    <edge id="K.2" from="418" to="419" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.02,-118.67 1070.03,-195.27" />
    <edge id="-K.2" from="419" to="418" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.03,-195.27 1070.02,-118.67" />
    <edge id="K.3" from="419" to="420" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.03,-195.27 1069.52,-225.50" />
    <edge id="-K.3" from="420" to="419" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.52,-225.50 1070.03,-195.27" />
    <edge id="K.4" from="420" to="421" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.52,-225.50 1070.58,-289.59" />
    <edge id="-K.4" from="421" to="420" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-289.59 1069.52,-225.50" />
    <edge id="K.5" from="421" to="422" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-289.59 1070.58,-326.59" />
    <edge id="-K.5" from="422" to="421" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-326.59 1070.58,-289.59" />
    <edge id="K.6" from="422" to="479" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1070.58,-326.59 1071.75,-411.09" />
    <edge id="-K.6" from="479" to="422" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1071.75,-411.09 1070.58,-326.59" />
    <edge id="K.7" from="423" to="424" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1068.86,128.04 1069.90,168.67" />
    <edge id="-K.7" from="424" to="423" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.90,168.67 1068.86,128.04" />
    <edge id="K.8" from="423" to="427" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1068.86,128.04 1062.05,110.76" />
    <edge id="-K.8" from="427" to="423" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1062.05,110.76 1068.86,128.04" />
    <edge id="K.9" from="424" to="425" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.90,168.67 1069.15,241.42" />
    <edge id="-K.9" from="425" to="424" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.15,241.42 1069.90,168.67" />
    <edge id="K.10" from="425" to="426" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.15,241.42 1069.13,322.99" />
    <edge id="-K.10" from="426" to="425" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.13,322.99 1069.15,241.42" />
    <edge id="K.11" from="426" to="512" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1069.13,322.99 1068.63,423.68" />
    <edge id="-K.11" from="512" to="426" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1068.63,423.68 1069.13,322.99" />
    <edge id="K.12" from="427" to="428" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1062.05,110.76 1027.96,90.92" />
    <edge id="-K.12" from="428" to="427" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1027.96,90.92 1062.05,110.76" />
    <edge id="J.1" from="429" to="432" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="829.46,247.66 879.81,281.80" />
    <edge id="-J.1" from="432" to="429" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="879.81,281.80 829.46,247.66" />
    <edge id="J.2" from="431" to="511" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="947.25,328.43 1030.34,384.72 1029.32,423.21" />
    <edge id="-J.2" from="511" to="431" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1029.32,423.21 1030.34,384.72 947.25,328.43" />
    <edge id="J.3" from="431" to="432" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="947.25,328.43 879.81,281.80" />
    <edge id="-J.3" from="432" to="431" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="879.81,281.80 947.25,328.43" />
    <edge id="H.1" from="436" to="529" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-66.96,402.43 -61.53,423.45 -24.47,438.39" />
    <edge id="-H.1" from="529" to="436" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.47,438.39 -61.53,423.45 -66.96,402.43" />
    <edge id="H.2" from="436" to="440" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-66.96,402.43 -33.17,352.49" />
    <edge id="-H.2" from="440" to="436" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-33.17,352.49 -66.96,402.43" />
    <edge id="H.3" from="437" to="438" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="54.65,223.07 12.60,284.88" />
    <edge id="-H.3" from="438" to="437" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="12.60,284.88 54.65,223.07" />
    <edge id="H.4" from="438" to="439" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="12.60,284.88 -8.61,316.19" />
    <edge id="-H.4" from="439" to="438" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-8.61,316.19 12.60,284.88" />
    <edge id="H.5" from="439" to="440" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-8.61,316.19 -33.17,352.49" />
    <edge id="-H.5" from="440" to="439" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-33.17,352.49 -8.61,316.19" />
    <edge id="G.1" from="441" to="443" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-245.41,129.46 -228.94,125.82 -218.59,116.37" />
    <edge id="-G.1" from="443" to="441" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-218.59,116.37 -228.94,125.82 -245.41,129.46" />
    <edge id="G.2" from="441" to="455" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-245.41,129.46 -436.52,128.50" />
    <edge id="-G.2" from="455" to="441" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.52,128.50 -245.41,129.46" />
    <edge id="G.3" from="443" to="447" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-218.59,116.37 -168.41,43.28" />
    <edge id="-G.3" from="447" to="443" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-168.41,43.28 -218.59,116.37" />
    <edge id="G.4" from="444" to="445" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-57.91,-117.38 -104.31,-49.32" />
    <edge id="-G.4" from="445" to="444" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-104.31,-49.32 -57.91,-117.38" />
    <edge id="G.5" from="445" to="446" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-104.31,-49.32 -139.93,2.57" />
    <edge id="-G.5" from="446" to="445" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-139.93,2.57 -104.31,-49.32" />
    <edge id="G.6" from="446" to="447" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-139.93,2.57 -168.41,43.28" />
    <edge id="-G.6" from="447" to="446" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-168.41,43.28 -139.93,2.57" />
    <edge id="F.1" from="448" to="452" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.29,-389.10 -279.68,-310.05" />
    <edge id="-F.1" from="452" to="448" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-279.68,-310.05 -225.29,-389.10" />
    <edge id="F.2" from="448" to="490" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.29,-389.10 -225.07,-417.51" />
    <edge id="-F.2" from="490" to="448" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.07,-417.51 -225.29,-389.10" />
    <edge id="LINK36.1" from="449" to="460" name="LINK36" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-435.15,-83.20 -446.85,-76.62 -533.12,-76.13" />
    <edge id="-LINK36.1" from="460" to="449" name="LINK36" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-533.12,-76.13 -446.85,-76.62 -435.15,-83.20" />
    <edge id="F.3" from="449" to="450" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-435.15,-83.20 -387.96,-152.18" />
    <edge id="-F.3" from="450" to="449" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-152.18 -435.15,-83.20" />
    <edge id="F.4" from="449" to="455" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-435.15,-83.20 -436.52,128.50" />
    <edge id="-F.4" from="455" to="449" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.52,128.50 -435.15,-83.20" />
    <edge id="F.5" from="450" to="451" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-152.18 -334.92,-228.61" />
    <edge id="-F.5" from="451" to="450" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-334.92,-228.61 -387.96,-152.18" />
    <edge id="F.6" from="451" to="452" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-334.92,-228.61 -279.68,-310.05" />
    <edge id="-F.6" from="452" to="451" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-279.68,-310.05 -334.92,-228.61" />
    <edge id="LINK35.1" from="452" to="464" name="LINK35" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-279.68,-310.05 -531.98,-311.16" />
    <edge id="-LINK35.1" from="464" to="452" name="LINK35" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.98,-311.16 -279.68,-310.05" />
    <edge id="F.7" from="453" to="454" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-437.55,287.00 -437.56,201.98" />
    <edge id="-F.7" from="454" to="453" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-437.56,201.98 -437.55,287.00" />
    <edge id="F.8" from="453" to="532" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-437.55,287.00 -458.98,382.99 -465.05,415.65" />
    <edge id="-F.8" from="532" to="453" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-465.05,415.65 -458.98,382.99 -437.55,287.00" />
    <edge id="F.9" from="454" to="455" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-437.56,201.98 -436.52,128.50" />
    <edge id="-F.9" from="455" to="454" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.52,128.50 -437.56,201.98" />
    <edge id="G.7" from="455" to="459" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.52,128.50 -534.19,128.27" />
    <edge id="-G.7" from="459" to="455" name="G" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-534.19,128.27 -436.52,128.50" />
    <edge id="E.1" from="458" to="558" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-534.39,192.26 -535.14,276.83 -566.26,412.99" />
    <edge id="-E.1" from="558" to="458" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-566.26,412.99 -535.14,276.83 -534.39,192.26" />
    <edge id="E.2" from="458" to="459" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-534.39,192.26 -534.19,128.27" />
    <edge id="-E.2" from="459" to="458" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-534.19,128.27 -534.39,192.26" />
    <edge id="E.3" from="459" to="460" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-534.19,128.27 -533.12,-76.13" />
    <edge id="-E.3" from="460" to="459" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-533.12,-76.13 -534.19,128.27" />
    <edge id="E.4" from="460" to="461" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-533.12,-76.13 -532.87,-149.79" />
    <edge id="-E.4" from="461" to="460" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-532.87,-149.79 -533.12,-76.13" />
    <edge id="E.5" from="461" to="463" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-532.87,-149.79 -532.70,-182.14 -532.45,-227.30" />
    <edge id="-E.5" from="463" to="461" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-532.45,-227.30 -532.70,-182.14 -532.87,-149.79" />
    <edge id="E.6" from="463" to="464" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-532.45,-227.30 -531.98,-311.16" />
    <edge id="-E.6" from="464" to="463" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.98,-311.16 -532.45,-227.30" />
    <edge id="E.7" from="464" to="492" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.98,-311.16 -531.33,-417.85" />
    <edge id="-E.7" from="492" to="464" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.33,-417.85 -531.98,-311.16" />
    <edge id="B.1" from="469" to="470" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1567.69,-423.47 -1568.58,-272.16" />
    <edge id="-B.1" from="470" to="469" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1568.58,-272.16 -1567.69,-423.47" />
    <edge id="B.2" from="469" to="498" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1567.69,-423.47 -1471.06,-422.95" />
    <edge id="-B.2" from="498" to="469" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1471.06,-422.95 -1567.69,-423.47" />
    <edge id="LINK53.2" from="469" to="560" name="LINK53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1567.69,-423.47 -1647.84,-423.87" />
    <edge id="-LINK53.2" from="560" to="469" name="LINK53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.84,-423.87 -1567.69,-423.47" />
    <edge id="B.3" from="470" to="471" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1568.58,-272.16 -1568.87,-177.92" />
    <edge id="-B.3" from="471" to="470" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1568.87,-177.92 -1568.58,-272.16" />
    <edge id="Y.7" from="470" to="561" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1568.58,-272.16 -1648.62,-272.74" />
    <edge id="-Y.7" from="561" to="470" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1648.62,-272.74 -1568.58,-272.16" />
    <edge id="B.4" from="471" to="472" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1568.87,-177.92 -1569.77,-80.18" />
    <edge id="-B.4" from="472" to="471" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1569.77,-80.18 -1568.87,-177.92" />
    <edge id="B.5" from="472" to="473" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1569.77,-80.18 -1570.16,-13.57" />
    <edge id="-B.5" from="473" to="472" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.16,-13.57 -1569.77,-80.18" />
    <edge id="LINK54.1" from="472" to="563" name="LINK54" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1569.77,-80.18 -1649.83,-80.67" />
    <edge id="-LINK54.1" from="563" to="472" name="LINK54" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1569.77,-80.18" />
    <edge id="B.6" from="473" to="474" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.16,-13.57 -1570.25,64.02" />
    <edge id="-B.6" from="474" to="473" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.25,64.02 -1570.16,-13.57" />
    <edge id="B.7" from="474" to="476" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.25,64.02 -1570.80,91.98 -1570.73,162.96" />
    <edge id="-B.7" from="476" to="474" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.73,162.96 -1570.80,91.98 -1570.25,64.02" />
    <edge id="B.8" from="476" to="477" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.73,162.96 -1570.75,260.33" />
    <edge id="-B.8" from="477" to="476" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.75,260.33 -1570.73,162.96" />
    <edge id="LINK55.1" from="476" to="567" name="LINK55" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.73,162.96 -1651.04,163.50" />
    <edge id="-LINK55.1" from="567" to="476" name="LINK55" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.04,163.50 -1570.73,162.96" />
    <edge id="B.9" from="477" to="533" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1570.75,260.33 -1572.13,406.57" />
    <edge id="-B.9" from="533" to="477" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.13,406.57 -1570.75,260.33" />
    <edge id="B.10" from="479" to="500" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1071.75,-411.09 1379.21,-409.34 1418.88,-400.06" />
    <edge id="-B.10" from="500" to="479" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.88,-400.06 1379.21,-409.34 1071.75,-411.09" />
    <edge id="B.11" from="479" to="480" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1071.75,-411.09 873.80,-412.40" />
    <edge id="-B.11" from="480" to="479" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="873.80,-412.40 1071.75,-411.09" />
    <edge id="K.13" from="479" to="578" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1071.75,-411.09 1072.39,-509.90" />
    <edge id="-K.13" from="578" to="479" name="K" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1072.39,-509.90 1071.75,-411.09" />
    <edge id="B.12" from="480" to="481" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="873.80,-412.40 834.46,-411.57" />
    <edge id="-B.12" from="481" to="480" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="834.46,-411.57 873.80,-412.40" />
    <edge id="LINK30.1" from="480" to="580" name="LINK30" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="873.80,-412.40 874.17,-510.56" />
    <edge id="-LINK30.1" from="580" to="480" name="LINK30" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="874.17,-510.56 873.80,-412.40" />
    <edge id="B.13" from="481" to="482" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="834.46,-411.57 787.44,-413.66" />
    <edge id="-B.13" from="482" to="481" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="787.44,-413.66 834.46,-411.57" />
    <edge id="B.14" from="482" to="483" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="787.44,-413.66 712.81,-413.41" />
    <edge id="-B.14" from="483" to="482" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.81,-413.41 787.44,-413.66" />
    <edge id="B.15" from="483" to="484" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.81,-413.41 647.43,-413.16" />
    <edge id="-B.15" from="484" to="483" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="647.43,-413.16 712.81,-413.41" />
    <edge id="LINK31.1" from="483" to="581" name="LINK31" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.81,-413.41 712.82,-511.72" />
    <edge id="-LINK31.1" from="581" to="483" name="LINK31" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.82,-511.72 712.81,-413.41" />
    <edge id="B.16" from="484" to="485" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="647.43,-413.16 490.97,-414.57" />
    <edge id="-B.16" from="485" to="484" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="490.97,-414.57 647.43,-413.16" />
    <edge id="B.17" from="485" to="486" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="490.97,-414.57 364.28,-415.15" />
    <edge id="-B.17" from="486" to="485" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 490.97,-414.57" />
    <edge id="LINK32.1" from="485" to="582" name="LINK32" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="490.97,-414.57 492.40,-512.60" />
    <edge id="-LINK32.1" from="582" to="485" name="LINK32" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="492.40,-512.60 490.97,-414.57" />
    <edge id="B.18" from="486" to="487" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 223.47,-416.00" />
    <edge id="-B.18" from="487" to="486" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 364.28,-415.15" />
    <edge id="LINK33.1" from="486" to="583" name="LINK33" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="364.28,-415.15 365.99,-513.74" />
    <edge id="-LINK33.1" from="583" to="486" name="LINK33" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="365.99,-513.74 364.28,-415.15" />
    <edge id="B.19" from="487" to="488" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 78.91,-416.64" />
    <edge id="-B.19" from="488" to="487" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.91,-416.64 223.47,-416.00" />
    <edge id="LINK34.1" from="487" to="585" name="LINK34" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.47,-416.00 223.74,-514.33" />
    <edge id="-LINK34.1" from="585" to="487" name="LINK34" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.74,-514.33 223.47,-416.00" />
    <edge id="R.3" from="488" to="586" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.91,-416.64 79.34,-480.72 100.68,-514.99" />
    <edge id="-R.3" from="586" to="488" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="100.68,-514.99 79.34,-480.72 78.91,-416.64" />
    <edge id="B.20" from="488" to="489" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.91,-416.64 -170.24,-418.01" />
    <edge id="-B.20" from="489" to="488" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-170.24,-418.01 78.91,-416.64" />
    <edge id="B.21" from="489" to="490" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-170.24,-418.01 -225.07,-417.51" />
    <edge id="-B.21" from="490" to="489" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.07,-417.51 -170.24,-418.01" />
    <edge id="B.22" from="490" to="492" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.07,-417.51 -274.44,-416.74 -531.33,-417.85" />
    <edge id="-B.22" from="492" to="490" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.33,-417.85 -274.44,-416.74 -225.07,-417.51" />
    <edge id="F.10" from="490" to="587" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-225.07,-417.51 -223.96,-516.65" />
    <edge id="-F.10" from="587" to="490" name="F" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-223.96,-516.65 -225.07,-417.51" />
    <edge id="B.23" from="492" to="493" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.33,-417.85 -619.25,-417.64" />
    <edge id="-B.23" from="493" to="492" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-619.25,-417.64 -531.33,-417.85" />
    <edge id="E.8" from="492" to="588" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-531.33,-417.85 -530.74,-518.28" />
    <edge id="-E.8" from="588" to="492" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.74,-518.28 -531.33,-417.85" />
    <edge id="B.24" from="493" to="494" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-619.25,-417.64 -699.56,-418.49" />
    <edge id="-B.24" from="494" to="493" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-699.56,-418.49 -619.25,-417.64" />
    <edge id="B.25" from="494" to="495" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-699.56,-418.49 -767.35,-418.05" />
    <edge id="-B.25" from="495" to="494" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-767.35,-418.05 -699.56,-418.49" />
    <edge id="B.26" from="495" to="496" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-767.35,-418.05 -869.93,-419.92" />
    <edge id="-B.26" from="496" to="495" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.93,-419.92 -767.35,-418.05" />
    <edge id="B.27" from="496" to="497" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.93,-419.92 -1229.66,-422.03" />
    <edge id="-B.27" from="497" to="496" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.66,-422.03 -869.93,-419.92" />
    <edge id="D.1" from="496" to="556" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.93,-419.92 -870.29,-304.35" />
    <edge id="-D.1" from="556" to="496" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.29,-304.35 -869.93,-419.92" />
    <edge id="D.2" from="496" to="589" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.93,-419.92 -869.26,-520.06" />
    <edge id="-D.2" from="589" to="496" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.26,-520.06 -869.93,-419.92" />
    <edge id="B.28" from="497" to="498" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.66,-422.03 -1471.06,-422.95" />
    <edge id="-B.28" from="498" to="497" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1471.06,-422.95 -1229.66,-422.03" />
    <edge id="C.1" from="497" to="544" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.66,-422.03 -1230.65,-308.95" />
    <edge id="-C.1" from="544" to="497" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1230.65,-308.95 -1229.66,-422.03" />
    <edge id="C.2" from="497" to="591" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.66,-422.03 -1229.23,-521.87" />
    <edge id="-C.2" from="591" to="497" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.23,-521.87 -1229.66,-422.03" />
    <edge id="LINK51.1" from="498" to="592" name="LINK51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1471.06,-422.95 -1470.45,-523.21" />
    <edge id="-LINK51.1" from="592" to="498" name="LINK51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1470.45,-523.21 -1471.06,-422.95" />
    <edge id="B.29" from="500" to="502" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.88,-400.06 1458.29,-390.92 1591.28,-390.52" />
    <edge id="-B.29" from="502" to="500" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.28,-390.52 1458.29,-390.92 1418.88,-400.06" />
    <edge id="L.8" from="500" to="576" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1418.88,-400.06 1419.76,-443.44 1420.01,-507.72" />
    <edge id="-L.8" from="576" to="500" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.01,-507.72 1419.76,-443.44 1418.88,-400.06" />
    <edge id="LINK29.1" from="502" to="574" name="LINK29" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.28,-390.52 1575.32,-423.32 1576.41,-506.78" />
    <edge id="-LINK29.1" from="574" to="502" name="LINK29" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.41,-506.78 1575.32,-423.32 1591.28,-390.52" />
    <edge id="B.30" from="502" to="508" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.28,-390.52 1629.88,-310.93 1629.48,-214.39" />
    <edge id="-B.30" from="508" to="502" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.48,-214.39 1629.88,-310.93 1591.28,-390.52" />
    <edge id="LINK28.3" from="502" to="594" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.28,-390.52 1731.44,-390.43" />
    <edge id="-LINK28.3" from="594" to="502" name="LINK28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.44,-390.43 1591.28,-390.52" />
    <edge id="B.31" from="505" to="513" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.99,367.62 1627.04,391.85 1615.72,414.74 1588.38,426.34 1415.32,425.33" />
    <edge id="-B.31" from="513" to="505" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.32,425.33 1588.38,426.34 1615.72,414.74 1627.04,391.85 1626.99,367.62" />
    <edge id="B.32" from="505" to="506" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.99,367.62 1628.42,26.75" />
    <edge id="-B.32" from="506" to="505" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.42,26.75 1626.99,367.62" />
    <edge id="LINK21.2" from="505" to="605" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.99,367.62 1740.85,368.76" />
    <edge id="-LINK21.2" from="605" to="505" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.85,368.76 1626.99,367.62" />
    <edge id="B.33" from="506" to="507" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.42,26.75 1628.59,-71.31" />
    <edge id="-B.33" from="507" to="506" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.59,-71.31 1628.42,26.75" />
    <edge id="LINK25.1" from="506" to="603" name="LINK25" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.42,26.75 1737.75,27.07" />
    <edge id="-LINK25.1" from="603" to="506" name="LINK25" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1737.75,27.07 1628.42,26.75" />
    <edge id="B.34" from="507" to="508" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.59,-71.31 1629.48,-214.39" />
    <edge id="-B.34" from="508" to="507" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.48,-214.39 1628.59,-71.31" />
    <edge id="LINK26.1" from="507" to="600" name="LINK26" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1628.59,-71.31 1729.71,-71.00" />
    <edge id="-LINK26.1" from="600" to="507" name="LINK26" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1729.71,-71.00 1628.59,-71.31" />
    <edge id="LINK27.1" from="508" to="601" name="LINK27" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.48,-214.39 1730.04,-214.36" />
    <edge id="-LINK27.1" from="601" to="508" name="LINK27" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1730.04,-214.36 1629.48,-214.39" />
    <edge id="J.4" from="511" to="620" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1029.32,423.21 998.63,457.31 1000.44,530.45" />
    <edge id="-J.4" from="620" to="511" name="J" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1000.44,530.45 998.63,457.31 1029.32,423.21" />
    <edge id="B.35" from="511" to="512" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1029.32,423.21 1068.63,423.68" />
    <edge id="-B.35" from="512" to="511" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1068.63,423.68 1029.32,423.21" />
    <edge id="B.36" from="511" to="522" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1029.32,423.21 981.96,453.85 708.76,451.36" />
    <edge id="-B.36" from="522" to="511" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="708.76,451.36 981.96,453.85 1029.32,423.21" />
    <edge id="B.37" from="512" to="513" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1068.63,423.68 1415.32,425.33" />
    <edge id="-B.37" from="513" to="512" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.32,425.33 1068.63,423.68" />
    <edge id="L.9" from="513" to="514" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.32,425.33 1416.85,326.75" />
    <edge id="-L.9" from="514" to="513" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1415.32,425.33" />
    <edge id="L.10" from="513" to="608" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.32,425.33 1415.34,522.73" />
    <edge id="-L.10" from="608" to="513" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.34,522.73 1415.32,425.33" />
    <edge id="L.11" from="514" to="515" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.85,326.75 1417.61,229.75" />
    <edge id="-L.11" from="515" to="514" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1417.61,229.75 1416.85,326.75" />
    <edge id="L.12" from="515" to="516" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1417.61,229.75 1419.11,144.51" />
    <edge id="-L.12" from="516" to="515" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1419.11,144.51 1417.61,229.75" />
    <edge id="B.38" from="519" to="524" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.54,449.75 212.77,449.62 194.18,446.02 176.36,439.84" />
    <edge id="-B.38" from="524" to="519" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="176.36,439.84 194.18,446.02 212.77,449.62 247.54,449.75" />
    <edge id="B.39" from="519" to="520" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.54,449.75 438.22,450.82" />
    <edge id="-B.39" from="520" to="519" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="438.22,450.82 247.54,449.75" />
    <edge id="LINK11.1" from="519" to="616" name="LINK11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.54,449.75 247.44,525.85" />
    <edge id="-LINK11.1" from="616" to="519" name="LINK11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.44,525.85 247.54,449.75" />
    <edge id="B.40" from="520" to="521" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="438.22,450.82 641.31,451.93" />
    <edge id="-B.40" from="521" to="520" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="641.31,451.93 438.22,450.82" />
    <edge id="LINK12.1" from="520" to="617" name="LINK12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="438.22,450.82 437.92,526.84" />
    <edge id="-LINK12.1" from="617" to="520" name="LINK12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.92,526.84 438.22,450.82" />
    <edge id="B.41" from="521" to="522" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="641.31,451.93 708.76,451.36" />
    <edge id="-B.41" from="522" to="521" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="708.76,451.36 641.31,451.93" />
    <edge id="LINK13.1" from="521" to="618" name="LINK13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="641.31,451.93 640.79,528.14" />
    <edge id="-LINK13.1" from="618" to="521" name="LINK13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.79,528.14 641.31,451.93" />
    <edge id="B.42" from="524" to="529" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="176.36,439.84 -24.47,438.39" />
    <edge id="-B.42" from="529" to="524" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.47,438.39 176.36,439.84" />
    <edge id="B.43" from="525" to="526" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-415.87,436.09 -295.17,436.66" />
    <edge id="-B.43" from="526" to="525" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-295.17,436.66 -415.87,436.09" />
    <edge id="B.44" from="525" to="532" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-415.87,436.09 -438.71,430.13 -465.05,415.65" />
    <edge id="-B.44" from="532" to="525" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-465.05,415.65 -438.71,430.13 -415.87,436.09" />
    <edge id="B.45" from="526" to="527" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-295.17,436.66 -202.02,437.07" />
    <edge id="-B.45" from="527" to="526" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-202.02,437.07 -295.17,436.66" />
    <edge id="B.46" from="527" to="529" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-202.02,437.07 -78.65,438.00 -24.47,438.39" />
    <edge id="-B.46" from="529" to="527" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.47,438.39 -78.65,438.00 -202.02,437.07" />
    <edge id="H.6" from="529" to="613" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.47,438.39 7.69,455.11 11.43,524.33" />
    <edge id="-H.6" from="613" to="529" name="H" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="11.43,524.33 7.69,455.11 -24.47,438.39" />
    <edge id="B.47" from="532" to="558" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-465.05,415.65 -474.60,414.11 -566.26,412.99" />
    <edge id="-B.47" from="558" to="532" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-566.26,412.99 -474.60,414.11 -465.05,415.65" />
    <edge id="B.48" from="533" to="534" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.13,406.57 -1234.08,408.42" />
    <edge id="-B.48" from="534" to="533" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.08,408.42 -1572.13,406.57" />
    <edge id="LINK56.6" from="533" to="571" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.13,406.57 -1652.20,405.96" />
    <edge id="-LINK56.6" from="571" to="533" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.20,405.96 -1572.13,406.57" />
    <edge id="LINK58.1" from="533" to="623" name="LINK58" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.13,406.57 -1572.56,506.39" />
    <edge id="-LINK58.1" from="623" to="533" name="LINK58" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.56,506.39 -1572.13,406.57" />
    <edge id="C.3" from="534" to="535" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.08,408.42 -1232.52,292.30" />
    <edge id="-C.3" from="535" to="534" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1234.08,408.42" />
    <edge id="B.49" from="534" to="545" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.08,408.42 -874.21,410.29" />
    <edge id="-B.49" from="545" to="534" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-874.21,410.29 -1234.08,408.42" />
    <edge id="C.4" from="534" to="625" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.08,408.42 -1234.66,508.11" />
    <edge id="-C.4" from="625" to="534" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.66,508.11 -1234.08,408.42" />
    <edge id="C.5" from="535" to="536" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.52,292.30 -1232.54,212.14" />
    <edge id="-C.5" from="536" to="535" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1232.52,292.30" />
    <edge id="C.6" from="536" to="537" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.54,212.14 -1232.56,121.28" />
    <edge id="-C.6" from="537" to="536" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.56,121.28 -1232.54,212.14" />
    <edge id="C.7" from="537" to="538" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.56,121.28 -1232.58,42.45" />
    <edge id="-C.7" from="538" to="537" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.58,42.45 -1232.56,121.28" />
    <edge id="C.8" from="538" to="539" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.58,42.45 -1231.93,-41.73" />
    <edge id="-C.8" from="539" to="538" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.93,-41.73 -1232.58,42.45" />
    <edge id="C.9" from="539" to="540" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.93,-41.73 -1232.05,-80.09" />
    <edge id="-C.9" from="540" to="539" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.05,-80.09 -1231.93,-41.73" />
    <edge id="C.10" from="540" to="542" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1232.05,-80.09 -1231.28,-118.55 -1231.44,-158.27" />
    <edge id="-C.10" from="542" to="540" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.44,-158.27 -1231.28,-118.55 -1232.05,-80.09" />
    <edge id="C.11" from="542" to="543" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.44,-158.27 -1230.63,-222.10" />
    <edge id="-C.11" from="543" to="542" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1230.63,-222.10 -1231.44,-158.27" />
    <edge id="C.12" from="543" to="544" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1230.63,-222.10 -1230.65,-308.95" />
    <edge id="-C.12" from="544" to="543" name="C" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1230.65,-308.95 -1230.63,-222.10" />
    <edge id="D.3" from="545" to="626" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-874.21,410.29 -874.60,483.05 -885.13,509.87" />
    <edge id="-D.3" from="626" to="545" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.13,509.87 -874.60,483.05 -874.21,410.29" />
    <edge id="D.4" from="545" to="546" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-874.21,410.29 -873.09,309.53" />
    <edge id="-D.4" from="546" to="545" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-873.09,309.53 -874.21,410.29" />
    <edge id="B.50" from="545" to="557" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-874.21,410.29 -621.54,411.62" />
    <edge id="-B.50" from="557" to="545" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-621.54,411.62 -874.21,410.29" />
    <edge id="D.5" from="546" to="548" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-873.09,309.53 -873.55,266.17 -873.11,218.58" />
    <edge id="-D.5" from="548" to="546" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-873.11,218.58 -873.55,266.17 -873.09,309.53" />
    <edge id="D.6" from="548" to="549" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-873.11,218.58 -872.64,172.15" />
    <edge id="-D.6" from="549" to="548" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.64,172.15 -873.11,218.58" />
    <edge id="D.7" from="549" to="550" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.64,172.15 -872.23,130.56" />
    <edge id="-D.7" from="550" to="549" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.23,130.56 -872.64,172.15" />
    <edge id="D.8" from="550" to="551" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.23,130.56 -872.25,25.01" />
    <edge id="-D.8" from="551" to="550" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.25,25.01 -872.23,130.56" />
    <edge id="D.9" from="551" to="552" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-872.25,25.01 -871.74,-72.76" />
    <edge id="-D.9" from="552" to="551" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-871.74,-72.76 -872.25,25.01" />
    <edge id="D.10" from="552" to="554" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-871.74,-72.76 -870.93,-115.96 -870.80,-152.81" />
    <edge id="-D.10" from="554" to="552" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.80,-152.81 -870.93,-115.96 -871.74,-72.76" />
    <edge id="D.11" from="554" to="555" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.80,-152.81 -870.95,-222.84" />
    <edge id="-D.11" from="555" to="554" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.95,-222.84 -870.80,-152.81" />
    <edge id="D.12" from="555" to="556" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.95,-222.84 -870.29,-304.35" />
    <edge id="-D.12" from="556" to="555" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-870.29,-304.35 -870.95,-222.84" />
    <edge id="B.51" from="557" to="558" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-621.54,411.62 -566.26,412.99" />
    <edge id="-B.51" from="558" to="557" name="B" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-566.26,412.99 -621.54,411.62" />
    <edge id="E.9" from="558" to="628" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-566.26,412.99 -577.84,463.42 -585.59,511.45" />
    <edge id="-E.9" from="628" to="558" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-585.59,511.45 -577.84,463.42 -566.26,412.99" />
    <edge id="A.1" from="559" to="560" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.31,-524.19 -1647.84,-423.87" />
    <edge id="-A.1" from="560" to="559" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.84,-423.87 -1647.31,-524.19" />
    <edge id="A.2" from="559" to="592" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.31,-524.19 -1470.45,-523.21" />
    <edge id="-A.2" from="592" to="559" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1470.45,-523.21 -1647.31,-524.19" />
    <edge id="N10.1" from="559" to="hp26" name="N10" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.31,-524.19 -1647.09,-570.46 -1646.83,-600.53 -1646.92,-625.99" />
    <edge id="-N10.1" from="676" to="hp26" name="N10" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.26,-716.00 -1646.92,-625.99" />
    <edge id="A.3" from="560" to="561" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1647.84,-423.87 -1648.62,-272.74" />
    <edge id="-A.3" from="561" to="560" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1648.62,-272.74 -1647.84,-423.87" />
    <edge id="A.4" from="561" to="562" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1648.62,-272.74 -1650.57,-139.81" />
    <edge id="-A.4" from="562" to="561" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1650.57,-139.81 -1648.62,-272.74" />
    <edge id="A.5" from="562" to="563" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1650.57,-139.81 -1649.83,-80.67" />
    <edge id="-A.5" from="563" to="562" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1650.57,-139.81" />
    <edge id="A.6" from="563" to="564" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1649.83,-80.67 -1649.85,4.49" />
    <edge id="-A.6" from="564" to="563" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1649.85,4.49 -1649.83,-80.67" />
    <edge id="A.7" from="564" to="565" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1649.85,4.49 -1650.71,72.27" />
    <edge id="-A.7" from="565" to="564" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1650.71,72.27 -1649.85,4.49" />
    <edge id="A.8" from="565" to="566" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1650.71,72.27 -1651.16,97.35" />
    <edge id="-A.8" from="566" to="565" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.16,97.35 -1650.71,72.27" />
    <edge id="A.9" from="566" to="567" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.16,97.35 -1651.04,163.50" />
    <edge id="-A.9" from="567" to="566" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.04,163.50 -1651.16,97.35" />
    <edge id="A.10" from="567" to="568" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.04,163.50 -1651.84,215.56" />
    <edge id="-A.10" from="568" to="567" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.84,215.56 -1651.04,163.50" />
    <edge id="A.11" from="568" to="569" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.84,215.56 -1652.46,249.67" />
    <edge id="-A.11" from="569" to="568" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.46,249.67 -1651.84,215.56" />
    <edge id="A.12" from="569" to="570" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.46,249.67 -1652.44,314.47" />
    <edge id="-A.12" from="570" to="569" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.44,314.47 -1652.46,249.67" />
    <edge id="A.13" from="570" to="571" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.44,314.47 -1652.20,405.96" />
    <edge id="-A.13" from="571" to="570" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.20,405.96 -1652.44,314.47" />
    <edge id="LINK56.7" from="571" to="572" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.20,405.96 -1845.30,402.99" />
    <edge id="-LINK56.7" from="572" to="571" name="LINK56" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1845.30,402.99 -1652.20,405.96" />
    <edge id="A.14" from="571" to="622" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.20,405.96 -1652.67,505.74" />
    <edge id="-A.14" from="622" to="571" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.67,505.74 -1652.20,405.96" />
    <edge id="A.15" from="573" to="574" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.52,-505.85 1576.41,-506.78" />
    <edge id="-A.15" from="574" to="573" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.41,-506.78 1731.52,-505.85" />
    <edge id="A.16" from="573" to="594" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.52,-505.85 1731.44,-390.43" />
    <edge id="-A.16" from="594" to="573" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.44,-390.43 1731.52,-505.85" />
    <edge id="N2E.1" from="573" to="hp17" name="N2E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.52,-505.85 1731.81,-555.68 1732.14,-583.27 1732.23,-607.76" />
    <edge id="-N2E.1" from="687" to="hp17" name="N2E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1732.57,-697.76 1732.23,-607.76" />
    <edge id="LINK29.2" from="574" to="633" name="LINK29" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.41,-506.78 1576.49,-555.91 1576.50,-581.81" />
    <edge id="-LINK29.2" from="633" to="574" name="LINK29" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.50,-581.81 1576.49,-555.91 1576.41,-506.78" />
    <edge id="A.17" from="574" to="576" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.41,-506.78 1420.01,-507.72" />
    <edge id="-A.17" from="576" to="574" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.01,-507.72 1576.41,-506.78" />
    <edge id="L.13" from="576" to="639" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.01,-507.72 1420.31,-559.32 1420.48,-584.97" />
    <edge id="-L.13" from="639" to="576" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.48,-584.97 1420.31,-559.32 1420.01,-507.72" />
    <edge id="A.18" from="576" to="578" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.01,-507.72 1072.39,-509.90" />
    <edge id="-A.18" from="578" to="576" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1072.39,-509.90 1420.01,-507.72" />
    <edge id="A.19" from="578" to="579" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1072.39,-509.90 985.41,-510.22" />
    <edge id="-A.19" from="579" to="578" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="985.41,-510.22 1072.39,-509.90" />
    <edge id="A.20" from="579" to="580" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="985.41,-510.22 874.17,-510.56" />
    <edge id="-A.20" from="580" to="579" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="874.17,-510.56 985.41,-510.22" />
    <edge id="N4E.1" from="579" to="hp20" name="N4E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="985.41,-510.22 971.92,-552.69 918.45,-612.15" />
    <edge id="-N4E.1" from="684" to="hp20" name="N4E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="837.13,-702.59 918.45,-612.15" />
    <edge id="A.21" from="580" to="581" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="874.17,-510.56 712.82,-511.72" />
    <edge id="-A.21" from="581" to="580" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.82,-511.72 874.17,-510.56" />
    <edge id="A.22" from="581" to="582" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="712.82,-511.72 492.40,-512.60" />
    <edge id="-A.22" from="582" to="581" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="492.40,-512.60 712.82,-511.72" />
    <edge id="A.23" from="582" to="583" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="492.40,-512.60 365.99,-513.74" />
    <edge id="-A.23" from="583" to="582" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="365.99,-513.74 492.40,-512.60" />
    <edge id="A.24" from="583" to="584" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="365.99,-513.74 314.04,-513.97" />
    <edge id="-A.24" from="584" to="583" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="314.04,-513.97 365.99,-513.74" />
    <edge id="A.25" from="584" to="585" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="314.04,-513.97 223.74,-514.33" />
    <edge id="-A.25" from="585" to="584" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.74,-514.33 314.04,-513.97" />
    <edge id="N5E.1" from="584" to="hp21" name="N5E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="314.04,-513.97 313.15,-559.38 273.75,-610.86 274.04,-615.63" />
    <edge id="-N5E.1" from="683" to="hp21" name="N5E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="279.53,-705.60 274.04,-615.63" />
    <edge id="A.26" from="585" to="586" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="223.74,-514.33 100.68,-514.99" />
    <edge id="-A.26" from="586" to="585" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="100.68,-514.99 223.74,-514.33" />
    <edge id="A.27" from="586" to="587" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="100.68,-514.99 -223.96,-516.65" />
    <edge id="-A.27" from="587" to="586" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-223.96,-516.65 100.68,-514.99" />
    <edge id="R.4" from="586" to="646" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="100.68,-514.99 123.85,-560.67" />
    <edge id="-R.4" from="646" to="586" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="123.85,-560.67 100.68,-514.99" />
    <edge id="A.28" from="587" to="588" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-223.96,-516.65 -530.74,-518.28" />
    <edge id="-A.28" from="588" to="587" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.74,-518.28 -223.96,-516.65" />
    <edge id="A.29" from="588" to="589" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.74,-518.28 -869.26,-520.06" />
    <edge id="-A.29" from="589" to="588" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.26,-520.06 -530.74,-518.28" />
    <edge id="E.10" from="588" to="651" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.74,-518.28 -530.51,-564.19" />
    <edge id="-E.10" from="651" to="588" name="E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.51,-564.19 -530.74,-518.28" />
    <edge id="A.30" from="589" to="590" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-869.26,-520.06 -971.49,-520.58" />
    <edge id="-A.30" from="590" to="589" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-971.49,-520.58 -869.26,-520.06" />
    <edge id="A.31" from="590" to="591" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-971.49,-520.58 -1229.23,-521.87" />
    <edge id="-A.31" from="591" to="590" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.23,-521.87 -971.49,-520.58" />
    <edge id="S7.2" from="590" to="656" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-971.49,-520.58 -970.56,-568.88" />
    <edge id="-S7.2" from="656" to="590" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-970.56,-568.88 -971.49,-520.58" />
    <edge id="A.32" from="591" to="592" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1229.23,-521.87 -1470.45,-523.21" />
    <edge id="-A.32" from="592" to="591" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1470.45,-523.21 -1229.23,-521.87" />
    <edge id="LINK51.2" from="592" to="657" name="LINK51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1470.45,-523.21 -1470.21,-571.41 -1469.98,-599.50" />
    <edge id="-LINK51.2" from="657" to="592" name="LINK51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1469.98,-599.50 -1470.21,-571.41 -1470.45,-523.21" />
    <edge id="A.33" from="594" to="597" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1731.44,-390.43 1731.41,-352.04 1738.63,-314.69 1738.24,-286.78" />
    <edge id="-A.33" from="597" to="594" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1738.24,-286.78 1738.63,-314.69 1731.41,-352.04 1731.44,-390.43" />
    <edge id="A.34" from="597" to="601" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1738.24,-286.78 1738.35,-258.80 1729.82,-221.20 1730.04,-214.36" />
    <edge id="-A.34" from="601" to="597" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1730.04,-214.36 1729.82,-221.20 1738.35,-258.80 1738.24,-286.78" />
    <edge id="A.35" from="600" to="603" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1729.71,-71.00 1729.22,5.20 1737.75,27.07" />
    <edge id="-A.35" from="603" to="600" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1737.75,27.07 1729.22,5.20 1729.71,-71.00" />
    <edge id="A.36" from="600" to="601" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1729.71,-71.00 1730.04,-214.36" />
    <edge id="-A.36" from="601" to="600" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1730.04,-214.36 1729.71,-71.00" />
    <edge id="A.37" from="602" to="603" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1742.64,40.49 1737.75,27.07" />
    <edge id="-A.37" from="603" to="602" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1737.75,27.07 1742.64,40.49" />
    <edge id="A.38" from="602" to="606" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1742.64,40.49 1741.93,174.50" />
    <edge id="-A.38" from="606" to="602" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1741.93,174.50 1742.64,40.49" />
    <edge id="A3.1" from="604" to="hp3" name="A3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.00,524.66 1749.32,526.49 1783.71,553.06 1799.10,568.78 1839.09,598.80 1858.20,621.93 1858.07,628.16" />
    <edge id="-A3.1" from="747" to="hp3" name="A3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1838.34,718.04 1856.93,684.77 1858.07,628.16" />
    <edge id="A.39" from="604" to="605" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.00,524.66 1740.85,368.76" />
    <edge id="-A.39" from="605" to="604" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.85,368.76 1740.00,524.66" />
    <edge id="A.40" from="604" to="609" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.00,524.66 1626.27,523.82" />
    <edge id="-A.40" from="609" to="604" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.27,523.82 1740.00,524.66" />
    <edge id="A.41" from="605" to="606" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.85,368.76 1741.93,174.50" />
    <edge id="-A.41" from="606" to="605" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1741.93,174.50 1740.85,368.76" />
    <edge id="LINK21.3" from="605" to="692" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1740.85,368.76 1859.15,369.95" />
    <edge id="-LINK21.3" from="692" to="605" name="LINK21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.15,369.95 1740.85,368.76" />
    <edge id="A.42" from="607" to="608" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1278.95,521.71 1415.34,522.73" />
    <edge id="-A.42" from="608" to="607" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.34,522.73 1278.95,521.71" />
    <edge id="A.43" from="607" to="620" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1278.95,521.71 1248.64,528.10 1210.80,531.64 1000.44,530.45" />
    <edge id="-A.43" from="620" to="607" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1000.44,530.45 1210.80,531.64 1248.64,528.10 1278.95,521.71" />
    <edge id="A5.1" from="607" to="hp5" name="A5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1278.95,521.71 1291.55,534.02 1297.80,565.96 1295.65,582.41 1282.37,598.42 1227.49,624.49" />
    <edge id="-A5.1" from="745" to="hp5" name="A5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1025.38,713.32 1149.80,661.40 1227.49,624.49" />
    <edge id="A.44" from="608" to="609" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1415.34,522.73 1626.27,523.82" />
    <edge id="-A.44" from="609" to="608" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.27,523.82 1415.34,522.73" />
    <edge id="A4.1" from="609" to="hp4" name="A4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1626.27,523.82 1623.66,571.20 1591.08,626.61" />
    <edge id="-A4.1" from="746" to="hp4" name="A4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1536.01,716.29 1588.07,631.73 1591.08,626.61" />
    <edge id="A.45" from="613" to="621" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="11.43,524.33 -495.23,521.42 -540.48,511.63" />
    <edge id="-A.45" from="621" to="613" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-540.48,511.63 -495.23,521.42 11.43,524.33" />
    <edge id="A.46" from="613" to="614" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="11.43,524.33 27.92,524.40" />
    <edge id="-A.46" from="614" to="613" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="27.92,524.40 11.43,524.33" />
    <edge id="A.47" from="614" to="615" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="27.92,524.40 67.69,524.40" />
    <edge id="-A.47" from="615" to="614" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="67.69,524.40 27.92,524.40" />
    <edge id="A9W.1" from="614" to="hp10" name="A9W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="27.92,524.40 24.48,564.18 -12.72,617.28" />
    <edge id="-A9W.1" from="740" to="hp10" name="A9W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-63.59,706.99 -35.66,650.04 -12.72,617.28" />
    <edge id="A.48" from="615" to="616" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="67.69,524.40 247.44,525.85" />
    <edge id="-A.48" from="616" to="615" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.44,525.85 67.69,524.40" />
    <edge id="A9E.1" from="615" to="hp9" name="A9E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="67.69,524.40 69.51,563.90 117.00,618.04" />
    <edge id="-A9E.1" from="741" to="hp9" name="A9E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="237.95,708.74 182.95,681.60 143.33,648.05 117.00,618.04" />
    <edge id="A.49" from="616" to="617" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="247.44,525.85 437.92,526.84" />
    <edge id="-A.49" from="617" to="616" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.92,526.84 247.44,525.85" />
    <edge id="A.50" from="617" to="618" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.92,526.84 640.79,528.14" />
    <edge id="-A.50" from="618" to="617" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.79,528.14 437.92,526.84" />
    <edge id="A8.1" from="617" to="hp8" name="A8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.92,526.84 437.62,563.48 437.49,619.90" />
    <edge id="-A8.1" from="742" to="hp8" name="A8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="439.37,709.91 437.45,636.02 437.49,619.90" />
    <edge id="A.51" from="618" to="619" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.79,528.14 911.46,529.95" />
    <edge id="-A.51" from="619" to="618" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="911.46,529.95 640.79,528.14" />
    <edge id="LINK13.2" from="618" to="711" name="LINK13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.79,528.14 640.53,566.57" />
    <edge id="-LINK13.2" from="711" to="618" name="LINK13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.53,566.57 640.79,528.14" />
    <edge id="A.52" from="619" to="620" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="911.46,529.95 1000.44,530.45" />
    <edge id="-A.52" from="620" to="619" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1000.44,530.45 911.46,529.95" />
    <edge id="A6.1" from="619" to="hp6" name="A6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="911.46,529.95 911.69,566.77 911.22,581.10 883.39,622.49" />
    <edge id="-A6.1" from="744" to="hp6" name="A6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="849.72,712.30 882.94,623.15 883.39,622.49" />
    <edge id="A.53" from="621" to="628" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-540.48,511.63 -585.59,511.45" />
    <edge id="-A.53" from="628" to="621" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-585.59,511.45 -540.48,511.63" />
    <edge id="A10E.1" from="621" to="hp11" name="A10E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-540.48,511.63 -540.77,555.09 -525.58,595.28 -488.22,614.52" />
    <edge id="-A10E.1" from="739" to="hp11" name="A10E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-270.55,705.78 -406.82,656.43 -488.22,614.52" />
    <edge id="A.54" from="622" to="623" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1652.67,505.74 -1572.56,506.39" />
    <edge id="-A.54" from="623" to="622" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.56,506.39 -1652.67,505.74" />
    <edge id="A.55" from="623" to="624" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1572.56,506.39 -1427.15,507.21" />
    <edge id="-A.55" from="624" to="623" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1427.15,507.21 -1572.56,506.39" />
    <edge id="A.56" from="624" to="625" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1427.15,507.21 -1234.66,508.11" />
    <edge id="-A.56" from="625" to="624" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.66,508.11 -1427.15,507.21" />
    <edge id="LINK60.1" from="624" to="726" name="LINK60" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1427.15,507.21 -1426.81,558.80 -1426.90,588.78" />
    <edge id="-LINK60.1" from="726" to="624" name="LINK60" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1426.90,588.78 -1426.81,558.80 -1427.15,507.21" />
    <edge id="A.57" from="625" to="626" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.66,508.11 -885.13,509.87" />
    <edge id="-A.57" from="626" to="625" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.13,509.87 -1234.66,508.11" />
    <edge id="D.13" from="626" to="724" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.13,509.87 -897.09,540.35 -897.50,561.96 -897.61,587.37" />
    <edge id="-D.13" from="724" to="626" name="D" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-897.61,587.37 -897.50,561.96 -897.09,540.35 -885.13,509.87" />
    <edge id="A.58" from="626" to="627" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.13,509.87 -637.31,511.13" />
    <edge id="-A.58" from="627" to="626" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-637.31,511.13 -885.13,509.87" />
    <edge id="A.59" from="627" to="628" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-637.31,511.13 -585.59,511.45" />
    <edge id="-A.59" from="628" to="627" name="A" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-585.59,511.45 -637.31,511.13" />
    <edge id="A10W.1" from="627" to="hp12" name="A10W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-637.31,511.13 -642.39,556.65 -681.52,613.39" />
    <edge id="-A10W.1" from="738" to="hp12" name="A10W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-721.99,703.16 -688.33,623.26 -681.52,613.39" />
    <edge id="N1.1" from="629" to="hp16" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1849.39,-580.38 1849.47,-607.12" />
    <edge id="-N1.1" from="674" to="hp16" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1849.81,-697.12 1849.65,-665.91 1849.47,-607.12" />
    <edge id="N2W.1" from="633" to="hp18" name="N2W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.50,-581.81 1576.60,-608.60" />
    <edge id="-N2W.1" from="686" to="hp18" name="N2W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1564.51,-698.66 1576.75,-650.81 1576.60,-608.60" />
    <edge id="N3.1" from="639" to="hp19" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.48,-584.97 1420.57,-609.44" />
    <edge id="-N3.1" from="685" to="hp19" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1416.07,-699.46 1420.73,-648.19 1420.57,-609.44" />
    <edge id="S4W.1" from="641" to="hp29" name="S4W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="703.20,-853.21 756.72,-793.02" />
    <edge id="-S4W.1" from="684" to="hp29" name="S4W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="837.13,-702.59 756.72,-793.02" />
    <edge id="S5W.1" from="643" to="hp30" name="S5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="320.23,-850.10 283.36,-795.58" />
    <edge id="-S5W.1" from="682" to="hp30" name="S5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="222.71,-705.91 283.36,-795.58" />
    <edge id="N5W.1" from="646" to="hp22" name="N5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="123.85,-560.67 156.83,-614.50 157.22,-616.26" />
    <edge id="-N5W.1" from="681" to="hp22" name="N5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="177.38,-706.15 157.22,-616.26" />
    <edge id="N6.1" from="651" to="hp23" name="N6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-530.51,-564.19 -528.81,-593.65 -518.18,-609.68 -496.59,-619.79" />
    <edge id="-N6.1" from="679" to="hp23" name="N6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.94,-708.48 -385.42,-671.83 -496.59,-619.79" />
    <edge id="N7.1" from="656" to="hp24" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-970.56,-568.88 -970.20,-622.34" />
    <edge id="-N7.1" from="678" to="hp24" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-969.61,-712.34 -970.20,-622.34" />
    <edge id="N8.1" from="657" to="hp25" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1469.98,-599.50 -1469.70,-625.04" />
    <edge id="-N8.1" from="677" to="hp25" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1468.70,-715.03 -1469.70,-625.04" />
    <edge id="S11.1" from="661" to="hp33" name="S11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1820.85,-900.16 -1833.19,-875.88 -1841.62,-845.44 -1843.70,-818.26 -1843.79,-807.06" />
    <edge id="-S11.1" from="thr09R" to="hp33" name="S11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1804.49,-716.85 -1840.41,-745.16 -1844.14,-763.01 -1843.79,-807.06" />
    <edge id="N11.1" from="668" to="hp27" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1860.98,-598.28 -1868.12,-619.26 -1869.70,-627.20" />
    <edge id="-N11.1" from="thr09R" to="hp27" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1804.49,-716.85 -1854.49,-691.84 -1868.74,-665.92 -1871.76,-637.58 -1869.70,-627.20" />
    <edge id="A1.1" from="688" to="hp1" name="A1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1975.21,572.18 1970.18,594.22 1936.92,628.62" />
    <edge id="-A1.1" from="734" to="hp1" name="A1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1893.22,718.36 1899.36,667.46 1936.92,628.62" />
    <edge id="LINK22.2" from="691" to="692" name="LINK22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1858.53,524.63 1859.15,369.95" />
    <edge id="-LINK22.2" from="692" to="691" name="LINK22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1859.15,369.95 1858.53,524.63" />
    <edge id="A2.1" from="691" to="hp2" name="A2" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1858.53,524.63 1858.04,569.86 1865.27,618.23 1870.44,628.23" />
    <edge id="-A2.1" from="748" to="hp2" name="A2" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1858.87,718.16 1888.62,663.43 1870.44,628.23" />
    <edge id="A7.1" from="711" to="hp7" name="A7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.53,566.57 640.89,621.08" />
    <edge id="-A7.1" from="743" to="hp7" name="A7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="641.49,711.09 640.89,621.08" />
    <edge id="A11.1" from="724" to="hp13" name="A11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-897.61,587.37 -897.51,612.14" />
    <edge id="-A11.1" from="737" to="hp13" name="A11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.71,702.21 -897.41,638.24 -897.51,612.14" />
    <edge id="A12.1" from="726" to="hp14" name="A12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1426.90,588.78 -1427.16,609.06" />
    <edge id="-A12.1" from="736" to="hp14" name="A12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1428.28,699.05 -1427.16,609.06" />
    <edge id="A13.1" from="728" to="hp15" name="A13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2045.88,582.72 -2047.14,605.45" />
    <edge id="-A13.1" from="thr09L" to="hp15" name="A13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1990.17,695.79 -2034.61,668.06 -2045.24,643.09 -2047.91,619.26 -2047.14,605.45" />
    <edge id="RWY09L.1" from="thr09L" to="733" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1990.17,695.79 -1985.28,695.81" />
    <edge id="RWY27R.1" from="733" to="thr09L" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1985.28,695.81 -1990.17,695.79" />
    <edge id="RWY09L.2" from="733" to="735" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1985.28,695.81 -1965.75,695.93" />
    <edge id="RWY27R.2" from="735" to="733" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1965.75,695.93 -1985.28,695.81" />
    <edge id="RWY09L.3" from="735" to="736" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1965.75,695.93 -1428.28,699.05" />
    <edge id="RWY27R.3" from="736" to="735" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1428.28,699.05 -1965.75,695.93" />
    <edge id="RWY09L.4" from="736" to="737" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1428.28,699.05 -885.71,702.21" />
    <edge id="RWY27R.4" from="737" to="736" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-885.71,702.21 -1428.28,699.05" />
    <edge id="RWY09L.5" from="737" to="738" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-885.71,702.21 -721.99,703.16" />
    <edge id="RWY27R.5" from="738" to="737" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-721.99,703.16 -885.71,702.21" />
    <edge id="RWY09L.6" from="738" to="739" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-721.99,703.16 -270.55,705.78" />
    <edge id="RWY27R.6" from="739" to="738" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-270.55,705.78 -721.99,703.16" />
    <edge id="RWY09L.7" from="739" to="740" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-270.55,705.78 -63.59,706.99" />
    <edge id="RWY27R.7" from="740" to="739" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-63.59,706.99 -270.55,705.78" />
    <edge id="RWY09L.8" from="740" to="741" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-63.59,706.99 237.95,708.74" />
    <edge id="RWY27R.8" from="741" to="740" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="237.95,708.74 -63.59,706.99" />
    <edge id="RWY09L.9" from="741" to="742" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="237.95,708.74 439.37,709.91" />
    <edge id="RWY27R.9" from="742" to="741" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="439.37,709.91 237.95,708.74" />
    <edge id="RWY09L.10" from="742" to="743" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="439.37,709.91 641.49,711.09" />
    <edge id="RWY27R.10" from="743" to="742" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="641.49,711.09 439.37,709.91" />
    <edge id="RWY09L.11" from="743" to="744" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="641.49,711.09 849.72,712.30" />
    <edge id="RWY27R.11" from="744" to="743" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="849.72,712.30 641.49,711.09" />
    <edge id="RWY09L.12" from="744" to="745" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="849.72,712.30 1025.38,713.32" />
    <edge id="RWY27R.12" from="745" to="744" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1025.38,713.32 849.72,712.30" />
    <edge id="RWY09L.13" from="745" to="746" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1025.38,713.32 1536.01,716.29" />
    <edge id="RWY27R.13" from="746" to="745" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1536.01,716.29 1025.38,713.32" />
    <edge id="RWY09L.14" from="746" to="747" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1536.01,716.29 1838.34,718.04" />
    <edge id="RWY27R.14" from="747" to="746" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1838.34,718.04 1536.01,716.29" />
    <edge id="RWY09L.15" from="747" to="748" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1838.34,718.04 1858.87,718.16" />
    <edge id="RWY27R.15" from="748" to="747" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1858.87,718.16 1838.34,718.04" />
    <edge id="RWY09L.16" from="748" to="734" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1858.87,718.16 1893.22,718.36" />
    <edge id="RWY27R.16" from="734" to="748" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1893.22,718.36 1858.87,718.16" />
    <edge id="RWY09L.17" from="734" to="thr27R" name="09L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1893.22,718.36 1925.76,718.55" />
    <edge id="RWY27R.17" from="thr27R" to="734" name="27R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1925.76,718.55 1893.22,718.36" />
    <edge id="RWY09R.1" from="thr09R" to="675" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1804.49,-716.85 -1783.80,-716.73" />
    <edge id="RWY27L.1" from="675" to="thr09R" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1783.80,-716.73 -1804.49,-716.85" />
    <edge id="RWY09R.2" from="675" to="676" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1783.80,-716.73 -1647.26,-716.00" />
    <edge id="RWY27L.2" from="676" to="675" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1647.26,-716.00 -1783.80,-716.73" />
    <edge id="RWY09R.3" from="676" to="677" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1647.26,-716.00 -1468.70,-715.03" />
    <edge id="RWY27L.3" from="677" to="676" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1468.70,-715.03 -1647.26,-716.00" />
    <edge id="RWY09R.4" from="677" to="678" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1468.70,-715.03 -969.61,-712.34" />
    <edge id="RWY27L.4" from="678" to="677" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-969.61,-712.34 -1468.70,-715.03" />
    <edge id="RWY09R.5" from="678" to="679" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-969.61,-712.34 -254.94,-708.48" />
    <edge id="RWY27L.5" from="679" to="678" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-254.94,-708.48 -969.61,-712.34" />
    <edge id="RWY09R.6" from="679" to="680" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-254.94,-708.48 -191.97,-708.14" />
    <edge id="RWY27L.6" from="680" to="679" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-191.97,-708.14 -254.94,-708.48" />
    <edge id="RWY09R.7" from="680" to="681" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-191.97,-708.14 177.38,-706.15" />
    <edge id="RWY27L.7" from="681" to="680" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="177.38,-706.15 -191.97,-708.14" />
    <edge id="RWY09R.8" from="681" to="682" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="177.38,-706.15 222.71,-705.91" />
    <edge id="RWY27L.8" from="682" to="681" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="222.71,-705.91 177.38,-706.15" />
    <edge id="RWY09R.9" from="682" to="683" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="222.71,-705.91 279.53,-705.60" />
    <edge id="RWY27L.9" from="683" to="682" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="279.53,-705.60 222.71,-705.91" />
    <edge id="RWY09R.10" from="683" to="684" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="279.53,-705.60 837.13,-702.59" />
    <edge id="RWY27L.10" from="684" to="683" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="837.13,-702.59 279.53,-705.60" />
    <edge id="RWY09R.11" from="684" to="685" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="837.13,-702.59 1416.07,-699.46" />
    <edge id="RWY27L.11" from="685" to="684" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1416.07,-699.46 837.13,-702.59" />
    <edge id="RWY09R.12" from="685" to="686" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1416.07,-699.46 1564.51,-698.66" />
    <edge id="RWY27L.12" from="686" to="685" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1564.51,-698.66 1416.07,-699.46" />
    <edge id="RWY09R.13" from="686" to="687" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1564.51,-698.66 1732.57,-697.76" />
    <edge id="RWY27L.13" from="687" to="686" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1732.57,-697.76 1564.51,-698.66" />
    <edge id="RWY09R.14" from="687" to="674" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1732.57,-697.76 1849.81,-697.12" />
    <edge id="RWY27L.14" from="674" to="687" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1849.81,-697.12 1732.57,-697.76" />
    <edge id="RWY09R.15" from="674" to="thr27L" name="09R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1849.81,-697.12 1869.52,-697.02" />
    <edge id="RWY27L.15" from="thr27L" to="674" name="27L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1869.52,-697.02 1849.81,-697.12" />
    <edge id="-A1.1h" from="hp1" to="688" name="A1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1936.92,628.62 1970.18,594.22 1975.21,572.18" />
    <edge id="A1.1h" from="hp1" to="734" name="A1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1936.92,628.62 1899.36,667.46 1893.22,718.36" />
    <edge id="-A2.1h" from="hp2" to="691" name="A2" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1870.44,628.23 1865.27,618.23 1858.04,569.86 1858.53,524.63" />
    <edge id="A2.1h" from="hp2" to="748" name="A2" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1870.44,628.23 1888.62,663.43 1858.87,718.16" />
    <edge id="-A3.1h" from="hp3" to="604" name="A3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1858.07,628.16 1858.20,621.93 1839.09,598.80 1799.10,568.78 1783.71,553.06 1749.32,526.49 1740.00,524.66" />
    <edge id="A3.1h" from="hp3" to="747" name="A3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1858.07,628.16 1856.93,684.77 1838.34,718.04" />
    <edge id="-A4.1h" from="hp4" to="609" name="A4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.08,626.61 1623.66,571.20 1626.27,523.82" />
    <edge id="A4.1h" from="hp4" to="746" name="A4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1591.08,626.61 1588.07,631.73 1536.01,716.29" />
    <edge id="-A5.1h" from="hp5" to="607" name="A5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1227.49,624.49 1282.37,598.42 1295.65,582.41 1297.80,565.96 1291.55,534.02 1278.95,521.71" />
    <edge id="A5.1h" from="hp5" to="745" name="A5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1227.49,624.49 1149.80,661.40 1025.38,713.32" />
    <edge id="-A6.1h" from="hp6" to="619" name="A6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="883.39,622.49 911.22,581.10 911.69,566.77 911.46,529.95" />
    <edge id="A6.1h" from="hp6" to="744" name="A6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="883.39,622.49 882.94,623.15 849.72,712.30" />
    <edge id="-A7.1h" from="hp7" to="711" name="A7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.89,621.08 640.53,566.57" />
    <edge id="A7.1h" from="hp7" to="743" name="A7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="640.89,621.08 641.49,711.09" />
    <edge id="-A8.1h" from="hp8" to="617" name="A8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.49,619.90 437.62,563.48 437.92,526.84" />
    <edge id="A8.1h" from="hp8" to="742" name="A8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="437.49,619.90 437.45,636.02 439.37,709.91" />
    <edge id="-A9E.1h" from="hp9" to="615" name="A9E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="117.00,618.04 69.51,563.90 67.69,524.40" />
    <edge id="A9E.1h" from="hp9" to="741" name="A9E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="117.00,618.04 143.33,648.05 182.95,681.60 237.95,708.74" />
    <edge id="-A9W.1h" from="hp10" to="614" name="A9W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-12.72,617.28 24.48,564.18 27.92,524.40" />
    <edge id="A9W.1h" from="hp10" to="740" name="A9W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-12.72,617.28 -35.66,650.04 -63.59,706.99" />
    <edge id="-A10E.1h" from="hp11" to="621" name="A10E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-488.22,614.52 -525.58,595.28 -540.77,555.09 -540.48,511.63" />
    <edge id="A10E.1h" from="hp11" to="739" name="A10E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-488.22,614.52 -406.82,656.43 -270.55,705.78" />
    <edge id="-A10W.1h" from="hp12" to="627" name="A10W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-681.52,613.39 -642.39,556.65 -637.31,511.13" />
    <edge id="A10W.1h" from="hp12" to="738" name="A10W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-681.52,613.39 -688.33,623.26 -721.99,703.16" />
    <edge id="-A11.1h" from="hp13" to="724" name="A11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-897.51,612.14 -897.61,587.37" />
    <edge id="A11.1h" from="hp13" to="737" name="A11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-897.51,612.14 -897.41,638.24 -885.71,702.21" />
    <edge id="-A12.1h" from="hp14" to="726" name="A12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1427.16,609.06 -1426.90,588.78" />
    <edge id="A12.1h" from="hp14" to="736" name="A12" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1427.16,609.06 -1428.28,699.05" />
    <edge id="-A13.1h" from="hp15" to="728" name="A13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2047.14,605.45 -2045.88,582.72" />
    <edge id="A13.1h" from="hp15" to="thr09L" name="A13" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2047.14,605.45 -2047.91,619.26 -2045.24,643.09 -2034.61,668.06 -1990.17,695.79" />
    <edge id="-N1.1h" from="hp16" to="629" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1849.47,-607.12 1849.39,-580.38" />
    <edge id="N1.1h" from="hp16" to="674" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1849.47,-607.12 1849.65,-665.91 1849.81,-697.12" />
    <edge id="-N2E.1h" from="hp17" to="573" name="N2E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1732.23,-607.76 1732.14,-583.27 1731.81,-555.68 1731.52,-505.85" />
    <edge id="N2E.1h" from="hp17" to="687" name="N2E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1732.23,-607.76 1732.57,-697.76" />
    <edge id="-N2W.1h" from="hp18" to="633" name="N2W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.60,-608.60 1576.50,-581.81" />
    <edge id="N2W.1h" from="hp18" to="686" name="N2W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1576.60,-608.60 1576.75,-650.81 1564.51,-698.66" />
    <edge id="-N3.1h" from="hp19" to="639" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.57,-609.44 1420.48,-584.97" />
    <edge id="N3.1h" from="hp19" to="685" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.57,-609.44 1420.73,-648.19 1416.07,-699.46" />
    <edge id="-N4E.1h" from="hp20" to="579" name="N4E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="918.45,-612.15 971.92,-552.69 985.41,-510.22" />
    <edge id="N4E.1h" from="hp20" to="684" name="N4E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="918.45,-612.15 837.13,-702.59" />
    <edge id="-N5E.1h" from="hp21" to="584" name="N5E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="274.04,-615.63 273.75,-610.86 313.15,-559.38 314.04,-513.97" />
    <edge id="N5E.1h" from="hp21" to="683" name="N5E" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="274.04,-615.63 279.53,-705.60" />
    <edge id="-N5W.1h" from="hp22" to="646" name="N5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="157.22,-616.26 156.83,-614.50 123.85,-560.67" />
    <edge id="N5W.1h" from="hp22" to="681" name="N5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="157.22,-616.26 177.38,-706.15" />
    <edge id="-N6.1h" from="hp23" to="651" name="N6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-496.59,-619.79 -518.18,-609.68 -528.81,-593.65 -530.51,-564.19" />
    <edge id="N6.1h" from="hp23" to="679" name="N6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-496.59,-619.79 -385.42,-671.83 -254.94,-708.48" />
    <edge id="-N7.1h" from="hp24" to="656" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-970.20,-622.34 -970.56,-568.88" />
    <edge id="N7.1h" from="hp24" to="678" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-970.20,-622.34 -969.61,-712.34" />
    <edge id="-N8.1h" from="hp25" to="657" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1469.70,-625.04 -1469.98,-599.50" />
    <edge id="N8.1h" from="hp25" to="677" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1469.70,-625.04 -1468.70,-715.03" />
    <edge id="-N10.1h" from="hp26" to="559" name="N10" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1646.92,-625.99 -1646.83,-600.53 -1647.09,-570.46 -1647.31,-524.19" />
    <edge id="N10.1h" from="hp26" to="676" name="N10" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1646.92,-625.99 -1647.26,-716.00" />
    <edge id="-N11.1h" from="hp27" to="668" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1869.70,-627.20 -1868.12,-619.26 -1860.98,-598.28" />
    <edge id="N11.1h" from="hp27" to="thr09R" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1869.70,-627.20 -1871.76,-637.58 -1868.74,-665.92 -1854.49,-691.84 -1804.49,-716.85" />
    <edge id="-S3.1h" from="hp28" to="397" name="S3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1382.38,-789.65 1365.21,-819.62 1344.11,-856.81 1332.48,-876.86 1325.26,-884.72" />
    <edge id="S3.1h" from="hp28" to="685" name="S3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1382.38,-789.65 1398.66,-761.20 1416.07,-699.46" />
    <edge id="-S4W.1h" from="hp29" to="641" name="S4W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="756.72,-793.02 703.20,-853.21" />
    <edge id="S4W.1h" from="hp29" to="684" name="S4W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="756.72,-793.02 837.13,-702.59" />
    <edge id="-S5W.1h" from="hp30" to="643" name="S5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="283.36,-795.58 320.23,-850.10" />
    <edge id="S5W.1h" from="hp30" to="682" name="S5W" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="283.36,-795.58 222.71,-705.91" />
    <edge id="-S6.1h" from="hp31" to="392" name="S6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-417.24,-799.36 -461.60,-820.84 -469.76,-857.74 -466.61,-890.38" />
    <edge id="S6.1h" from="hp31" to="680" name="S6" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-417.24,-799.36 -320.82,-752.68 -191.97,-708.14" />
    <edge id="-S7.1h" from="hp32" to="379" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-968.74,-802.34 -968.42,-834.49 -968.03,-872.74" />
    <edge id="S7.1h" from="hp32" to="678" name="S7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-968.74,-802.34 -969.61,-712.34" />
    <edge id="-S11.1h" from="hp33" to="661" name="S11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1843.79,-807.06 -1843.70,-818.26 -1841.62,-845.44 -1833.19,-875.88 -1820.85,-900.16" />
    <edge id="S11.1h" from="hp33" to="thr09R" name="S11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1843.79,-807.06 -1844.14,-763.01 -1840.41,-745.16 -1804.49,-716.85" />
</edges>