shrike_library(shrike_sph
  NeighbourList.cpp
  SphSolver.cpp
  SphPart.cpp
  ParticleConditions.cpp
)
shrike_link(shrike_sph shrike_materials)
