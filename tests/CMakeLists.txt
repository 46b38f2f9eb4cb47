find_package(doctest REQUIRED)
include(doctest)

# Physics and behaviour tests of the engine and the runner.
add_executable(dssi_tests
  main.cpp
  test_normal_impact.cpp
  test_bond_oscillation.cpp
  test_friction.cpp
  test_rolling.cpp
  test_kinematics.cpp
  test_loads.cpp
  test_contact_search.cpp
  test_stability.cpp
  test_scene_file.cpp
  test_analysis.cpp
  test_studies_fast.cpp
  test_state_file.cpp
  test_scene_features.cpp
  test_matrix_expand.cpp
  test_matrix_run.cpp
  test_extremes.cpp
  test_golden.cpp
  test_hertz.cpp
  test_walls.cpp
  test_spatial_order.cpp
  test_lane_trial.cpp
  test_pair_lanes.cpp
  test_energy.cpp
  test_periodic.cpp
  test_output_safety.cpp
  test_thread_tuner.cpp
  test_free_cores.cpp
  test_turning.cpp
  test_particle_arrays.cpp
)
target_link_libraries(dssi_tests PRIVATE dssi_engine dssi_runner dssi_flags doctest::doctest)
target_compile_definitions(dssi_tests PRIVATE DSSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DSSI_EXE="$<TARGET_FILE:dssi>")
add_dependencies(dssi_tests dssi)  # the matrix tests run the command itself
# One OpenMP thread per test: ctest already runs two tests side by side on the 2 cores, and
# spinning threads of two multi-threaded tests made a 0.35 s test take 7.7 s. Tests that compare
# thread counts pass them to World or run_scene explicitly.
doctest_discover_tests(dssi_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# Thread-count determinism: its own executable so the ThreadSanitizer preset can run just it.
add_executable(dssi_thread_tests main.cpp test_threads.cpp test_block_shares.cpp)
target_link_libraries(dssi_thread_tests PRIVATE dssi_engine dssi_flags doctest::doctest)
# RUN_SERIAL: each runs up to 3 OpenMP threads, which crawl when they share the cores with
# another test (spinning waits on an oversubscribed machine)
doctest_discover_tests(dssi_thread_tests PROPERTIES LABELS threads RUN_SERIAL TRUE)

# The Slurm path: its own executable and label, since it waits on a scheduler (it skips where
# no Slurm answers; .ci/run starts one with tools/slurm-ci.sh).
add_executable(dssi_slurm_tests main.cpp test_matrix_slurm.cpp)
target_link_libraries(dssi_slurm_tests PRIVATE dssi_flags doctest::doctest)
target_include_directories(dssi_slurm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dssi_slurm_tests PRIVATE DSSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DSSI_EXE="$<TARGET_FILE:dssi>")
add_dependencies(dssi_slurm_tests dssi)
# a run without Slurm reports "skipped" (ctest shows it as Not Run), not "passed"
doctest_discover_tests(dssi_slurm_tests PROPERTIES LABELS slurm SKIP_REGULAR_EXPRESSION "skipped: no Slurm answers")

# doctest's filters split on commas (and CMake lists on semicolons): a test case named with
# either matches nothing under ctest and passes without running. This check fails the suite if
# any test name has one.
add_test(NAME test_names_have_no_commas
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# tools/reproduce.py (the study reproduction that .ci/run runs): its bands, its verdicts and
# exit codes, against a stand-in dssi.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME reproduce_tool COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/test_reproduce.py)
  # study 4's closed form (experiments/rigid_foundation/parameters/) against its limits
  add_test(NAME foundation_frequency_model COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/test_foundation_frequency.py)
endif()
