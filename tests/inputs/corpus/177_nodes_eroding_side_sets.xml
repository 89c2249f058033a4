<!-- Bad input (nodes_eroding_side_sets): an eroding Nodes to Surface contact with a master side set (its faces cannot follow the erosion). -->
<!-- expect: Shrike/Contacts/impact: 'Eroding' needs the surfaces as parts: the faces of 'Master Side Sets' cannot follow the erosion -->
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
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 1, 1}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-2, -2, -2}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, -0.5}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 2, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="impact">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{block}"/>
      <Parameter name="Master Side Sets" type="Array(string)" value="{plate_zmax}"/>
      <Parameter name="Eroding" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
