shrike_library(shrike_contact
  Module.cpp
)
shrike_link(shrike_contact shrike_core)
