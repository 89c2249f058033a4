<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="An elastic-plastic SPH ball, read from an Exodus SPHERE block, striking a rigid wall"/>
  <ParameterList name="Mesh">
    <!-- Written by the build: shrike-mesh input/meshes/ball.xml -o input/meshes/ball.e -->
    <Parameter name="File" type="string" value="meshes/ball.e"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic-Plastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.33"/>
      <Parameter name="Yield Stress" type="double" value="0.3"/>
      <Parameter name="Tangent Modulus" type="double" value="0.7"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="ball">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Block" type="string" value="ball"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{200, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="wall">
      <Parameter name="Type" type="string" value="Rigid Wall"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Normal" type="Array(double)" value="{-1, 0, 0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time"> <Parameter name="End Time" type="double" value="0.05"/> </ParameterList>
  <ParameterList name="Output"> <Parameter name="Interval" type="double" value="0.005"/> </ParameterList>
</ParameterList>
