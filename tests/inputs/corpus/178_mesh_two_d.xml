<!-- Bad input (mesh_two_d): a 2-D Exodus file (num_dim 2). -->
<!-- expect: meshes/two_d.e': is a 2-D mesh \(num_dim = 2\): Shrike reads 3-D meshes only -->
<ParameterList name="Shrike">
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="meshes/two_d.e"/>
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
