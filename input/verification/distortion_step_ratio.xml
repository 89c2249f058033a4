<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Distortion erosion: a hex8 compressed until its time step falls below 'Erosion Time Step Ratio' of the first"/>
  <!-- issue 20 part 2 (theory.md eq. (83)): a 1 x 1 x 1 mm soft elastic hex8 (one element)
       compressed in uniaxial strain, every node prescribed: its z = 0 face held, its z = 1 face
       moved down at 1 m/s. Without bulk viscosity its step is l / c with l = V / A_max = h
       (the height) and c = c0 sqrt(h) (c^2 = M / rho, rho = rho0 / h), so the step falls as
       sqrt(h) and 'Erosion Time Step Ratio' = 0.5 fails the element at h = 0.25,
       t* = 0.75 ms (tests/unit/DistortionErosionTest.cpp). -->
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
      <Parameter name="Erosion Time Step Ratio" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="FE">
    <Parameter name="Bulk Viscosity Linear" type="double" value="0"/>
    <Parameter name="Bulk Viscosity Quadratic" type="double" value="0"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="held">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_zmin"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
    </ParameterList>
    <ParameterList name="pressed">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_zmax"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, -1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.8"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.4"/>
  </ParameterList>
</ParameterList>
