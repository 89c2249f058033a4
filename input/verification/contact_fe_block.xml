<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Hex8 block on a free elastic hex8 plate (FE-FE contact, issue 6)"/>
  <!-- An aluminium block 10 x 10 x 6 mm (5 x 5 x 3 hex8, 2 mm) at 20 m/s onto a free steel plate
       30 x 30 x 4 mm (30 x 30 x 4 hex8, 1 mm), 0.5 mm apart, no supports. Node-to-face penalty
       contact, symmetric (block nodes on plate faces and plate nodes on block faces): the
       momentum of the system must stay constant to round-off, its energy (kinetic + internal +
       hourglass + contact) within 1 %, the largest penetration a small fraction of the element
       size. The block is off the plate's grid (no plate node under a block edge: there the nearest face is
       a tie between the bottom and the side face, decided by round-off).
       Penalty and Soft Scale 0.02 (the defaults are 0.1): the energy error of a penalty impact
       grows with k dt^2 / m (a flat face lands on 100 springs within one step); at the defaults
       it is 2.4 % (docs/verification.md). -->
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="210"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-4.7, -4.8, 0.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5.3, 5.2, 6.5}"/>
      <Parameter name="Cells" type="Array(double)" value="{5, 5, 3}"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -20}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-15, -15, -4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{15, 15, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{30, 30, 4}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="impact">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{block}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate}"/>
      <Parameter name="Symmetric" type="bool" value="true"/>
      <Parameter name="Penalty Scale" type="double" value="0.02"/>
      <Parameter name="Soft Scale" type="double" value="0.02"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.05"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.0025"/>
  </ParameterList>
</ParameterList>
