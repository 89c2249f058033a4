<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Element erosion: a J2 shell strip pulled apart"/>
  <!-- A steel strip 40 x 4 mm, 1 mm thick (20 x 2 SHELL4, 3 layers), elastic-plastic (yield 0.3 GPa, nearly
       flat hardening), held at x = 0 and pulled at x = 40 at 20 m/s: the plastic strain
       grows until elements reach the erosion strain 0.05 and are eroded (STATUS 1, no
       stress), while the others stay below it. -->
  <ParameterList name="Materials">
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Elastic-Plastic"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="210"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Yield Stress" type="double" value="0.3"/>
      <Parameter name="Tangent Modulus" type="double" value="0.5"/>
      <Parameter name="Erosion Plastic Strain" type="double" value="0.05"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="bar">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Thickness" type="double" value="1.0"/>
      <Parameter name="Integration Points" type="int" value="3"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{0, -2, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{40, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 4, 0}"/>
      <Parameter name="Cells U" type="int" value="20"/>
      <Parameter name="Cells V" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="held">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="bar_u0"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
    </ParameterList>
    <ParameterList name="pulled">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="bar_u1"/>
      <Parameter name="Velocity" type="Array(double)" value="{20, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.2"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.02"/>
  </ParameterList>
</ParameterList>
