<!-- Bad input (xml_empty_root): an empty Shrike list: no Time, no parts. -->
<!-- expect: _xml_empty_root.xml: Shrike: missing required sublist 'Time' -->
<ParameterList name="Shrike"/>
