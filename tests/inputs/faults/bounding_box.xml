<ParameterList name="Shrike">
  <!-- A fault (issue 8): a particle box flying at 1000 m/s in +x leaves the bounding box
       (upper x = 3.2 mm) after a few steps: the run stops with exit code 2, naming the particle,
       its part, position and velocity, after a last output frame and history row. -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
      <Parameter name="Spacing" type="double" value="0.5"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{1000, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Limits">
    <Parameter name="Bounding Box Lower Corner" type="Array(double)" value="{-10, -10, -10}"/>
    <Parameter name="Bounding Box Upper Corner" type="Array(double)" value="{3.2, 10, 10}"/>
  </ParameterList>
</ParameterList>
