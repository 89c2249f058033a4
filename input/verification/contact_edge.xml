<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="One SPH particle onto the edge of a fixed rigid block, along the bisector (theory.md eq. (50a))"/>
  <!-- A particle of contact thickness r = 0.5 mm (spacing 1 mm) at 20 m/s along the bisector of
       the block's convex edge (the line x = z = 0 of the block [-10, 0] x [-10, 10] x [-4, 0],
       1 mm faces). Its centre never projects on the top or the side face before it touches:
       only the rounded edge (50a) meets it, at the distance r from the edge, and an undamped
       penalty spring gives the energy back: it leaves along the bisector at 20 m/s. Without the
       rounding it is free until it reaches the faces' 2 % extension, 0.01 mm from the edge, and
       then finds itself 0.49 mm deep at once (the spring's stored energy thrown at it). -->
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
      <Parameter name="Lower Corner" type="Array(double)" value="{1.5, -0.2, 1.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2.5, 0.8, 2.5}"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{-14.142135623730951, 0, -14.142135623730951}"/>
    </ParameterList>
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-10, -10, -4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0, 10, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{10, 20, 4}"/>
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
