<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Elastic SPH block in uniform translation (VERIFICATION.md case 2)"/>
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
      <!-- 130 m/s in a general direction: the block crosses several skins (neighbour rebuilds). -->
      <Parameter name="Initial Velocity" type="Array(double)" value="{30, -40, 120}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.005"/>
  </ParameterList>
</ParameterList>
