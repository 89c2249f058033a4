<ParameterList name="Mesh">
  <Parameter name="Title" type="string" value="A particle ball (SPHERE block 'ball') for input/ball_wall.xml"/>
  <ParameterList name="Pieces">
    <ParameterList name="ball">
      <Parameter name="Type" type="string" value="Particle Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-12, 0, 0}"/>
      <Parameter name="Radius" type="double" value="10"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
