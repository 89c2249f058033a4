<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Distortion erosion: a hex8 sheared until its scaled Jacobian falls below 'Erosion Jacobian', turned into particles"/>
  <!-- issue 20 part 2 (theory.md eq. (84)): a 1 x 1 x 1 mm soft elastic hex8 (one element) in
       simple shear, every node prescribed: its y = 0 face held, its y = 1 face moved along x at
       1 m/s. At shear s = u t every corner's scaled Jacobian is 1 / sqrt(1 + s^2), so
       'Erosion Jacobian' = 0.5 fails the element at s = sqrt(3), t* = 1.7321 ms, and the SPH
       part 'debris' (Generate = 'Converted') takes its mass at once (tests/unit/
       DistortionErosionTest.cpp). -->
  <ParameterList name="Materials">
    <ParameterList name="rubber">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="1e-6"/>
      <Parameter name="Young's Modulus" type="double" value="0.01"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="cube">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="rubber"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1, 1, 1}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 1, 1}"/>
      <Parameter name="Erosion Jacobian" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="debris">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="rubber"/>
      <Parameter name="Generate" type="string" value="Converted"/>
      <Parameter name="Source Part" type="string" value="cube"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="held">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_ymin"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
    </ParameterList>
    <ParameterList name="sheared">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_ymax"/>
      <Parameter name="Velocity" type="Array(double)" value="{1, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.8"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.6"/>
  </ParameterList>
</ParameterList>
