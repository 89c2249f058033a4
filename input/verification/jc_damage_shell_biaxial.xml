<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Johnson-Cook damage: shells in equibiaxial tension (s* = 2/3)"/>
  <!-- A 1 x 1 mm SHELL4 (one element: at 2 ranks one rank holds it, the other none; 0.1 mm, 3 layers) kept flat, held in x at x = 0 and in y at y = 0, pulled at x = 1 at 1 m/s and at y = 1 at 1 m/s (strain rates 1/ms): equibiaxial (plane) stress, s* = 2/3, failure at ef = 0.08913 (theory.md eq. (59)). -->
  <ParameterList name="Materials">
    <!-- Ti-6Al-4V, Johnson-Cook strength as input/fan_birdstrike_titanium.xml (Lesuer 2000),
         isothermal, and the triaxiality part of its damage: D1 = -0.09, D2 = 0.25, D3 = -0.5
         (the titanium input's constants); D4 = D5 = 0 here so that the failure strain
         ef = D1 + D2 exp(D3 s*) depends on the triaxiality s* alone (the rate and
         temperature factors are checked at material points, tests/unit/JohnsonCookDamageTest.cpp). -->
    <ParameterList name="titanium">
      <Parameter name="Type" type="string" value="Johnson-Cook"/>
      <Parameter name="Density" type="double" value="4.428e-6"/>
      <Parameter name="Young's Modulus" type="double" value="113.8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
      <Parameter name="A" type="double" value="1.098"/>
      <Parameter name="B" type="double" value="1.092"/>
      <Parameter name="N" type="double" value="0.93"/>
      <Parameter name="C" type="double" value="0.014"/>
      <Parameter name="D1" type="double" value="-0.09"/>
      <Parameter name="D2" type="double" value="0.25"/>
      <Parameter name="D3" type="double" value="-0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="sheet">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="titanium"/>
      <Parameter name="Thickness" type="double" value="0.1"/>
      <Parameter name="Integration Points" type="int" value="3"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 1, 0}"/>
      <Parameter name="Cells U" type="int" value="1"/>
      <Parameter name="Cells V" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="flat_u0">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u0"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="X" type="bool" value="false"/>
      <Parameter name="Y" type="bool" value="false"/>
      <Parameter name="RX" type="bool" value="true"/>
      <Parameter name="RY" type="bool" value="true"/>
      <Parameter name="RZ" type="bool" value="true"/>
    </ParameterList>
    <ParameterList name="flat_u1">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u1"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="X" type="bool" value="false"/>
      <Parameter name="Y" type="bool" value="false"/>
      <Parameter name="RX" type="bool" value="true"/>
      <Parameter name="RY" type="bool" value="true"/>
      <Parameter name="RZ" type="bool" value="true"/>
    </ParameterList>
    <ParameterList name="hold_x">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u0"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Y" type="bool" value="false"/>
      <Parameter name="Z" type="bool" value="false"/>
    </ParameterList>
    <ParameterList name="hold_y">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_v0"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="X" type="bool" value="false"/>
      <Parameter name="Z" type="bool" value="false"/>
    </ParameterList>
    <ParameterList name="pull_x">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_u1"/>
      <Parameter name="Velocity" type="Array(double)" value="{1, 0, 0}"/>
      <Parameter name="Y" type="bool" value="false"/>
      <Parameter name="Z" type="bool" value="false"/>
    </ParameterList>
    <ParameterList name="pull_y">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="sheet_v1"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 1, 0}"/>
      <Parameter name="X" type="bool" value="false"/>
      <Parameter name="Z" type="bool" value="false"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.025"/>
  </ParameterList>
</ParameterList>
