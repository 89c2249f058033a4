<!-- Bad input (xml_garbage): plain text, not XML. -->
<!-- expect: not a valid Teuchos XML parameter list -->
this is not an input file
