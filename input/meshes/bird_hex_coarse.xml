<ParameterList name="Mesh">
  <Parameter name="Title" type="string" value="The Wilbeck bird as a HEX8 mesh (8 mm elements), for input/bird_plate_hex.xml"/>
  <!-- The bird of input/bird_plate_coarse.xml (D = 111.2 mm, L = 222.4 mm, its nose 5.8 mm from
       the plate) meshed as hex8 elements, as a user would mesh it in Cubit; the input turns
       the block into SPH particles at set-up (Generate = 'Hex Block'). -->
  <ParameterList name="Pieces">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Hex Bird"/>
      <Parameter name="Center" type="Array(double)" value="{-117, 0, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Diameter" type="double" value="111.2"/>
      <Parameter name="Length" type="double" value="222.4"/>
      <Parameter name="Element Size" type="double" value="8"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
