# The globalcube command: outputs, and one clear error line with no output file for bad input.
add_test(NAME CommandLine.ErrorsAndOutputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.sh" "$<TARGET_FILE:globalcube>"
    "${CMAKE_CURRENT_BINARY_DIR}/work" "${CMAKE_SOURCE_DIR}/Data")
set_tests_properties(CommandLine.ErrorsAndOutputs PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# The child process the command line reads in (GoogleTest, the Apps source compiled in).
add_executable(TestChildProcess TestChildProcess.cxx "${CMAKE_SOURCE_DIR}/Apps/ChildProcess.cxx")
target_include_directories(TestChildProcess PRIVATE "${CMAKE_SOURCE_DIR}/Apps")
target_link_libraries(TestChildProcess PRIVATE GTest::gtest GTest::gtest_main)
gtest_discover_tests(TestChildProcess DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
