# The globalcube command: outputs, and one clear error line with no output file for bad input.
add_test(NAME CommandLine.ErrorsAndOutputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.sh" "$<TARGET_FILE:globalcube>"
    "${CMAKE_CURRENT_BINARY_DIR}/work" "${CMAKE_SOURCE_DIR}/Data")
set_tests_properties(CommandLine.ErrorsAndOutputs PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# globalcube-bench: every study run tiny, and one clear error line with no table for bad options;
# headless, as the studies' OpenGL rows are.
add_test(NAME CommandLine.Studies
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchCommand.sh" "$<TARGET_FILE:globalcube-bench>"
    "${CMAKE_CURRENT_BINARY_DIR}/studies")
set_tests_properties(CommandLine.Studies PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION "${_gc_headless}")

# The child process the command line reads in (GoogleTest, on the programs' library).
add_executable(TestChildProcess TestChildProcess.cxx)
target_link_libraries(TestChildProcess PRIVATE globalcube_command_line GTest::gtest GTest::gtest_main)
gtest_discover_tests(TestChildProcess DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
