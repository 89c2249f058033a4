<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Stressed elastic SPH block in rigid rotation (VERIFICATION.md case 2)"/>
  <!-- The test (tests/unit/SphObjectivityTest.cpp) sets a uniform deviatoric stress and a
       compression after setup, then prescribes a rigid rotation through 90 degrees. -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-5, -5, -4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, 4}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <!-- The test takes 1000 steps of exactly 1e-5 ms (below the stable step, 2.5e-5 ms). -->
    <Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Max Time Step" type="double" value="1e-5"/>
  </ParameterList>
</ParameterList>
