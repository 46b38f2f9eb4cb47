# Fails when a TEST_CASE name holds a comma or a semicolon (see tests/CMakeLists.txt).
file(GLOB sources ${DIR}/*.cpp)
foreach(f ${sources})
  file(STRINGS ${f} lines REGEX "TEST_CASE\\(\"[^\"]*[,;]")
  if(lines)
    message(FATAL_ERROR "${f}: a test name with a comma or semicolon never runs under ctest: ${lines}")
  endif()
endforeach()
