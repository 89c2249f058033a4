<!-- Bad input (ideal_gas_gamma_one): ideal gas with gamma = 1. -->
<!-- expect: Shrike/Materials/aluminium/EOS: parameter 'Gamma' = 1( \S+)? is out of range: allowed -->
<ParameterList name="Shrike">
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1e-9"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Ideal Gas"/>
        <Parameter name="Gamma" type="double" value="1"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
      <Parameter name="Spacing" type="double" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
