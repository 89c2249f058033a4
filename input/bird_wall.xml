<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A 1.8 kg SPH bird striking a rigid wall at 116 m/s (the default scripts/run case)"/>
  <!-- Units: mm, ms, kg (velocity m/s = mm/ms, force kN, stress GPa, energy J).
       The bird: the LOGOS paper's gas-dynamic Mie-Gruneisen model (rho0 = 1e-6 kg/mm^3,
       C = 1500 m/s, S1 = 2.56, S2 = -1.986, S3 = 0.2268, gamma0 = 0.5), a cylinder with
       hemispherical ends, L/D = 2, D = 111.2 mm (1.309 D^3 rho0 = 1.8 kg). -->
  <ParameterList name="Materials">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1.0e-6"/>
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
      <Parameter name="Center" type="Array(double)" value="{-117, 0, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Diameter" type="double" value="111.2"/>
      <Parameter name="Length" type="double" value="222.4"/>
      <Parameter name="Spacing" type="double" value="5.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{116, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Rigid Wall"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Normal" type="Array(double)" value="{-1, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>
