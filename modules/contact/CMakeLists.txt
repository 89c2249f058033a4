shrike_library(shrike_contact
  Module.cpp
  ContactCommon.cpp
  ParticleContact.cpp
  NodeContact.cpp
)
shrike_link(shrike_contact shrike_core shrike_materials)
