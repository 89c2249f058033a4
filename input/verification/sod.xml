<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Sod shock tube (VERIFICATION.md case 4): ideal gas, quasi-1D tube with symmetry planes"/>
  <!-- Toro's test 1 in consistent units: rho 1 / 0.125, p 1 / 0.1, gamma 1.4, u = 0.
       Equal-mass particles: the right state's spacing is twice the left's (density ratio 8).
       e = p / ((gamma - 1) rho): 2.5 on the left, 2.0 on the right. -->
  <ParameterList name="Materials">
    <ParameterList name="gas_left">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="1.0"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Ideal Gas"/>
        <Parameter name="Gamma" type="double" value="1.4"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="gas_right">
      <Parameter name="Type" type="string" value="Fluid"/>
      <Parameter name="Density" type="double" value="0.125"/>
      <ParameterList name="EOS">
        <Parameter name="Type" type="string" value="Ideal Gas"/>
        <Parameter name="Gamma" type="double" value="1.4"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="left">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="gas_left"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.6, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0, 0.04, 0.04}"/>
      <Parameter name="Spacing" type="double" value="0.005"/>
      <Parameter name="Initial Specific Energy" type="double" value="2.5"/>
    </ParameterList>
    <ParameterList name="right">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="gas_right"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 0.04, 0.04}"/>
      <Parameter name="Spacing" type="double" value="0.01"/>
      <Parameter name="Initial Specific Energy" type="double" value="2.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="y0"><Parameter name="Type" type="string" value="Symmetry Plane"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/><Parameter name="Normal" type="Array(double)" value="{0, 1, 0}"/></ParameterList>
    <ParameterList name="y1"><Parameter name="Type" type="string" value="Symmetry Plane"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0.04, 0}"/><Parameter name="Normal" type="Array(double)" value="{0, -1, 0}"/></ParameterList>
    <ParameterList name="z0"><Parameter name="Type" type="string" value="Symmetry Plane"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/><Parameter name="Normal" type="Array(double)" value="{0, 0, 1}"/></ParameterList>
    <ParameterList name="z1"><Parameter name="Type" type="string" value="Symmetry Plane"/>
      <Parameter name="Point" type="Array(double)" value="{0, 0, 0.04}"/><Parameter name="Normal" type="Array(double)" value="{0, 0, -1}"/></ParameterList>
  </ParameterList>
  <ParameterList name="SPH">
    <!-- The flow moves about one particle spacing every 8 steps: a wider skin saves rebuilds. -->
    <Parameter name="Skin" type="double" value="0.3"/>
    <!-- The contact discontinuity (density ratio 8, equal pressures) is an equilibrium of the
         (p_i + p_k)/(rho_i rho_k) form, not of p_i/rho_i^2 + p_k/rho_k^2 (theory.md eq. 13b). -->
    <Parameter name="Form" type="string" value="Fluid"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.2"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.05"/>
    <Parameter name="Progress Interval" type="double" value="30"/>
  </ParameterList>
</ParameterList>
