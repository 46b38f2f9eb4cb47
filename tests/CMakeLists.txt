find_package(doctest REQUIRED)
include(doctest)

# Physics and behaviour tests of the engine and the runner.
add_executable(dssi_tests
  main.cpp
  test_normal_impact.cpp
  test_bond_oscillation.cpp
  test_friction.cpp
  test_rolling.cpp
)
target_link_libraries(dssi_tests PRIVATE dssi_engine dssi_flags doctest::doctest)
doctest_discover_tests(dssi_tests)
