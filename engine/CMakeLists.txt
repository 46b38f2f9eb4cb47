# The engine: physics only. No YAML, files or command line in here.
add_library(dssi_engine STATIC
  particles.cpp
  materials.cpp
  time_function.cpp
  loads.cpp
  cell_grid.cpp
  contact_list.cpp
  bond_list.cpp
  contact/law.cpp
  contact/registry.cpp
  forces.cpp
  stability.cpp
  world.cpp
)
target_include_directories(dssi_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dssi_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE dssi_flags)
