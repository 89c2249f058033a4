<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="One SPH particle onto the free edge of a fixed rigid shell plate, in its plane (theory.md eq. (50a))"/>
  <!-- A particle of contact thickness r = 0.5 mm (spacing 1 mm) at 20 m/s in the plane of a
       rigid shell plate 1 mm thick ([-10, 0] x [-10, 10] at z = 0, 1 mm cells), straight at its
       free edge x = 0. It meets the rounded edge (50a) at r + t/2 = 1 mm from the edge line and
       an undamped spring sends it back at 20 m/s. Without the rounding it is free until its
       centre is within the faces' 2 % extension (0.01 mm from the edge) and then 1 mm deep at
       once. -->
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
      <Parameter name="Lower Corner" type="Array(double)" value="{1.5, -0.2, -0.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2.5, 0.8, 0.5}"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{-20, 0, 0}"/>
    </ParameterList>
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Thickness" type="double" value="1"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{-10, -10, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{10, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 20, 0}"/>
      <Parameter name="Cells U" type="int" value="10"/>
      <Parameter name="Cells V" type="int" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="edge">
      <Parameter name="Type" type="string" value="Particles to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{ball}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{block}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.3"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>
