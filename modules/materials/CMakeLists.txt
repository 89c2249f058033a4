shrike_library(shrike_materials
  Eos.cpp
  Material.cpp
)
shrike_link(shrike_materials shrike_core)
