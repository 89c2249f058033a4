# docs/parameters.md is generated from the registered components at build time.
add_custom_command(
  OUTPUT ${PROJECT_SOURCE_DIR}/docs/parameters.md
  COMMAND $<TARGET_FILE:shrike> --parameters --markdown > ${PROJECT_SOURCE_DIR}/docs/parameters.md
  DEPENDS shrike
  COMMENT "Generating docs/parameters.md from the registered components")
add_custom_target(shrike_docs ALL DEPENDS ${PROJECT_SOURCE_DIR}/docs/parameters.md)
