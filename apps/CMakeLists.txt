add_executable(shrike shrike.cpp)
target_link_libraries(shrike PRIVATE shrike_all)
target_compile_options(shrike PRIVATE ${SHRIKE_WARNINGS})

add_executable(shrike-mesh shrike_mesh.cpp)
target_link_libraries(shrike-mesh PRIVATE shrike_all)
target_compile_options(shrike-mesh PRIVATE ${SHRIKE_WARNINGS})

# Every mesh of input/ comes from shrike-mesh: input/meshes/<name>.xml -> input/meshes/<name>.e
file(GLOB SHRIKE_MESH_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/input/meshes/*.xml)
set(SHRIKE_MESHES)
foreach(spec ${SHRIKE_MESH_SPECS})
  get_filename_component(name ${spec} NAME_WE)
  set(mesh ${PROJECT_SOURCE_DIR}/input/meshes/${name}.e)
  add_custom_command(OUTPUT ${mesh}
    COMMAND $<TARGET_FILE:shrike-mesh> ${spec} -o ${mesh}
    DEPENDS shrike-mesh ${spec}
    COMMENT "Generating input/meshes/${name}.e")
  list(APPEND SHRIKE_MESHES ${mesh})
endforeach()
add_custom_target(shrike_meshes ALL DEPENDS ${SHRIKE_MESHES})

add_executable(shrike-import shrike_import.cpp)
target_link_libraries(shrike-import PRIVATE shrike_all)
target_compile_options(shrike-import PRIVATE ${SHRIKE_WARNINGS})

add_executable(shrike-bench shrike_bench.cpp)
target_link_libraries(shrike-bench PRIVATE shrike_all)
target_compile_options(shrike-bench PRIVATE ${SHRIKE_WARNINGS})
