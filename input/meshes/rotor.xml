<ParameterList name="Mesh">
  <Parameter name="Title" type="string" value="A small rotor for the blade monitor's verification: 3 straight radial blades (10 x 6 mm, r = 100 ... 300 mm) on a hub ring"/>
  <ParameterList name="Pieces">
    <ParameterList name="rotor">
      <Parameter name="Type" type="string" value="Fan"/>
      <Parameter name="Blades" type="int" value="3"/>
      <Parameter name="Hub Radius" type="double" value="100"/>
      <Parameter name="Tip Radius" type="double" value="300"/>
      <Parameter name="Chord" type="double" value="10"/>
      <Parameter name="Thickness" type="double" value="6"/>
      <Parameter name="Stagger Hub" type="double" value="0"/>
      <Parameter name="Stagger Tip" type="double" value="0"/>
      <Parameter name="Hub Length" type="double" value="20"/>
      <Parameter name="Hub Thickness" type="double" value="20"/>
      <Parameter name="Radial Cells" type="int" value="20"/>
      <Parameter name="Chord Cells" type="int" value="2"/>
      <Parameter name="Thickness Cells" type="int" value="1"/>
      <Parameter name="Hub Circumferential Cells" type="int" value="12"/>
      <Parameter name="Hub Axial Cells" type="int" value="1"/>
      <Parameter name="Hub Radial Cells" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
