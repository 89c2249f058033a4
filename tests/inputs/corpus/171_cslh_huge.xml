<!-- Bad input (cslh_huge): CSLH = 1e6 (a million spacings of support). -->
<!-- expect: Shrike/Parts/block: parameter 'CSLH' = 1000000( \S+)? is out of range: allowed \[0\.5, 3\] -->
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
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="CSLH" type="double" value="1e6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
