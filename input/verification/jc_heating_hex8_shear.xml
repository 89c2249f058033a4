<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Johnson-Cook heating by plastic work: hex8 in shear"/>
  <!-- A 1 x 1 x 1 mm hex8 (one element: at 2 ranks one rank holds it, the other none) in simple shear to a shear strain of 1: its y = 0 face held, its y = 1 face moved along x at 1 m/s for 1 ms, every node prescribed. tests/unit/JohnsonCookHeatingTest.cpp compares its temperature with T_room + T* (T_melt - T_room), T* = 1 - exp(-k ep), at the plastic strain it reached. -->
  <ParameterList name="Materials">
    <!-- A Johnson-Cook material made for an analytic heating curve (theory.md eq. (26b)):
         titanium's A, density and elasticity (input/fan_birdstrike_titanium.xml), no hardening
         (B = 0) and no rate term (C = 0), linear softening (M = 1), and a specific heat of 141
         J/(kg K), about a quarter of titanium's, so that the plastic work heats it strongly:
         q = A (1 - T*) while it flows and dT* / dep = k (1 - T*), k = chi A / (rho c_p
         (T_melt - T_room)) = 0.9 x 1.098 / (4.428e-6 x 141 x 1585) = 0.9986, hence
         T* = 1 - exp(-k ep). -->
    <ParameterList name="adiabatic">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="4.428e-6"/>
      <Parameter name="Young's Modulus" type="double" value="113.8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
      <Parameter name="A" type="double" value="1.098"/>
      <Parameter name="M" type="double" value="1"/>
      <Parameter name="Melt Temperature" type="double" value="1878"/>
      <Parameter name="Room Temperature" type="double" value="293"/>
      <Parameter name="Specific Heat" type="double" value="141"/>
      <Parameter name="Taylor-Quinney" type="double" value="0.9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="cube">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="adiabatic"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1, 1, 1}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 1, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="held">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_ymin"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
    </ParameterList>
    <ParameterList name="sheared">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="cube_ymax"/>
      <Parameter name="Velocity" type="Array(double)" value="{1, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.25"/>
  </ParameterList>
</ParameterList>
