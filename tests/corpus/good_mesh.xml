<ParameterList name="Shrike Mesh">
  <!-- The valid mesh the corpus' Exodus cases start from (make_meshes.py corrupts copies of it):
       a SPHERE block "ball" above a HEX8 block "plate" (node sets plate_xmin, ...). -->
  <ParameterList name="Pieces">
    <ParameterList name="ball">
      <Parameter name="Type" type="string" value="Particle Box"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Hex Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-2, -2, -2}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, -0.5}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 2, 1}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
