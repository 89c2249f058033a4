<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A hex8 block sliding on a shell with Coulomb friction (FE-FE contact): deceleration mu g"/>
  <!-- friction_slide.xml with the block made of hex8 (10 x 10 x 4 mm, 5 x 5 x 2 elements) and
       'Nodes to Surface': the block's bottom nodes rest on the held steel shell plate (upper
       face z = 0.5) under gravity g = 0.01 mm/ms^2, sliding at 0.05 mm/ms along x with
       mu = 0.3. Coulomb: the block decelerates at mu g = 3e-3 mm/ms^2 and stops after
       v0 / (mu g) = 16.7 ms. -->
  <ParameterList name="Materials">
    <ParameterList name="rubber">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="1e-6"/>
      <Parameter name="Young's Modulus" type="double" value="0.01"/>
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
      <Parameter name="Material" type="string" value="rubber"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-5, -5, 0.5}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{5, 5, 4.5}"/>
      <Parameter name="Cells" type="Array(double)" value="{5, 5, 2}"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0.05, 0, 0}"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Thickness" type="double" value="1.0"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{-20, -15, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{40, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 30, 0}"/>
      <Parameter name="Cells U" type="int" value="8"/>
      <Parameter name="Cells V" type="int" value="6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="held plate">
      <Parameter name="Type" type="string" value="Velocity"/>
      <Parameter name="Set" type="string" value="plate"/>
      <Parameter name="Velocity" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="RX" type="bool" value="true"/>
      <Parameter name="RY" type="bool" value="true"/>
      <Parameter name="RZ" type="bool" value="true"/>
    </ParameterList>
    <ParameterList name="gravity">
      <Parameter name="Type" type="string" value="Gravity"/>
      <Parameter name="Acceleration" type="Array(double)" value="{0, 0, -0.01}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="slide">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{block}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{plate}"/>
      <Parameter name="Static Friction" type="double" value="0.3"/>
      <Parameter name="Dynamic Friction" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="20"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="1"/>
    <Parameter name="History Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>
