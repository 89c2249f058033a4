<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Bird strike on a rotating fan (small model), hybrid bird: 1.8 kg hex8 bird whose failing elements become SPH particles, at 150 m/s, rigid fan at 3500 rpm"/>
  <!-- Units: mm, ms, kg (m/s = mm/ms, kN, GPa, J). The LOGOS paper's case (section 3 of the
       seed): a bird striking a rotating jet-engine fan. The fan (input/meshes/fan.xml, made by
       shrike-mesh at build time): 24 flat twisted blades, hub radius 300 mm, tip radius 900 mm,
       chord 250 mm, thickness 6 mm (3 hex8 through it), stagger 25 deg at the hub to 60 deg at
       the tip, on a hub ring; 18,432 hex8. Rigid, density 4.45e-6 kg/mm^3 (the paper's),
       prescribed rotation at 3500 rpm about +x. The bird: the paper's gas-dynamic
       Mie-Gruneisen model, a cylinder with hemispherical ends, L/D = 2, D = 111.2 mm
       (1.8 kg), 5.5 mm lattice (about 10,900 particles), flying along +x at 150 m/s at
       mid-span (r = 600 mm), its nose 5 mm ahead of the blades' leading edges there.
       VARIANT (issue 7): the same fan and flight as input/fan_birdstrike.xml, but the bird is
       Lagrangian: hex8 elements (shrike-mesh's 'Hex Bird' mapping, 5.56 mm elements, 16,000
       hex8) of the same Mie-Gruneisen fluid, in node-to-surface contact with the blades and
       the hub; every bird node is a slave (eroded elements expose inner nodes). Elements whose
       time step falls below 3.4e-4 ms (half the initial 6.75e-4 ms) or that invert are eroded (no stress; their mass stays on
       their nodes, which stay in contact): the LS-DYNA Lagrangian-bird practice (TSMIN). For
       the SPH-versus-Lagrangian comparison of docs/fan_birdstrike.md.
       HYBRID (issue 20 part 3, theory.md §4.6): input/fan_birdstrike_lagrangian.xml with each
       bird element that fails (its time step below 3.4e-4 ms, or inverted) turned into a
       particle of the SPH part 'bird particles' (Generate = 'Converted'), which meets the fan
       and the remaining bird elements through 'Particles to Surface' (on the bird, 'Eroding':
       the faces the conversions expose join the surface).
       STATUS (2026-12-25): RUNS TO 3.3 ms, NOT YET VERIFIED. 4,175 elements convert, the
       balance holds within 0.30 %, and the fan gets the SPH bird's impulse within 2-10 %
       (docs/fan_birdstrike.md), but the 'particles on bird' contact puts energy in from about
       1.4 ms on (-5.9 kJ by 3.3 ms, 29 % of the bird's energy): see docs/status.md, issue 20. -->
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="meshes/fan.e"/>
  </ParameterList>
  <ParameterList name="Materials">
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
    <ParameterList name="fan">
      <!-- The paper's fan material density; rigid. -->
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="4.45e-6"/>
      <Parameter name="Young's Modulus" type="double" value="110"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.31"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="bird"/>
      <Parameter name="Generate" type="string" value="Bird"/>
      <Parameter name="Center" type="Array(double)" value="{-212, 600, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Diameter" type="double" value="111.2"/>
      <Parameter name="Length" type="double" value="222.4"/>
      <Parameter name="Element Size" type="double" value="5.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{150, 0, 0}"/>
      <!-- Stiffness hourglass control, Q_h = 0.03 (theory.md eqs. (63)-(65)): the energy
           balance holds within 0.33 % to 3.3 ms. The viscous form (0.03) drifted from 1.3 ms
           on (637 % at 3.3 ms: the crushed elements' modes took energy from the drive without
           bound; 0.1 went unstable after 0.5 ms). -->
      <Parameter name="Hourglass Type" type="string" value="Stiffness"/>
      <Parameter name="Hourglass Coefficient" type="double" value="0.03"/>
    </ParameterList>
    <ParameterList name="bird particles">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="bird"/>
      <Parameter name="Generate" type="string" value="Converted"/>
      <Parameter name="Source Part" type="string" value="bird"/>
    </ParameterList>
    <ParameterList name="blades">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="fan"/>
      <Parameter name="Block" type="string" value="fan_blades"/>
      <ParameterList name="Rigid Body">
        <Parameter name="Motion" type="string" value="Prescribed"/>
        <Parameter name="RPM" type="double" value="3500"/>
        <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
        <Parameter name="Center" type="Array(double)" value="{0, 0, 0}"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="hub">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="fan"/>
      <Parameter name="Block" type="string" value="fan_hub"/>
      <ParameterList name="Rigid Body">
        <Parameter name="Motion" type="string" value="Prescribed"/>
        <Parameter name="RPM" type="double" value="3500"/>
        <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
        <Parameter name="Center" type="Array(double)" value="{0, 0, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="bird on fan">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{bird}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{blades, hub}"/>
      <Parameter name="Slave Nodes" type="string" value="All"/>
    </ParameterList>
    <ParameterList name="particles on fan">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{bird particles}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{blades, hub}"/>
    </ParameterList>
    <ParameterList name="particles on bird">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{bird particles}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{bird}"/>
      <Parameter name="Eroding" type="bool" value="true"/>
      <!-- A particle is born at a crushed element's centre, a fraction of the 5.5 mm element
           from the faces of the elements left around it, while its nominal contact radius is
           1/2 (m/rho0)^(1/3) = 2.75 mm: at 1 every new particle starts deep in those faces.
           Measured to 0.35 ms (2 ranks): this contact's energy -2.3 kJ at 1, +30 J at 0.3. -->
      <Parameter name="Thickness Scale" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="FE">
    <Parameter name="Erosion Time Step" type="double" value="3.4e-4"/>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- The SPH bird's settings (input/fan_birdstrike.xml): a = 0.2, b = 1, skin 0.4 h0. -->
    <Parameter name="Linear Viscosity" type="double" value="0.2"/>
    <Parameter name="Quadratic Viscosity" type="double" value="1.0"/>
    <Parameter name="Skin" type="double" value="0.4"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="3.3"/>
  </ParameterList>
  <ParameterList name="Output">
    <!-- Frames every 0.3 ms: the paper's kinogram times 0.3, 0.6, 0.9, 1.5, ... 3.3 ms. -->
    <Parameter name="Interval" type="double" value="0.3"/>
    <Parameter name="History Interval" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
