shrike_library(shrike_core
  Error.cpp
  MeshData.cpp
  Particles.cpp
  InitialVelocity.cpp
  InitialState.cpp
  Model.cpp
  CellGrid.cpp
  MirrorGhosts.cpp
  Parameters.cpp
  Registry.cpp
  Comm.cpp
  Collective.cpp
  comm/Rcb.cpp
  comm/MpiExchange.cpp
  comm/NodeExchange.cpp
  FeData.cpp
  io/ExodusHeader.cpp
  io/ExodusReader.cpp
  io/ExodusWriter.cpp
  io/KeywordDeck.cpp
  io/LsDynaImport.cpp
  io/LsDynaMesh.cpp
  io/LsDynaMaterials.cpp
  io/LsDynaControls.cpp
  io/LsDynaContacts.cpp
  io/TimeHistory.cpp
  io/Results.cpp
  io/Checkpoint.cpp
  meshgen/Generators.cpp
  meshgen/FanGenerator.cpp
  meshgen/MeshGenerator.cpp
  Scheduler.cpp
  SchedulerChecks.cpp
  Simulation.cpp
  SimulationCheckpoint.cpp
  InputSections.cpp
  StopSignals.cpp
  Preload.cpp
  Progress.cpp
  ParameterDoc.cpp
)
target_link_libraries(shrike_core PUBLIC shrike_stack)
# Parallel HDF5 for the checkpoints, private to Checkpoint.cpp's target (its headers stay out of
# every other file). Debian's MPI and serial HDF5 builds version their symbols (HDF5_MPI_1.8.7 vs
# HDF5_SERIAL_1.8.7), so this one and the serial one netCDF links coexist in one process.
target_include_directories(shrike_core SYSTEM PRIVATE ${HDF5_MPI_INC})
target_link_libraries(shrike_core PUBLIC ${HDF5_MPI_LIB})
configure_file(Version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/Version.hpp @ONLY)
target_include_directories(shrike_core PUBLIC ${PROJECT_BINARY_DIR}/generated)
