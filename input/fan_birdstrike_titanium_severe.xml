<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Bird strike on a rotating fan (small model), deformable titanium blades, severe case: 1.8 kg SPH bird at 250 m/s aimed at r = 750 mm, rigid hub at 3500 rpm"/>
  <!-- Units: mm, ms, kg (m/s = mm/ms, kN, GPa, J). The LOGOS paper's case (section 3 of the
       seed): a bird striking a rotating jet-engine fan. The fan (input/meshes/fan.xml, made by
       shrike-mesh at build time): 24 flat twisted blades, hub radius 300 mm, tip radius 900 mm,
       chord 250 mm, thickness 6 mm (3 hex8 through it), stagger 25 deg at the hub to 60 deg at
       the tip, on a hub ring; 18,432 hex8. Rigid, density 4.45e-6 kg/mm^3 (the paper's),
       prescribed rotation at 3500 rpm about +x. The bird: the paper's gas-dynamic
       Mie-Gruneisen model, a cylinder with hemispherical ends, L/D = 2, D = 111.2 mm
       (1.8 kg), 5.5 mm lattice (about 10,900 particles), flying along +x at 150 m/s at
       mid-span (r = 600 mm), its nose 5 mm ahead of the blades' leading edges there.
       SEVERE CASE (issue 17 part 5): input/fan_birdstrike_titanium.xml with the bird at 250 m/s
       instead of 150, aimed at r = 750 mm instead of 600 (the outer span, nearer the tips,
       where the blades are slenderer and move faster: 288 m/s against 230), its nose 5 mm ahead
       of the leading edges there (the chord at 51.25 deg stagger: leading edge at x = -78.2 mm).
       Everything else is the same, the pre-load too (its state written under another name).
       VARIANT (issue 7): the same mesh and bird as input/fan_birdstrike.xml, but the blades are
       deformable hex8 Ti-6Al-4V (Johnson-Cook, below), their root nodes (node set
       fan_blades_root, the root face at r = 300 mm) tied to the rigid hub, which rotates at
       3500 rpm; the blades start with the rigid rotation's velocity v = omega x x.
       PRE-STRESS (issue 17, theory.md §4.5): the 'Preload' section relaxes the blades to their
       centrifugally stretched state at 3500 rpm before the bird is released (dynamic
       relaxation, 20,200 steps to the tolerance 1e-3, about 145 s on 2 ranks); the run starts
       from it and the tips no longer ring (without it they swing 0 ... 1.3 mm radially). The
       relaxed state is written to fan_titanium.preload.h5 in the output directory: a study of
       bird speeds can replace 'Write State' by 'Read State' naming that file. No blade-hub or
       blade-blade contact. The titanium has Johnson-Cook damage (below): an
       element fails and erodes at damage 1 (theory.md eqs. (58)-(62)); the contact's surface
       follows the erosion ('Eroding', theory.md §5.5). -->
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
    <ParameterList name="titanium">
      <!-- Ti-6Al-4V, Johnson-Cook strength: A, B, n, C, m of Lesuer, "Experimental
           investigations of material models for Ti-6Al-4V titanium and 2024-T3 aluminum",
           DOT/FAA/AR-00/25 (2000), as used by Kay, "Failure modeling of titanium 6Al-4V and
           aluminum 2024-T3 with the Johnson-Cook material model", DOT/FAA/AR-03/57 (2003):
           A = 1.098 GPa, B = 1.092 GPa, n = 0.93, C = 0.014 (reference rate 1/s), m = 1.1,
           T_melt = 1878 K, T_room = 293 K; rho = 4428 kg/m^3, E = 113.8 GPa, nu = 0.342,
           c_p = 580 J/(kg K) (Kay's table). The EOS is the linear bulk response from E and nu.
           Damage (theory.md eqs. (58)-(62)): D1 = -0.09, D2 = 0.25, D3 = -0.5, D4 = 0.014,
           D5 = 3.87, the Johnson-Cook fracture constants of Ti-6Al-4V usually credited to
           Johnson and Holmquist (1989) through Lesuer (2000) and Kay (2003); checked here in
           Distefano et al., Procedia Structural Integrity 41 (2022) 470-485, Table 7 (citing
           Zhang et al. 2015), https://fis.cld.bz/PSI-Issue-41/449 . The original reports were
           not available to check. ef = D1 + D2 exp(D3 s*) is 0.16 in shear, 0.122 in uniaxial
           tension, 0.089 in equibiaxial tension; it reaches 0 at s* = 2.04 (beyond: the
           'Minimum Failure Strain' floor, 1e-6). -->
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="4.428e-6"/>
      <Parameter name="Young's Modulus" type="double" value="113.8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
      <Parameter name="A" type="double" value="1.098"/>
      <Parameter name="B" type="double" value="1.092"/>
      <Parameter name="N" type="double" value="0.93"/>
      <Parameter name="C" type="double" value="0.014"/>
      <Parameter name="Reference Strain Rate" type="double" value="1e-3"/>
      <Parameter name="M" type="double" value="1.1"/>
      <Parameter name="Melt Temperature" type="double" value="1878"/>
      <Parameter name="Room Temperature" type="double" value="293"/>
      <Parameter name="Specific Heat" type="double" value="580"/>
      <Parameter name="D1" type="double" value="-0.09"/>
      <Parameter name="D2" type="double" value="0.25"/>
      <Parameter name="D3" type="double" value="-0.5"/>
      <Parameter name="D4" type="double" value="0.014"/>
      <Parameter name="D5" type="double" value="3.87"/>
    </ParameterList>
    <ParameterList name="fan">
      <!-- The paper's fan material density; rigid (the hub). -->
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="4.45e-6"/>
      <Parameter name="Young's Modulus" type="double" value="110"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.31"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="bird">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="bird"/>
      <Parameter name="Generate" type="string" value="Bird"/>
      <Parameter name="Center" type="Array(double)" value="{-194.4, 750, 0}"/>
      <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Diameter" type="double" value="111.2"/>
      <Parameter name="Length" type="double" value="222.4"/>
      <Parameter name="Spacing" type="double" value="5.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{250, 0, 0}"/>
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
    <ParameterList name="blades">
      <!-- Deformable: they start with the hub's rotation, v = omega x x, omega = 3500 rpm =
           0.36651914 rad/ms about +x; the root nodes move with the hub (listed before). -->
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="titanium"/>
      <Parameter name="Block" type="string" value="fan_blades"/>
      <Parameter name="Initial Angular Velocity" type="Array(double)" value="{0.36651914291880922, 0, 0}"/>
      <Parameter name="Rotation Center" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Tied Node Set" type="string" value="fan_blades_root"/>
      <Parameter name="Tied To" type="string" value="hub"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="bird on fan">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{bird}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{blades, hub}"/>
      <!-- The blades' elements fail at damage 1 and erode: the faces they expose join the
           surface the bird meets, theirs leave it (theory.md §5.5). -->
      <Parameter name="Eroding" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Monitors">
    <!-- Per-blade history (theory.md §7.1): tip deflection relative to the hub, root force and
         moment, largest plastic strain and damage, eroded mass of each of the 24 blades
         (columns blades_01_tip_axial ... blades_24_eroded_mass). The roots are the blades'
         'Tied Node Set', the frame the hub's rotation ('Tied To'). -->
    <ParameterList name="blades">
      <Parameter name="Type" type="string" value="Blades"/>
      <Parameter name="Part" type="string" value="blades"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Preload">
    <Parameter name="Parts" type="Array(string)" value="{blades}"/>
    <Parameter name="RPM" type="double" value="3500"/>
    <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
    <!-- 1e-3: the blades' slow untwisting converges last. With 1e-2 (8,184 steps, 48 s on 2
         ranks) the relaxed tip stretch was 10 % short (0.759 mm against 0.841) and the
         undisturbed tips drifted 5.3 % of it within 1 ms, 24 % by 3.3 ms; with 1e-3 (20,186
         steps, 145 s) 0.52 % within 1 ms (docs/fan_birdstrike.md). -->
    <Parameter name="Tolerance" type="double" value="1e-3"/>
    <Parameter name="Report Interval" type="int" value="1000"/>
    <Parameter name="Write State" type="string" value="fan_titanium_severe.preload.h5"/>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- Lower artificial viscosity than Monaghan's shock values (a = 1, b = 2): the bird's
         flow after the initial shock is a smooth stagnation-point flow that a = 1 damps away
         (Wilbeck steady force -16 %, kinetic energy kept 29 %; with these 13 %, 56 %). -->
    <Parameter name="Linear Viscosity" type="double" value="0.2"/>
    <Parameter name="Quadratic Viscosity" type="double" value="1.0"/>
    <!-- Particles thrown by the blades move fast: a wider Verlet skin (0.4 h0 instead of 0.1)
         halves the neighbour-list rebuilds (373 instead of 871 in the first 0.8 ms) and the
         run time by 30 %. -->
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
