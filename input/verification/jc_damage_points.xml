<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Johnson-Cook damage: the Ti-6Al-4V material of tests/unit/JohnsonCookDamageTest.cpp"/>
  <!-- The titanium of input/fan_birdstrike_titanium.xml with its full Johnson-Cook damage
       (D1 = -0.09, D2 = 0.25, D3 = -0.5, D4 = 0.014, D5 = 3.87; see that input for the
       sources). The test drives particles of this material directly (strain rate, density for
       the pressure, the temperature held) through uniaxial tension, shear and
       equibiaxial tension at two temperatures; the part only makes the input a complete run. -->
  <ParameterList name="Materials">
    <ParameterList name="titanium">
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
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="titanium"/>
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
