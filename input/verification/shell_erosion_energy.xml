<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Eroded energies of shells: a spinning J2 shell strip torn apart at its centre"/>
  <!-- A free steel SHELL4 strip, 20 x 2 mm (20 x 2 elements, 1 mm thick, 3 layers), started
       spinning in its plane at 40 rad/ms about its centre (tips at 400 m/s): the centrifugal
       load rho omega^2 (L/2)^2 / 2 = 0.63 GPa at the centre is twice the yield stress, so the
       strip yields there and its elements erode at the erosion strain 0.05. No boundary
       condition, no contact: the energy stays in the kinetic, internal and hourglass terms.
       tests/unit/ShellErodedEnergyTest.cpp checks that the eroded shells' mass and energies
       (eroded_mass, eroded_kinetic_energy, eroded_internal_energy, theory.md eq. (73)) are
       the eroded share of the totals and close the balance (eq. (74)). -->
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
    <ParameterList name="strip">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Thickness" type="double" value="1.0"/>
      <Parameter name="Integration Points" type="int" value="3"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Origin" type="Array(double)" value="{-10, -1, 0}"/>
      <Parameter name="Edge U" type="Array(double)" value="{20, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 2, 0}"/>
      <Parameter name="Cells U" type="int" value="20"/>
      <Parameter name="Cells V" type="int" value="2"/>
      <Parameter name="Initial Angular Velocity" type="Array(double)" value="{0, 0, 40}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.05"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.005"/>
  </ParameterList>
</ParameterList>
