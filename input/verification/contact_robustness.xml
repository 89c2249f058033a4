<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Contact robustness: water spheres on a rigid cube's corner, edge and face junction, and a fast one on a thin plate"/>
  <!-- Units mm, ms, kg. A rigid cube (10 mm, 2 x 2 x 2 hex8: its faces meet at edges, corners and
       at the node in the middle of each side, shared by four faces) and a rigid plate 1 mm thick
       (one element through it). Water spheres (radius 2 mm, 0.5 mm lattice, 257 particles each)
       strike at 200 m/s the corner (5, 5, 5) along the diagonal, the edge point (-5, -2.5, 5)
       at 45 degrees, and the node (0, 0, -5) where four faces meet, along the normal; a fourth
       strikes the thin plate at 1,000 m/s. The contact searches only every 50 steps (and a
       wide SPH skin avoids re-sorts, which would search too), so the velocity part of its
       search margin is what keeps the candidates (theory.md §5.3).
       ContactRobustness checks that no particle passes a face: none deeper inside the cube
       than half its element, none deeper in the plate than half its thickness, none through
       it, none inside at the end. -->
  <ParameterList name="Materials">
    <ParameterList name="water">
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
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="corner">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="water"/>
      <Parameter name="Generate" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{6.732051, 6.732051, 6.732051}"/>
      <Parameter name="Radius" type="double" value="2"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{-115.470054, -115.470054, -115.470054}"/>
    </ParameterList>
    <ParameterList name="edge">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="water"/>
      <Parameter name="Generate" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-7.121320, -2.500000, 7.121320}"/>
      <Parameter name="Radius" type="double" value="2"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{141.421356, 0.000000, -141.421356}"/>
    </ParameterList>
    <ParameterList name="junction">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="water"/>
      <Parameter name="Generate" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{0.000000, 0.000000, -8.000000}"/>
      <Parameter name="Radius" type="double" value="2"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0.000000, 0.000000, 200.000000}"/>
    </ParameterList>
    <ParameterList name="fast">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="water"/>
      <Parameter name="Generate" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{15.000000, 0.000000, 0.000000}"/>
      <Parameter name="Radius" type="double" value="2"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{1000.000000, 0.000000, 0.000000}"/>
    </ParameterList>
    <ParameterList name="cube">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-5, -5, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, 5}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 2, 2}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{20, -5, -5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{21, 5, 5}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 2, 2}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="impact">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Master Parts" type="Array(string)" value="{cube, plate}"/>
      <Parameter name="Search Interval" type="int" value="50"/>
      <Parameter name="Damping" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- A Verlet skin of 20 h (12 mm) keeps the neighbour lists, and with them the particles'
         order, for the whole approach: no re-sort triggers an extra contact search, so the
         searches are 50 steps apart and only the search margin's velocity term keeps the fast
         sphere's faces listed. -->
    <Parameter name="Skin" type="double" value="20"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.05"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.005"/>
    <Parameter name="History Interval" type="double" value="0.001"/>
  </ParameterList>
</ParameterList>
