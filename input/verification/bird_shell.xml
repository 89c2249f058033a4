<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A small SPH bird on an elastic shell plate (Particles to Surface): the restart tests' contact case"/>
  <!-- Units: mm, ms, kg. A bird 30 mm in diameter and 60 mm long (3 mm lattice, 1,352
       particles, the material of bird_plate.xml) at 116 m/s, 15 degrees off the normal of an
       aluminium plate 120 x 120 x 2 mm of 12 x 12 Belytschko-Tsay shells held at its four
       edges; the bird's nose 1 mm from contact (2.5 mm from the plate's face, the particles'
       contact thickness 1.5 mm). The contact starts about step 20 and lasts the run (194 steps
       to 0.1 ms; the bird's length takes 0.5 ms); the plate deflects. -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1.0e-6"/>
      <Parameter name="Pressure Cutoff" type="double" value="0"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Mie-Gruneisen"/>
        <Parameter name="C" type="double" value="1500"/>
        <Parameter name="S1" type="double" value="2.5599999"/>
        <Parameter name="S2" type="double" value="-1.9859999"/>
        <Parameter name="S3" type="double" value="0.2268"/>
        <Parameter name="Gamma0" type="double" value="0.5"/>
        <Parameter name="A" type="double" value="0"/>
        <Parameter name="E0" type="double" value="0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="bird"/>
      <Parameter name="Generate" type="string" value="Bird"/>
      <!-- Axis (cos 15, sin 15, 0); the nose (30 mm ahead of the centre) at x = -0.5, y = 0; the plate's mid-surface at x = 3. -->
      <Parameter name="Center" type="Array(double)" value="{-29.478, -7.765, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{0.965926, 0.258819, 0}"/>
      <Parameter name="Diameter" type="double" value="30"/>
      <Parameter name="Length" type="double" value="60"/>
      <Parameter name="Spacing" type="double" value="3"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{112.047, 30.023, 0}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Thickness" type="double" value="2"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{3, -60, -60}"/>
      <Parameter name="Edge U" type="Array(double)" value="{0, 120, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 0, 120}"/>
      <Parameter name="Cells U" type="int" value="12"/>
      <Parameter name="Cells V" type="int" value="12"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="edge u0">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="plate_u0"/>
    </ParameterList>
    <ParameterList name="edge u1">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="plate_u1"/>
    </ParameterList>
    <ParameterList name="edge v0">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="plate_v0"/>
    </ParameterList>
    <ParameterList name="edge v1">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="plate_v1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="strike">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate}"/>
      <Parameter name="Damping" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <Parameter name="Linear Viscosity" type="double" value="0.2"/>
    <Parameter name="Quadratic Viscosity" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
