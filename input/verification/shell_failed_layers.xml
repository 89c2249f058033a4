<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Failed Layers: a Johnson-Cook shell in bending with stretching, its layers failing from the top fibre"/>
  <!-- One SHELL4, 1 x 1 mm, 1 mm thick, 5 Gauss layers (z = 0, +-0.2692, +-0.4531 mm), every
       node's motion prescribed: the x = 0 edge fixed (translations and rotations), the x = 1
       edge moving at v = 1 mm/ms in x and turning at Omega = 1 rad/ms about y, y and z held
       everywhere. The element stays flat; its layer k stretches at
       d_xx = (v + z_k Omega) / L(t), L = 1 + v t (theory.md eq. (39): d + z kappa), with
       d_yy = 0 (plane strain in y, plane stress in z), so every layer is in tension and follows
       the same strain path, (1 + z_k Omega / v) ln L, only faster the higher it lies. With the
       Johnson-Cook rate term off (C = 0) the response of a layer depends on that strain alone:
       the layers fail one after another from the top, each at the same total strain, and the
       element erodes when 'Failed Layers' of them have (theory.md §3.3, eq. (61)).
       tests/unit/ShellFailedLayersTest.cpp runs it with Failed Layers = 1, 2, 3. -->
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
      <Parameter name="RY" type="bool" value="true"/>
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
