add_executable(shrike shrike.cpp)
target_link_libraries(shrike PRIVATE shrike_all)
target_compile_options(shrike PRIVATE ${SHRIKE_WARNINGS})

add_executable(shrike-mesh shrike_mesh.cpp)
target_link_libraries(shrike-mesh PRIVATE shrike_all)
target_compile_options(shrike-mesh PRIVATE ${SHRIKE_WARNINGS})
