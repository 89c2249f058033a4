<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Solid to SPH: a rigid hex8 projectile perforating a hex8 aluminium plate whose failed elements become debris particles"/>
  <!-- issue 20 part 2 (theory.md §4.6): eroding_rigid_perforation.xml with the plate's failed
       elements turned into particles (the SPH part 'debris', Generate = 'Converted'), which
       the eroding plate and the projectile meet through 'Particles to Surface'. A closed
       system: mass and momentum are conserved to round-off through every conversion. -->
  <!-- issue 17 part 3 (theory.md §5.5, eqs. (75)-(76)): a free rigid steel block 4 x 4 x 6 mm
       (4 x 4 x 6 hex8, 0.75 g) at 600 m/s onto the free J2 aluminium plate of
       eroding_perforation.xml (16 x 16 x 4 mm, 16 x 16 x 4 hex8, h = 1 mm, erosion at a
       plastic strain of 0.3). 'Nodes to Surface' with 'Eroding': the plate's nodes (all of
       them: erosion exposes the inner ones) are slaves on the projectile's faces and leave the
       contact once they belong to no live element; 'Symmetric' adds the projectile's nodes on
       the plate's eroding surface, so its corners cannot cut through the plate. The mesh study
       (docs/verification.md) refines the plate to 24 x 24 x 6 and 32 x 32 x 8, the projectile
       kept. The block sits off the plate's node lines (0.01, 0.02 mm) so that its edges do not
       fall on them. -->
  <ParameterList name="Materials">
    <ParameterList name="rigid steel">
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
    </ParameterList>
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic-Plastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Yield Stress" type="double" value="0.3"/>
      <Parameter name="Tangent Modulus" type="double" value="0.5"/>
      <Parameter name="Erosion Plastic Strain" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="projectile">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="rigid steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-1.99, -1.98, 0.3}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2.01, 2.02, 6.3}"/>
      <Parameter name="Cells" type="Array(double)" value="{4, 4, 6}"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -600}"/>
      <ParameterList name="Rigid Body">
        <Parameter name="Motion" type="string" value="Free"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-8, -8, -4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{8, 8, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{16, 16, 4}"/>
    </ParameterList>
    <ParameterList name="debris">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Converted"/>
      <Parameter name="Source Part" type="string" value="plate"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="impact">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{plate}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{projectile}"/>
      <Parameter name="Symmetric" type="bool" value="true"/>
      <Parameter name="Eroding" type="bool" value="true"/>
      <!-- The rigid faces take the soft term s m / dt^2 alone (theory.md eq. (51)): at the
           default s = 0.1 a plate node at 600 m/s runs past the depth a face takes (half an
           element) before the spring stops it, and the projectile passes through the intact
           plate (residual -587 m/s, nothing eroded); s = 0.5 stops it within a step or two
           (s = 1, at the stability cap, broke the energy balance by 8 % on the medium mesh). -->
      <Parameter name="Soft Scale" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="debris">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{debris}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate, projectile}"/>
      <Parameter name="Eroding" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.03"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.003"/>
  </ParameterList>
</ParameterList>
