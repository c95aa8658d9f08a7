# The globalcube command: outputs, and one clear error line with no output file for bad input.
add_test(NAME CommandLine.ErrorsAndOutputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.sh" "$<TARGET_FILE:globalcube>"
    "${CMAKE_CURRENT_BINARY_DIR}/work" "${CMAKE_SOURCE_DIR}/Data")
set_tests_properties(CommandLine.ErrorsAndOutputs PROPERTIES TIMEOUT 300
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
