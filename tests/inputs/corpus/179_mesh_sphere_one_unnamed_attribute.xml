<!-- Bad input (mesh_sphere_one_unnamed_attribute): a SPHERE block with one unnamed attribute (the radius) and no Spacing. -->
<!-- expect: Shrike/Parts/block: SPHERE block 'ball' has one unnamed attribute, which by position is the radius, not the volume: give 'Spacing' -->
<ParameterList name="Shrike">
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="meshes/sphere_one_unnamed_attribute.e"/>
  </ParameterList>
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
      <Parameter name="Block" type="string" value="ball"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
