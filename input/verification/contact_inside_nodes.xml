<ParameterList name="Shrike">
  <Parameter name="Title" type="string" value="A small hex8 block inside a rigid block, its nodes met by a face they are already behind (theory.md eq. (52b), Nodes to Surface)"/>
  <!-- contact_inside.xml with the particle replaced by a free elastic hex8 block (0.5 mm, one
       element; its 8 nodes are the slaves of 'Nodes to Surface', contact thickness 0) inside
       the same fixed rigid block [-20, 0] x [-1.5, 1.5] x [-3, 0] of 2 x 3 x 3 elements
       10 x 1 x 1 mm, in the middle of its cross-section (the exterior faces nearest to it,
       1.25 mm away, take penetrations to 0.5 mm), moving +x at 20 m/s from x = -10. The end
       face x = 0 takes penetrations to half its element's 10 mm: the nodes become its
       candidates 5 mm behind it, a gap that no approach over one step made. The contact
       history (52b) keeps it as an offset, the spring gets nothing, and the block leaves through
       the end face at 20 m/s. Without the history the spring (k = s m / dt^2) throws it back:
       the Lagrangian bird's nodes behind the blades' faces (docs/status.md, issue 20).
       FE/CFL 0.6: one free hex8 alone is unstable at the default 0.9 (its dilatational mode,
       omega = 2 sqrt(3 K / rho) / h = 2.72 c / h for nu = 0.3, needs dt < 0.735 h / c; the
       round-off grows from 1e-38 J to a blow-up at 0.33 ms). -->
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
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-10.25, -0.25, -1.75}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{-9.75, 0.25, -1.25}"/>
      <Parameter name="Cells" type="Array(double)" value="{1, 1, 1}"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{20, 0, 0}"/>
    </ParameterList>
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-20, -1.5, -3}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0, 1.5, 0}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 3, 3}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Contacts">
    <ParameterList name="inside">
      <Parameter name="Type" type="string" value="Nodes to Surface"/>
      <Parameter name="Slave Parts" type="Array(string)" value="{ball}"/>
      <Parameter name="Master Parts" type="Array(string)" value="{block}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="FE">
    <Parameter name="CFL" type="double" value="0.6"/>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="0.6"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>
