<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Elastic wave in a slender SPH bar struck at one end (VERIFICATION.md case 5)"/>
  <!-- A bar of 3 x 3 particles across and 160 along x, and a two-layer "striker" at its x = 0
       end driven at 1 m/s along x (lateral motion free), so that a compressive step of strain
       V/c0 = 2e-4 runs down the bar. The front should travel at the bar speed
       c0 = sqrt(E/rho) = 5091.8 mm/ms, not at the dilatational speed 5907 mm/ms: the bar is
       3 mm across and the front is read at stations 20-120 mm from the end. -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="striker">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-2, -1.5, -1.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0, 1.5, 1.5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
    <ParameterList name="bar">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, -1.5, -1.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{160, 1.5, 1.5}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="strike">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="striker"/>
      <Parameter name="Velocity" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Y" type="bool" value="false"/>
      <Parameter name="Z" type="bool" value="false"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- A bar 3 particles across is all surface: every particle's kernel is cut by the free
         sides, and the uncorrected momentum sum makes the bar about 27 % too soft (-14.6 % in
         wave speed). The renormalized form (LS-DYNA FORM=1, theory.md eq. 13c) corrects each
         kernel gradient by B^{-1} and recovers sqrt(E/rho). -->
    <Parameter name="Form" type="string" value="Renormalized"/>
  </ParameterList>
  <ParameterList name="Time">
    <!-- The front reaches the last station (120 mm) at 0.0236 ms; the reflection from the free
         end (160 mm) returns there at 0.039 ms. -->
    <Parameter name="End Time" type="double" value="0.03"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.003"/>
  </ParameterList>
</ParameterList>
