<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A block flying fast past a resting one, re-partitioned every 2nd rebuild (Parallel tests)"/>
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <!-- 1000 particles at 6000 mm/ms along x: about 0.15 mm a step, more than half the skin
         (0.06 mm), so the neighbours are rebuilt and the particles migrated at every step; in
         200 steps the block flies 29 mm, through the RCB cut that runs across the resting one. -->
    <ParameterList name="flyer">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-30, 6, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{-20, 16, 5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{6000, 0, 0}"/>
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
    <Parameter name="Force Rebalance Every" type="int" value="2"/>
    <Parameter name="Log" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
