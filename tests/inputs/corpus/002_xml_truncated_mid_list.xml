<!-- Bad input (xml_truncated_mid_list): the file ends after a complete parameter, lists unclosed. -->
<!-- expect: not a valid Teuchos XML parameter list -->
<ParameterList name="Shrike">
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    
