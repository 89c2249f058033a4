<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Two elastic SPH blocks colliding (VERIFICATION.md case 3)"/>
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="left">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-10.5, -5, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{-0.5, 5, 5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{100, 0, 0}"/>
    </ParameterList>
    <ParameterList name="right">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.5, -5, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{10.5, 5, 5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{-100, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.001"/>
  </ParameterList>
</ParameterList>
