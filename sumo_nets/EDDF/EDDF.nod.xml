<?xml version='1.0' encoding='UTF-8'?>
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-3120.81,-3805.32,4296.05,2131.70" origBoundary="8.497113,49.998410,8.600625,50.051779" projParameter="+proj=tmerc +lat_0=50.0326300 +lon_0=8.5406400 +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs" />
    <node id="0" x="2161.95" y="1842.01" type="priority" />
    <node id="1" x="2095.52" y="1814.25" type="priority" />
    <node id="2" x="2063.45" y="1765.84" type="priority" />
    <node id="3" x="1938.31" y="1691.66" type="priority" />
    <node id="4" x="2035.43" y="1712.88" type="priority" />
    <node id="5" x="1920.12" y="1638.43" type="priority" />
    <node id="6" x="2018.51" y="1654.76" type="priority" />
    <node id="7" x="1890.73" y="1585.94" type="priority" />
    <node id="8" x="1983.58" y="1603.89" type="priority" />
    <node id="9" x="1865.31" y="1531.27" type="priority" />
    <node id="10" x="1962.40" y="1548.18" type="priority" />
    <node id="11" x="1838.63" y="1464.88" type="priority" />
    <node id="12" x="1935.87" y="1494.92" type="priority" />
    <node id="13" x="1808.85" y="1413.93" type="priority" />
    <node id="14" x="1905.92" y="1429.13" type="priority" />
    <node id="15" x="1773.72" y="1355.91" type="priority" />
    <node id="16" x="1735.16" y="1343.09" type="priority" />
    <node id="17" x="1696.32" y="1326.82" type="priority" />
    <node id="18" x="1625.22" y="1303.66" type="priority" />
    <node id="19" x="1585.19" y="1288.63" type="priority" />
    <node id="20" x="1548.72" y="1270.16" type="priority" />
    <node id="21" x="1509.19" y="1257.73" type="priority" />
    <node id="22" x="1804.26" y="1719.24" type="priority" />
    <node id="23" x="1735.46" y="1694.16" type="priority" />
    <node id="24" x="1661.17" y="1666.35" type="priority" />
    <node id="25" x="1578.58" y="1636.22" type="priority" />
    <node id="26" x="1497.67" y="1605.12" type="priority" />
    <node id="27" x="1414.11" y="1576.77" type="priority" />
    <node id="28" x="1339.82" y="1548.03" type="priority" />
    <node id="29" x="2211.52" y="1809.25" type="priority" />
    <node id="30" x="2236.19" y="1725.98" type="priority" />
    <node id="31" x="2204.53" y="1652.13" type="priority" />
    <node id="32" x="2294.09" y="1610.57" type="priority" />
    <node id="33" x="2172.95" y="1597.43" type="priority" />
    <node id="34" x="2157.61" y="1545.69" type="priority" />
    <node id="35" x="2162.01" y="1489.64" type="priority" />
    <node id="36" x="2245.82" y="1496.77" type="priority" />
    <node id="37" x="2276.05" y="1543.24" type="priority" />
    <node id="38" x="2440.14" y="1662.03" type="priority" />
    <node id="39" x="2471.89" y="1767.10" type="priority" />
    <node id="40" x="2543.86" y="1736.76" type="priority" />
    <node id="41" x="2593.96" y="1712.17" type="priority" />
    <node id="42" x="2627.71" y="1667.53" type="priority" />
    <node id="43" x="2551.12" y="1613.56" type="priority" />
    <node id="44" x="2496.26" y="1631.81" type="priority" />
    <node id="45" x="2406.98" y="1935.92" type="priority" />
    <node id="46" x="2479.51" y="1952.61" type="priority" />
    <node id="47" x="2536.69" y="1930.83" type="priority" />
    <node id="48" x="2596.60" y="1910.20" type="priority" />
    <node id="49" x="2671.49" y="1876.88" type="priority" />
    <node id="50" x="2736.34" y="1850.19" type="priority" />
    <node id="51" x="2804.61" y="1817.00" type="priority" />
    <node id="52" x="2860.66" y="1833.60" type="priority" />
    <node id="53" x="2942.72" y="1863.36" type="priority" />
    <node id="54" x="3022.37" y="1895.69" type="priority" />
    <node id="55" x="3350.38" y="2015.17" type="priority" />
    <node id="56" x="3200.37" y="1960.51" type="priority" />
    <node id="57" x="3124.02" y="1933.80" type="priority" />
    <node id="58" x="3275.74" y="1987.51" type="priority" />
    <node id="59" x="3424.26" y="2044.30" type="priority" />
    <node id="60" x="3513.67" y="2077.13" type="priority" />
    <node id="61" x="3588.45" y="2105.72" type="priority" />
    <node id="62" x="3662.61" y="2131.70" type="priority" />
    <node id="63" x="238.53" y="780.79" type="priority" />
    <node id="64" x="211.02" y="850.53" type="priority" />
    <node id="65" x="327.54" y="818.00" type="priority" />
    <node id="66" x="302.71" y="888.43" type="priority" />
    <node id="67" x="515.74" y="883.26" type="priority" />
    <node id="68" x="489.87" y="954.08" type="priority" />
    <node id="69" x="691.66" y="948.35" type="priority" />
    <node id="70" x="667.69" y="1008.92" type="priority" />
    <node id="71" x="57.13" y="682.26" type="priority" />
    <node id="72" x="41.01" y="719.51" type="priority" />
    <node id="73" x="25.69" y="756.76" type="priority" />
    <node id="74" x="-410.11" y="615.89" type="priority" />
    <node id="75" x="-505.90" y="579.09" type="priority" />
    <node id="76" x="-603.92" y="544.15" type="priority" />
    <node id="77" x="-699.27" y="508.72" type="priority" />
    <node id="78" x="-786.09" y="477.90" type="priority" />
    <node id="79" x="-928.52" y="524.40" type="priority" />
    <node id="80" x="-1017.93" y="496.53" type="priority" />
    <node id="81" x="3051.37" y="-103.47" type="priority" />
    <node id="82" x="3198.81" y="-123.39" type="priority" />
    <node id="83" x="3068.99" y="-63.03" type="priority" />
    <node id="84" x="3229.07" y="-54.05" type="priority" />
    <node id="85" x="3086.91" y="-24.14" type="priority" />
    <node id="86" x="3262.00" y="13.51" type="priority" />
    <node id="87" x="3118.11" y="33.89" type="priority" />
    <node id="88" x="3288.69" y="83.74" type="priority" />
    <node id="89" x="3156.55" y="115.31" type="priority" />
    <node id="90" x="3326.51" y="179.74" type="priority" />
    <node id="91" x="3203.73" y="216.65" type="priority" />
    <node id="92" x="3355.88" y="249.08" type="priority" />
    <node id="93" x="3243.78" y="297.55" type="priority" />
    <node id="94" x="3387.91" y="317.09" type="priority" />
    <node id="95" x="3274.03" y="374.44" type="priority" />
    <node id="96" x="2914.92" y="-84.05" type="priority" />
    <node id="97" x="2895.64" y="-29.67" type="priority" />
    <node id="98" x="2873.79" y="32.38" type="priority" />
    <node id="99" x="2845.53" y="99.56" type="priority" />
    <node id="100" x="2815.97" y="185.28" type="priority" />
    <node id="101" x="3561.17" y="320.05" type="priority" />
    <node id="102" x="3547.53" y="281.73" type="priority" />
    <node id="103" x="3561.17" y="320.05" type="priority" />
    <node id="104" x="2598.97" y="-48.27" type="priority" />
    <node id="105" x="2538.75" y="-20.47" type="priority" />
    <node id="106" x="2498.83" y="-1.66" type="priority" />
    <node id="107" x="2458.28" y="16.84" type="priority" />
    <node id="108" x="2401.03" y="30.39" type="priority" />
    <node id="109" x="2363.23" y="64.40" type="priority" />
    <node id="110" x="1198.15" y="-281.21" type="priority" />
    <node id="111" x="1101.46" y="-314.14" type="priority" />
    <node id="112" x="1230.99" y="-271.48" type="priority" />
    <node id="113" x="1072.72" y="-323.52" type="priority" />
    <node id="114" x="1044.05" y="-333.66" type="priority" />
    <node id="115" x="1015.18" y="-343.87" type="priority" />
    <node id="116" x="986.40" y="-353.92" type="priority" />
    <node id="117" x="956.37" y="-367.12" type="priority" />
    <node id="118" x="927.40" y="-377.21" type="priority" />
    <node id="119" x="895.50" y="-388.59" type="priority" />
    <node id="120" x="866.51" y="-398.35" type="priority" />
    <node id="121" x="837.96" y="-409.67" type="priority" />
    <node id="122" x="1689.52" y="-291.79" type="priority" />
    <node id="123" x="1663.07" y="-236.30" type="priority" />
    <node id="124" x="1500.46" y="-291.44" type="priority" />
    <node id="125" x="1640.05" y="-169.87" type="priority" />
    <node id="126" x="1475.73" y="-228.01" type="priority" />
    <node id="127" x="1618.69" y="-110.63" type="priority" />
    <node id="128" x="1453.80" y="-167.22" type="priority" />
    <node id="129" x="1933.70" y="-134.91" type="priority" />
    <node id="130" x="1746.80" y="-198.10" type="priority" />
    <node id="131" x="1905.12" y="-58.50" type="priority" />
    <node id="132" x="1721.42" y="-121.60" type="priority" />
    <node id="133" x="4278.38" y="1922.19" type="priority" />
    <node id="134" x="4244.28" y="1909.84" type="priority" />
    <node id="135" x="4209.99" y="1897.68" type="priority" />
    <node id="136" x="4176.50" y="1884.58" type="priority" />
    <node id="137" x="4142.88" y="1870.74" type="priority" />
    <node id="138" x="4108.16" y="1857.37" type="priority" />
    <node id="139" x="4074.72" y="1843.68" type="priority" />
    <node id="140" x="4039.99" y="1833.17" type="priority" />
    <node id="141" x="4005.92" y="1819.35" type="priority" />
    <node id="142" x="3971.40" y="1806.80" type="priority" />
    <node id="143" x="3936.68" y="1795.33" type="priority" />
    <node id="144" x="3714.41" y="1856.26" type="priority" />
    <node id="145" x="3690.26" y="1934.07" type="priority" />
    <node id="146" x="3666.63" y="1839.07" type="priority" />
    <node id="147" x="3642.90" y="1917.30" type="priority" />
    <node id="148" x="3611.45" y="1820.07" type="priority" />
    <node id="149" x="3587.66" y="1897.22" type="priority" />
    <node id="150" x="3566.01" y="1796.69" type="priority" />
    <node id="151" x="3493.05" y="1859.03" type="priority" />
    <node id="152" x="3516.36" y="1783.15" type="priority" />
    <node id="153" x="3438.26" y="1840.88" type="priority" />
    <node id="154" x="3461.47" y="1762.70" type="priority" />
    <node id="155" x="3390.16" y="1824.33" type="priority" />
    <node id="156" x="3415.61" y="1737.95" type="priority" />
    <node id="157" x="3232.22" y="1759.68" type="priority" />
    <node id="158" x="3175.45" y="1736.68" type="priority" />
    <node id="159" x="3121.30" y="1719.12" type="priority" />
    <node id="160" x="3062.22" y="1699.93" type="priority" />
    <node id="161" x="2977.84" y="1650.23" type="priority" />
    <node id="162" x="2889.02" y="1630.85" type="priority" />
    <node id="163" x="1612.34" y="1445.41" type="priority" />
    <node id="164" x="1357.29" y="992.83" type="priority" />
    <node id="165" x="1306.68" y="972.44" type="priority" />
    <node id="166" x="1261.64" y="953.90" type="priority" />
    <node id="167" x="1210.25" y="933.53" type="priority" />
    <node id="168" x="1157.22" y="916.00" type="priority" />
    <node id="169" x="1112.88" y="896.69" type="priority" />
    <node id="170" x="1061.31" y="872.30" type="priority" />
    <node id="171" x="753.72" y="761.83" type="priority" />
    <node id="172" x="588.23" y="693.13" type="priority" />
    <node id="173" x="520.83" y="668.04" type="priority" />
    <node id="174" x="453.43" y="641.98" type="priority" />
    <node id="175" x="375.87" y="611.32" type="priority" />
    <node id="176" x="307.99" y="587.94" type="priority" />
    <node id="177" x="113.80" y="519.89" type="priority" />
    <node id="178" x="83.33" y="501.24" type="priority" />
    <node id="179" x="51.28" y="487.31" type="priority" />
    <node id="180" x="17.72" y="477.72" type="priority" />
    <node id="181" x="-16.32" y="467.95" type="priority" />
    <node id="182" x="-86.95" y="433.88" type="priority" />
    <node id="183" x="-140.46" y="415.09" type="priority" />
    <node id="184" x="-194.51" y="392.97" type="priority" />
    <node id="185" x="-242.69" y="377.06" type="priority" />
    <node id="186" x="-289.68" y="357.15" type="priority" />
    <node id="187" x="-1122.81" y="529.40" type="priority" />
    <node id="188" x="-1162.96" y="515.08" type="priority" />
    <node id="189" x="-1203.33" y="500.61" type="priority" />
    <node id="190" x="-1242.44" y="482.75" type="priority" />
    <node id="191" x="-1280.78" y="463.64" type="priority" />
    <node id="197" x="541.91" y="-407.23" type="priority" radius="15.00" />
    <node id="208" x="1943.12" y="113.83" type="priority" radius="15.00" />
    <node id="209" x="1975.28" y="20.72" type="priority" radius="15.00" />
    <node id="210" x="3549.88" y="606.82" type="priority" radius="15.00" />
    <node id="220" x="3952.66" y="1665.02" type="priority" radius="15.00" />
    <node id="221" x="-380.53" y="505.93" type="priority" radius="15.00" />
    <node id="222" x="-750.68" y="368.46" type="priority" radius="15.00" />
    <node id="228" x="-1012.64" y="372.49" type="priority" radius="15.00" />
    <node id="229" x="-868.47" y="420.93" type="priority" radius="15.00" />
    <node id="230" x="-838.11" y="335.31" type="priority" radius="15.00" />
    <node id="231" x="-1169.35" y="349.10" type="priority" radius="15.00" />
    <node id="232" x="-1204.67" y="441.52" type="priority" radius="15.00" />
    <node id="233" x="-1178.24" y="452.08" type="priority" radius="15.00" />
    <node id="234" x="-1086.23" y="485.84" type="priority" radius="15.00" />
    <node id="235" x="126.40" y="780.04" type="priority" radius="15.00" />
    <node id="236" x="2735.36" y="1742.98" type="priority" radius="15.00" />
    <node id="237" x="2648.19" y="1784.91" type="priority" radius="15.00" />
    <node id="238" x="2572.88" y="1819.76" type="priority" radius="15.00" />
    <node id="239" x="2443.99" y="1876.71" type="priority" radius="15.00" />
    <node id="242" x="2387.40" y="1570.47" type="priority" radius="15.00" />
    <node id="244" x="1996.32" y="1418.30" type="priority" radius="15.00" />
    <node id="245" x="2090.01" y="1620.76" type="priority" radius="15.00" />
    <node id="246" x="2117.44" y="1680.47" type="priority" radius="15.00" />
    <node id="247" x="2160.90" y="1774.77" type="priority" radius="15.00" />
    <node id="252" x="1361.58" y="1430.10" type="priority" radius="15.00" />
    <node id="253" x="1442.56" y="1466.07" type="priority" radius="15.00" />
    <node id="254" x="1704.19" y="1563.46" type="priority" radius="15.00" />
    <node id="258" x="1484.33" y="1325.72" type="priority" radius="15.00" />
    <node id="259" x="1689.21" y="1403.31" type="priority" radius="15.00" />
    <node id="260" x="1774.18" y="1588.70" type="priority" radius="15.00" />
    <node id="261" x="511.60" y="1154.88" type="priority" radius="15.00" />
    <node id="267" x="-433.85" y="1252.33" type="priority" radius="15.00" />
    <node id="270" x="-2270.18" y="567.47" type="priority" radius="15.00" />
    <node id="274" x="-479.17" y="1369.01" type="priority" radius="15.00" />
    <node id="277" x="-551.72" y="166.05" type="priority" radius="15.00" />
    <node id="280" x="705.05" y="632.20" type="priority" radius="15.00" />
    <node id="281" x="409.65" y="523.30" type="priority" radius="15.00" />
    <node id="282" x="-56.72" y="350.03" type="priority" radius="15.00" />
    <node id="285" x="1601.86" y="965.52" type="priority" radius="15.00" />
    <node id="286" x="1471.46" y="916.86" type="priority" radius="15.00" />
    <node id="287" x="1234.56" y="829.05" type="priority" radius="15.00" />
    <node id="289" x="2530.96" y="1310.43" type="priority" radius="15.00" />
    <node id="290" x="1957.18" y="1096.89" type="priority" radius="15.00" />
    <node id="292" x="2858.25" y="1432.63" type="priority" radius="15.00" />
    <node id="294" x="3369.16" y="1628.06" type="priority" radius="15.00" />
    <node id="295" x="3357.27" y="1622.07" type="priority" radius="15.00" />
    <node id="296" x="3709.88" y="1755.19" type="priority" radius="15.00" />
    <node id="297" x="3643.81" y="1730.40" type="priority" radius="15.00" />
    <node id="298" x="3448.01" y="1658.31" type="priority" radius="15.00" />
    <node id="299" x="3827.59" y="1794.11" type="priority" radius="15.00" />
    <node id="300" x="3776.54" y="1777.26" type="priority" radius="15.00" />
    <node id="302" x="4296.05" y="1889.43" type="priority" radius="15.00" />
    <node id="303" x="4190.04" y="1850.48" type="priority" radius="15.00" />
    <node id="304" x="4020.01" y="1788.67" type="priority" radius="15.00" />
    <node id="305" x="3891.60" y="1741.21" type="priority" radius="15.00" />
    <node id="308" x="3677.44" y="2015.49" type="priority" radius="15.00" />
    <node id="310" x="2831.84" y="1701.55" type="priority" radius="15.00" />
    <node id="311" x="2901.96" y="1726.51" type="priority" radius="15.00" />
    <node id="312" x="3067.92" y="1789.87" type="priority" radius="15.00" />
    <node id="313" x="3285.45" y="1871.00" type="priority" radius="15.00" />
    <node id="314" x="3406.24" y="1915.28" type="priority" radius="15.00" />
    <node id="315" x="3551.98" y="1969.70" type="priority" radius="15.00" />
    <node id="316" x="3610.87" y="1990.67" type="priority" radius="15.00" />
    <node id="318" x="2774.12" y="1645.10" type="priority" radius="15.00" />
    <node id="319" x="2086.60" y="1360.78" type="priority" radius="15.00" />
    <node id="320" x="2451.12" y="1496.15" type="priority" radius="15.00" />
    <node id="321" x="1321.52" y="1076.85" type="priority" radius="15.00" />
    <node id="322" x="1392.09" y="1103.03" type="priority" radius="15.00" />
    <node id="323" x="1497.69" y="1142.22" type="priority" radius="15.00" />
    <node id="324" x="1993.04" y="1326.06" type="priority" radius="15.00" />
    <node id="325" x="236.65" y="673.77" type="priority" radius="15.00" />
    <node id="326" x="634.91" y="821.71" type="priority" radius="15.00" />
    <node id="327" x="119.22" y="598.82" type="priority" radius="15.00" />
    <node id="328" x="178.66" y="635.60" type="priority" radius="15.00" />
    <node id="329" x="-605.74" y="325.01" type="priority" radius="15.00" />
    <node id="330" x="-333.01" y="427.83" type="priority" radius="15.00" />
    <node id="333" x="-894.06" y="212.24" type="priority" radius="15.00" />
    <node id="335" x="-892.26" y="39.90" type="priority" radius="15.00" />
    <node id="338" x="-885.05" y="-1028.70" type="priority" radius="15.00" />
    <node id="340" x="-920.08" y="-3733.21" type="priority" radius="15.00" />
    <node id="344" x="-1053.92" y="148.25" type="priority" radius="15.00" />
    <node id="345" x="-1043.72" y="-3767.49" type="priority" radius="15.00" />
    <node id="346" x="-1053.48" y="-19.32" type="priority" radius="15.00" />
    <node id="347" x="3242.04" y="809.58" type="priority" radius="15.00" />
    <node id="348" x="-435.06" y="-555.96" type="priority" radius="15.00" />
    <node id="349" x="3278.43" y="1375.62" type="priority" radius="15.00" />
    <node id="350" x="-386.77" y="14.47" type="priority" radius="15.00" />
    <node id="351" x="-522.96" y="1457.67" type="priority" radius="15.00" />
    <node id="352" x="-3098.83" y="501.15" type="priority" radius="15.00" />
    <node id="353" x="3333.61" y="630.31" type="priority" radius="15.00" />
    <node id="355" x="-339.11" y="-826.62" type="priority" radius="15.00" />
    <node id="thr07C" x="-430.17" y="-1.65" type="priority" />
    <node id="thr25C" x="3319.47" y="1390.86" type="priority" />
    <node id="thr07L" x="-3120.81" y="492.99" type="priority" />
    <node id="thr25R" x="-495.95" y="1467.70" type="priority" />
    <node id="thr07R" x="-462.91" y="-566.30" type="priority" />
    <node id="thr25L" x="3287.60" y="826.50" type="priority" />
    <node id="thr18" x="-1054.06" y="201.24" type="priority" />
    <node id="thr36" x="-1043.62" y="-3805.32" type="priority" />
    <node id="hp1" x="3294.29" y="732.98" type="priority" radius="15.00" />
    <node id="hp2" x="-404.98" y="-640.79" type="priority" radius="15.00" />
    <node id="hp3" x="3350.10" y="1498.24" type="priority" radius="15.00" />
    <node id="hp4" x="-479.80" y="75.92" type="priority" radius="15.00" />
    <node id="hp5" x="-963.57" y="13.49" type="priority" radius="15.00" />
    <node id="hp6" x="-964.01" y="185.45" type="priority" radius="15.00" />
    <node id="hp7" x="-3074.98" y="414.00" type="priority" radius="15.00" />
    <node id="hp8" x="-482.89" y="1376.55" type="priority" radius="15.00" />
    <node id="hp9" x="-953.72" y="-3765.47" type="priority" radius="15.00" />
</nodes>