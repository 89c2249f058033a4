<!-- Bad input (xml_wrong_root): a root element that is not a ParameterList. -->
<!-- expect: _xml_wrong_root.xml: not a valid Teuchos XML parameter list: the root element is <Shrike>, expected <ParameterList -->
<Shrike>
<ParameterList name="Time">
  <Parameter name="End Time" type="double" value="0.01"/>
</ParameterList>
</Shrike>
