<!-- Bad input (mesh_shell_on_hex_block): a Shell part on a HEX8 block. -->
<!-- expect: Shrike/Parts/skin: .*'plate'.*(HEX8|SHELL4) -->
<ParameterList name="Shrike">
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="meshes/good.e"/>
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
    <ParameterList name="skin">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Thickness" type="double" value="1"/>
      <Parameter name="Block" type="string" value="plate"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
