<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Johnson-Cook thermal softening: materials for tests/unit/MaterialJohnsonCookTest.cpp"/>
  <!-- Steel-like constants (GPa, K, J/(kg K)); the test reads the materials and drives their
       update at single points. The part only makes the input a complete run. -->
  <ParameterList name="Materials">
    <ParameterList name="thermal">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="200"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="A" type="double" value="0.35"/>
      <Parameter name="B" type="double" value="0.275"/>
      <Parameter name="N" type="double" value="0.36"/>
      <Parameter name="C" type="double" value="0.022"/>
      <Parameter name="M" type="double" value="1.3"/>
      <Parameter name="Melt Temperature" type="double" value="1800"/>
      <Parameter name="Room Temperature" type="double" value="300"/>
      <Parameter name="Specific Heat" type="double" value="477"/>
    </ParameterList>
    <ParameterList name="isothermal">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="200"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="A" type="double" value="0.35"/>
      <Parameter name="B" type="double" value="0.275"/>
      <Parameter name="N" type="double" value="0.36"/>
      <Parameter name="C" type="double" value="0.022"/>
    </ParameterList>
    <!-- For the heating test (theory.md eq. (26b)): no hardening, no rate term, linear
         softening, a small specific heat: T* = 1 - exp(-k ep), k = chi A / (rho c_p (T_melt -
         T_room)) = 0.9 x 1.098 / (4.428e-6 x 141 x 1585) = 0.9986; the same with chi = 0.45. -->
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
    </ParameterList>
    <ParameterList name="adiabatic_half">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="4.428e-6"/>
      <Parameter name="Young's Modulus" type="double" value="113.8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
      <Parameter name="A" type="double" value="1.098"/>
      <Parameter name="M" type="double" value="1"/>
      <Parameter name="Melt Temperature" type="double" value="1878"/>
      <Parameter name="Room Temperature" type="double" value="293"/>
      <Parameter name="Specific Heat" type="double" value="141"/>
      <Parameter name="Taylor-Quinney" type="double" value="0.45"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="thermal"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2, 2, 2}"/>
      <Parameter name="Spacing" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.001"/>
  </ParameterList>
</ParameterList>
