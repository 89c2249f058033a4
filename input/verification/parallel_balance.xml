<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A block flying across the RCB cut, re-partitioned every 25th rebuild only (Parallel tests)"/>
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <!-- 1000 particles at 4000 mm/ms along x, about 0.1 mm a step (a rebuild at every step),
         straddling x = 0, where the RCB cut runs: between two re-partitions (25 steps) about
         240 of them cross into the fixed region of the other rank, 14 % of a rank's work. -->
    <ParameterList name="flyer">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-5, 6, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 16, 5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{4000, 0, 0}"/>
    </ParameterList>
    <!-- 2400 particles at rest; 3 mm of gap in y to the flyer (more than the kernel support
         2.4 mm), so the two never interact and the flight stays a uniform translation. -->
    <ParameterList name="target">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-15, -4, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{15, 4, 5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Parallel">
    <!-- Re-partitioned every 25th rebuild whatever the imbalance, and never by the threshold. -->
    <Parameter name="Force Rebalance Every" type="int" value="25"/>
    <Parameter name="Check Interval" type="int" value="1000000"/>
    <Parameter name="Log" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
