# The engine: physics only. No YAML, files or command line in here.
add_library(dssi_engine STATIC
  particles.cpp
  materials.cpp
  time_function.cpp
  loads.cpp
  cell_grid.cpp
  contact_list.cpp
  bond_list.cpp
  wall.cpp
  contact/law.cpp
  contact/registry.cpp
  forces.cpp
  forces_periodic.cpp
  pair_lanes.cpp
  pair_lanes_sse2.cpp
  pair_lanes_avx2.cpp
  pair_lanes_avx512.cpp
  periodic_cell.cpp
  stability.cpp
  energy_ledger.cpp
  spatial_order.cpp
  world.cpp
)
# The engine sees only itself: its include path is a directory holding just a link to engine/,
# so an #include "runner/..." in engine/ fails to build instead of making the engine depend on
# files, YAML or the command line.
set(DSSI_ENGINE_INCLUDE ${CMAKE_BINARY_DIR}/engine_include)
file(MAKE_DIRECTORY ${DSSI_ENGINE_INCLUDE})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${DSSI_ENGINE_INCLUDE}/engine SYMBOLIC)
target_include_directories(dssi_engine PUBLIC ${DSSI_ENGINE_INCLUDE})
target_link_libraries(dssi_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE dssi_flags)
# The lane kernels for newer CPUs, chosen at run time (engine/pair_lanes.hpp); the rest of the
# engine keeps the build's baseline. The SSE2 lanes are the baseline's own.
set_source_files_properties(pair_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3")
set_source_files_properties(pair_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4")
