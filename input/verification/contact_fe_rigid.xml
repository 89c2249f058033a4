<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Hex8 block on a rigid plate (FE-FE contact, issue 6)"/>
  <!-- The block of contact_fe_block.xml at 20 m/s onto a fixed rigid plate (a rigid body with
       zero prescribed motion): one-way node-to-face contact (block nodes on the plate faces, soft
       stiffness only); the elastic block rebounds, its energy stays within 1 % and its nodes stay
       out of the plate. Soft Scale 0.05 (default 0.1: energy error 1.6 % at the default, see
       docs/verification.md). -->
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
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-5, -5, 0.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, 6.5}"/>
      <Parameter name="Cells" type="Array(double)" value="{5, 5, 3}"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -20}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-15, -15, -4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{15, 15, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{10, 10, 2}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="impact">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{block}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate}"/>
      <Parameter name="Soft Scale" type="double" value="0.05"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.04"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.0025"/>
  </ParameterList>
</ParameterList>
