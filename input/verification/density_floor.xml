<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Density floor (theory.md eq. 28a): a fluid cube in free expansion"/>
  <!-- A 6 x 6 x 6 cube of the bird's fluid (Mie-Gruneisen, no tension), 1 mm lattice. The test
       (tests/unit/SphDensityFloorTest.cpp) gives it the velocity v = k (x - centre) after the
       setup, k = 30 /ms: div v = 90 /ms, so continuity drives the density down by e^-90t until
       the particles lose their neighbours (support 2 HMAX h0 = 4.8 mm; the spacing reaches it at
       about 0.05 ms); the floor, 10 % of the material density here, is reached on the way
       (without it the density stops at 6 %, where the last neighbours are lost). -->
  <ParameterList name="Materials">
    <ParameterList name="water">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1.0e-6"/>
      <Parameter name="Pressure Cutoff" type="double" value="0"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Mie-Gruneisen"/>
        <Parameter name="C" type="double" value="1500"/>
        <Parameter name="S1" type="double" value="2.56"/>
        <Parameter name="Gamma0" type="double" value="0.5"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="cube">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="water"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{6, 6, 6}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <Parameter name="Min Density Ratio" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.08"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.04"/>
  </ParameterList>
</ParameterList>
