<!-- Bad input (xml_whitespace_only): only blanks and newlines. -->
<!-- expect: _xml_whitespace_only.xml: .*(empty|not a valid) -->
  

 	 
