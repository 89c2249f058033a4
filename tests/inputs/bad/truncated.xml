<ParameterList name="Shrike">
  <!-- Bad input: truncated in the middle of the Parts list. -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="box">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Cor