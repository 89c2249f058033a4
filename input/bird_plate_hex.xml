<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Wilbeck bird strike with the bird meshed as hex8 elements (8 mm) and turned into SPH particles at set-up"/>
  <!-- input/bird_plate_coarse.xml with its lattice bird replaced by input/meshes/bird_hex_coarse.e,
       a HEX8 mesh of the same bird, each element one particle (Generate = 'Hex Block', issue 20
       part 1): each particle carries its element's volume and mass, at its centroid. -->
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="meshes/bird_hex_coarse.e"/>
  </ParameterList>
  <!-- Units: mm, ms, kg (velocity m/s = mm/ms, force kN, stress GPa, energy J).
       The bird: the LOGOS paper's gas-dynamic Mie-Gruneisen model (rho0 = 1e-6 kg/mm^3,
       C = 1500 m/s, S1 = 2.56, S2 = -1.986, S3 = 0.2268, gamma0 = 0.5), a cylinder with
       hemispherical ends, L/D = 2, D = 111.2 mm (1.309 D^3 rho0 = 1.8 kg).
       Wilbeck's theory (VERIFICATION.md): impulse m u0 = 208.8 N s (kN ms), steady force
       rho0 A u0^2 = 130.7 kN for about L/u0 = 1.92 ms, Hugoniot pressure P_H = rho0 Us u0 =
       0.2067 GPa (Us = 1782 m/s), stagnation pressure rho0 u0^2 / 2 = 6.7 MPa. -->
  <ParameterList name="Materials">
    <ParameterList name="rigid steel">
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
    </ParameterList>
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1.0e-6"/>
      <!-- A bird does not carry tension: without the cutoff the EOS's tension branch holds
           the spreading bird together and the kinetic energy ends up as heat. -->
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
      <Parameter name="Generate" type="string" value="Hex Block"/>
      <Parameter name="Block" type="string" value="bird"/>
      <Parameter name="Particles Per Edge" type="int" value="1"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{116, 0, 0}"/>
    </ParameterList>
    <ParameterList name="plate">
      <!-- A fixed rigid plate 500 x 500 x 20 mm, its struck face at x = 0. -->
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="rigid steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, -250, -250}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{20, 250, 250}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 20, 20}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="strike">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate}"/>
      <!-- Viscous contact damping, 20 % of critical (theory.md eq. 52a): damps the ringing of
           the particle layer on the penalty spring (the probe's peaks, docs/verification.md). -->
      <Parameter name="Damping" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- Lower artificial viscosity than Monaghan's shock values (a = 1, b = 2): the bird's
         flow after the initial shock is a smooth stagnation-point flow that a = 1 damps away
         (Wilbeck steady force -16 %, kinetic energy kept 29 %; with these 13 %, 56 %). -->
    <Parameter name="Linear Viscosity" type="double" value="0.2"/>
    <Parameter name="Quadratic Viscosity" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="2.6"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.1"/>
    <Parameter name="History Interval" type="double" value="0.005"/>
  </ParameterList>
</ParameterList>
