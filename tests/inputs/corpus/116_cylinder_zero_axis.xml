<!-- Bad input (cylinder_zero_axis): a generated cylinder with a zero axis. -->
<!-- expect: Shrike/Parts/block: .*Axis -->
<ParameterList name="Shrike">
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
      <Parameter name="Generate" type="string" value="Cylinder"/>
      <Parameter name="Center" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Radius" type="double" value="2"/>
      <Parameter name="Length" type="double" value="4"/>
      <Parameter name="Spacing" type="double" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
