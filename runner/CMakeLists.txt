# The runner: scene files in, runs and result files out.
add_library(dssi_runner STATIC
  yaml_reader.cpp
  generators.cpp
  scene_file.cpp
  scene/context.cpp
  scene/read_materials.cpp
  scene/read_particles.cpp
  scene/read_loads.cpp
  scene/read_walls.cpp
  scene/read_periodic.cpp
  scene/read_run.cpp
  quantity.cpp
  model_table.cpp
  atomic_file.cpp
  output_lock.cpp
  interrupt_signals.cpp
  free_cores.cpp
  thread_tuner.cpp
  series_recorder.cpp
  run_scene.cpp
  blow_up_watch.cpp
  analysis/frequency.cpp
  analysis/elastic.cpp
  analysis/settlement.cpp
  analysis/repose.cpp
  analysis/uplift.cpp
  study/study.cpp
  study/natural_frequency.cpp
  study/steady_response.cpp
  study/mean.cpp
  study/uplift.cpp
  study/elastic.cpp
  study/elastic_cell.cpp
  study/settlement.cpp
  study/repose.cpp
  vtk_writer.cpp
  state_file.cpp
  checkpoint_file.cpp
  matrix/expression.cpp
  matrix/yaml_path.cpp
  matrix/matrix_file.cpp
  matrix/matrix_plan.cpp
  matrix/job_summary.cpp
  matrix/run_matrix.cpp
  matrix/collect.cpp
  matrix/slurm.cpp
)
target_include_directories(dssi_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dssi_runner PUBLIC DSSI_VERSION="${PROJECT_VERSION}")
target_link_libraries(dssi_runner
  PUBLIC dssi_engine yaml-cpp spdlog::spdlog Eigen3::Eigen
  PRIVATE dssi_flags)

add_executable(dssi main.cpp)
target_link_libraries(dssi PRIVATE dssi_runner CLI11::CLI11 dssi_flags)
# The command lands at build/<preset>/dssi, where the README's commands expect it.
set_target_properties(dssi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
