<ParameterList name="Mesh">
  <Parameter name="Title" type="string" value="A representative turbofan fan: 24 twisted blades on a hub ring (defaults of shrike-mesh)"/>
  <ParameterList name="Pieces">
    <ParameterList name="fan">
      <Parameter name="Type" type="string" value="Fan"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
