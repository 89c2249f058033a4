<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Failed Layers: a Johnson-Cook shell in bending with stretching, its layers failing from the top fibre"/>
  <!-- A bad input: the bending edge's Angular Velocity has a y component, but RY is not set. -->
  <ParameterList name="Materials">
    <!-- Ti-6Al-4V as input/verification/jc_damage_shell_uniaxial.xml, without the rate term. -->
    <ParameterList name="titanium">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="4.428e-6"/>
      <Parameter name="Young's Modulus" type="double" value="113.8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
      <Parameter name="A" type="double" value="1.098"/>
      <Parameter name="B" type="double" value="1.092"/>
      <Parameter name="N" type="double" value="0.93"/>
      <Parameter name="C" type="double" value="0"/>
      <Parameter name="D1" type="double" value="-0.09"/>
      <Parameter name="D2" type="double" value="0.25"/>
      <Parameter name="D3" type="double" value="-0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="sheet">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="titanium"/>
      <Parameter name="Thickness" type="double" value="1.0"/>
      <Parameter name="Integration Points" type="int" value="5"/>
      <Parameter name="Failed Layers" type="int" value="1"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 1, 0}"/>
      <Parameter name="Cells U" type="int" value="1"/>
      <Parameter name="Cells V" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="fixed">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u0"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="RX" type="bool" value="true"/>
      <Parameter name="RY" type="bool" value="true"/>
      <Parameter name="RZ" type="bool" value="true"/>
    </ParameterList>
    <ParameterList name="bent">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u1"/>
      <Parameter name="Velocity" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="RX" type="bool" value="true"/>
      <Parameter name="RZ" type="bool" value="true"/>
      <Parameter name="Angular Velocity" type="Array(double)" value="{0, 1, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.12"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
