<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="One SPH particle inside a rigid block, met by a face it is already behind (theory.md eq. (52b))"/>
  <!-- A particle (contact thickness r = 0.25 mm) inside a fixed rigid block [-20, 0] x
       [-1.5, 1.5] x [-3, 0] of 2 x 3 x 3 elements 10 x 1 x 1 mm, in the middle of its
       cross-section (no exterior face within 1.5 mm; those faces take 0.5 mm), moving +x at
       20 m/s from the plane between the two elements. The end face x = 0 takes penetrations
       to half its element's 10 mm; the particle enters that face's candidate list (its box
       grown by the search margin) 0.5 mm from it, already 0.75 mm deep: a gap that no approach
       over one step made. The contact history (52b) keeps it as an offset, the spring
       gets nothing, and the particle leaves through the end face at 20 m/s. Without the history
       the stored spring (k = s m / dt^2) throws it back at several km/s, the fan's thrown
       particles (docs/fan_birdstrike.md). -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="ball">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-10.25, -0.25, -1.75}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{-9.75, 0.25, -1.25}"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{20, 0, 0}"/>
    </ParameterList>
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-20, -1.5, -3}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0, 1.5, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 3, 3}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="inside">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{ball}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{block}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.6"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>
