<ParameterList name="Shrike Mesh">
  <!-- The mesh of missing_block.xml: two SPHERE blocks, "bird" and "target". -->
  <ParameterList name="Pieces">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Particle Box"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
    </ParameterList>
    <ParameterList name="target">
      <Parameter name="Type" type="string" value="Particle Box"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{5, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{8, 3, 3}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
