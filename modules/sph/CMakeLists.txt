shrike_library(shrike_sph
  NeighbourList.cpp
  SphSolver.cpp
  SphPart.cpp
  ParticleConditions.cpp
  SolidToSph.cpp
)
shrike_link(shrike_sph shrike_materials)
