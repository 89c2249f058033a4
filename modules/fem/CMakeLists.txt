shrike_library(shrike_fem
  Module.cpp
  FeParts.cpp
  SolidPart.cpp
  FeSolver.cpp
  SolidSolver.cpp
  ShellPart.cpp
  ShellSolver.cpp
  RigidBody.cpp
  BladeMonitor.cpp
)
shrike_link(shrike_fem shrike_core shrike_materials)
