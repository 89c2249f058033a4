<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Mie-Gruneisen slab on a rigid wall at 116 m/s (VERIFICATION.md case 6)"/>
  <!-- The seed's bird EOS, no strength. A slab 48 x 48 particles wide and 22 thick (dx = 1 mm)
       moves at 116 m/s onto a rigid wall at z = 0; its first layer starts on the wall, so the
       shock starts at t = 0. Without symmetry planes the slab is wide: the test reads the
       pressure on its centre line while that is still in uniaxial strain, i.e. before the
       release from the free sides (24 mm away, at c = 1939 mm/ms in the shocked state)
       arrives. Hugoniot: Us = 1782 m/s, P_H = rho0 Us u = 0.2067 GPa; the shock runs away
       from the wall at Us - u = 1666 mm/ms. -->
  <ParameterList name="Materials">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1e-6"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Mie-Gruneisen"/>
        <Parameter name="C" type="double" value="1500"/>
        <Parameter name="S1" type="double" value="2.5599999"/>
        <Parameter name="S2" type="double" value="-1.9859999"/>
        <Parameter name="S3" type="double" value="0.2268"/>
        <Parameter name="Gamma0" type="double" value="0.5"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="slab">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="bird"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-24, -24, -0.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{24, 24, 21.5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -116}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="wall">
      <Parameter name="Type" type="string" value="Rigid Wall"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Normal" type="Array(double)" value="{0, 0, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <!-- The shock is 15 mm from the wall at 0.009 ms. The side release, which starts at the
         wall's edges at t = 0, reaches the centre line 5 mm off the wall after
         sqrt(24^2 + 5^2) / 1939 = 0.0126 ms (about 0.011 ms with the SPH smoothing). -->
    <Parameter name="End Time" type="double" value="0.009"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.003"/>
  </ParameterList>
</ParameterList>
