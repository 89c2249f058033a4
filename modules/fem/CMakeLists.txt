shrike_library(shrike_fem
  Module.cpp
)
shrike_link(shrike_fem shrike_core)
