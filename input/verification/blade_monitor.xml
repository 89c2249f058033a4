<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="Blade monitor on a small pre-stressed rotor: 3 straight steel blades at 10,000 rpm (issue 17 part 5)"/>
  <!-- input/meshes/rotor.xml (shrike-mesh's Fan with 3 straight radial blades, chord 10 mm
       along the axis x, thickness 6 mm, r0 = 100 mm to r1 = 300 mm, 20 x 2 x 1 hex8 each, on a
       hub ring). The roots (rotor_blades_root) are tied to the rigid hub turning at 10,000 rpm
       about +x; the pre-load relaxes the blades to the rotating frame's steady state, and the
       run spins them on for 0.1 ms. The blade monitor writes, per blade, the tip deflection
       relative to the hub, the root force and moment, plastic strain, damage and eroded mass.
       Static solution of a rotating bar of constant section A (PreloadTest.cpp): tip stretch
       rho omega^2 / (2 E) [r1^2 (r1 - r0) - (r1^3 - r0^3) / 3] = 0.1913 mm; the root passes to
       the hub the centrifugal force of the blade's free nodes, with lumped masses
       rho A omega^2 [(r1^2 - r0^2) / 2 - h r0 / 2] (h = 10 mm the element length; the root nodes'
       own half-element rides on the hub). tests/unit/BladeMonitorTest.cpp checks them. -->
  <ParameterList name="Mesh">
    <Parameter name="File" type="string" value="../meshes/rotor.e"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="210"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="hub">
      <Parameter name="Type" type="string" value="Rigid"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="hub">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="hub"/>
      <Parameter name="Block" type="string" value="rotor_hub"/>
      <ParameterList name="Rigid Body">
        <Parameter name="Motion" type="string" value="Prescribed"/>
        <Parameter name="RPM" type="double" value="10000"/>
        <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
        <Parameter name="Center" type="Array(double)" value="{0, 0, 0}"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="blades">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Block" type="string" value="rotor_blades"/>
      <Parameter name="Tied Node Set" type="string" value="rotor_blades_root"/>
      <Parameter name="Tied To" type="string" value="hub"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Monitors">
    <ParameterList name="blade">
      <Parameter name="Type" type="string" value="Blades"/>
      <Parameter name="Part" type="string" value="blades"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Preload">
    <Parameter name="Parts" type="Array(string)" value="{blades}"/>
    <Parameter name="RPM" type="double" value="10000"/>
    <Parameter name="Axis" type="Array(double)" value="{1, 0, 0}"/>
    <Parameter name="Tolerance" type="double" value="1e-4"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.05"/>
    <Parameter name="History Interval" type="double" value="0.005"/>
  </ParameterList>
</ParameterList>
