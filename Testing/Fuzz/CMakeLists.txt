# Fuzz.ImageInput: libFuzzer over the command line's .vti input path (FuzzImageInput.cxx).
#
# libFuzzer needs clang, and this project is compiled by g++ (one compiler per language per
# project), so the fuzz target is a separate small CMake project (Project/) that the test
# configures and builds with clang++ in ${CMAKE_CURRENT_BINARY_DIR}/build, then runs on a copy of
# the seed corpus (RunFuzz.cmake). Without clang++ or its fuzzer runtime there is no test.
find_program(GLOBALCUBE_FUZZ_CXX_COMPILER NAMES clang++-14 clang++
  DOC "clang++ for the libFuzzer target (no fuzz test without it)")
find_program(GLOBALCUBE_FUZZ_C_COMPILER NAMES clang-14 clang
  DOC "clang for the libFuzzer target's project (FindMPI's C check)")
if (NOT GLOBALCUBE_FUZZ_CXX_COMPILER OR NOT GLOBALCUBE_FUZZ_C_COMPILER)
  message(STATUS "Fuzz.ImageInput: no clang++ (Debian: clang-14), no fuzz test")
  return ()
endif ()
execute_process(COMMAND "${GLOBALCUBE_FUZZ_CXX_COMPILER}" --print-runtime-dir
  OUTPUT_VARIABLE _gc_fuzz_runtime_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if (NOT EXISTS "${_gc_fuzz_runtime_dir}/libclang_rt.fuzzer-x86_64.a")
  message(STATUS "Fuzz.ImageInput: no libFuzzer runtime in '${_gc_fuzz_runtime_dir}' "
    "(Debian: libclang-rt-14-dev), no fuzz test")
  return ()
endif ()
# AddressSanitizer on the fuzz target's own code, where its runtime is there too.
if (EXISTS "${_gc_fuzz_runtime_dir}/libclang_rt.asan-x86_64.a")
  set(_gc_fuzz_sanitizers "fuzzer,address")
else ()
  set(_gc_fuzz_sanitizers "fuzzer")
endif ()
set(GLOBALCUBE_FUZZ_SANITIZERS "${_gc_fuzz_sanitizers}" CACHE STRING
  "-fsanitize= list of the fuzz target (fuzzer, or fuzzer,address)")

# What the clang project needs from this build, read off the modules' targets at generate time so
# that a source file added to a module is fuzzed too: the modules on the input path (core, filters,
# and the rendering module the command line's device names come from) are compiled again with
# clang's coverage instrumentation (libFuzzer's feedback), not linked as the g++-built libraries.
# FORCE: every run of the test reconfigures the clang project with what this build has now.
set(_gc_fuzz_dir "${CMAKE_CURRENT_BINARY_DIR}")
set(_gc_fuzz_cache "\
set(CMAKE_BUILD_TYPE Release CACHE STRING \"\")
set(CMAKE_CXX_COMPILER \"${GLOBALCUBE_FUZZ_CXX_COMPILER}\" CACHE FILEPATH \"\")
set(CMAKE_C_COMPILER \"${GLOBALCUBE_FUZZ_C_COMPILER}\" CACHE FILEPATH \"\")
set(CMAKE_MAKE_PROGRAM \"${CMAKE_MAKE_PROGRAM}\" CACHE FILEPATH \"\")
set(CMAKE_CXX_COMPILER_LAUNCHER \"${CMAKE_CXX_COMPILER_LAUNCHER}\" CACHE STRING \"\")
set(VTK_DIR \"${VTK_DIR}\" CACHE PATH \"\")
set(GLOBALCUBE_FUZZ_SANITIZERS \"${GLOBALCUBE_FUZZ_SANITIZERS}\" CACHE STRING \"\" FORCE)
set(GLOBALCUBE_FUZZ_APPS_DIR \"${CMAKE_SOURCE_DIR}/Apps/Common\" CACHE PATH \"\" FORCE)
set(GLOBALCUBE_FUZZ_MODULES \"Core;Filters;Rendering\" CACHE STRING \"\" FORCE)
")
foreach (_gc_module IN ITEMS Core Filters Rendering)
  set(_gc_target "GlobalCube::${_gc_module}")
  string(APPEND _gc_fuzz_cache "\
set(GLOBALCUBE_FUZZ_${_gc_module}_SOURCE_DIR \"$<TARGET_PROPERTY:${_gc_target},SOURCE_DIR>\" CACHE STRING \"\" FORCE)
set(GLOBALCUBE_FUZZ_${_gc_module}_SOURCES \"$<TARGET_PROPERTY:${_gc_target},SOURCES>\" CACHE STRING \"\" FORCE)
set(GLOBALCUBE_FUZZ_${_gc_module}_INCLUDE_DIRS \"$<TARGET_PROPERTY:${_gc_target},INCLUDE_DIRECTORIES>\" CACHE STRING \"\" FORCE)
set(GLOBALCUBE_FUZZ_${_gc_module}_LIBRARIES \"$<TARGET_PROPERTY:${_gc_target},LINK_LIBRARIES>\" CACHE STRING \"\" FORCE)
")
endforeach ()
file(GENERATE OUTPUT "${_gc_fuzz_dir}/InitialCache.cmake" CONTENT "${_gc_fuzz_cache}")

set(_gc_fuzz_run
  -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
  -DBINARY_DIR=${_gc_fuzz_dir}
  -DGENERATOR=${CMAKE_GENERATOR})
# Bounded runs: 20000 inputs from seed 1 (the same inputs for the same build; any change to the
# instrumented code changes the search), a minute of random search, and a quarter of an hour
# (each after the clang build of the modules).
add_test(NAME Fuzz.ImageInput.Deterministic
  COMMAND "${CMAKE_COMMAND}" ${_gc_fuzz_run} -DNAME=deterministic -DRUNS=20000
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzz.cmake")
add_test(NAME Fuzz.ImageInput
  COMMAND "${CMAKE_COMMAND}" ${_gc_fuzz_run} -DNAME=short -DSECONDS=60
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzz.cmake")
add_test(NAME Fuzz.ImageInput.Long
  COMMAND "${CMAKE_COMMAND}" ${_gc_fuzz_run} -DNAME=long -DSECONDS=900
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzz.cmake")
# All build the same clang project: never at the same time. Outside the default suite (label
# long): the seeded search depends on the instrumented binary, so a finding at one commit says
# nothing of the next. ReadImage reads in a child process (Apps/Common/ChildProcess.h), so a VTK reader
# crash is a UsageError here too; the fork per input is why the seeded run has 20 minutes.
set_tests_properties(Fuzz.ImageInput.Deterministic PROPERTIES TIMEOUT 1200 LABELS "fuzz;long"
  RESOURCE_LOCK globalcube_fuzz_build ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
set_tests_properties(Fuzz.ImageInput PROPERTIES TIMEOUT 600 LABELS "fuzz;long"
  RESOURCE_LOCK globalcube_fuzz_build ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
set_tests_properties(Fuzz.ImageInput.Long PROPERTIES TIMEOUT 1500 LABELS "fuzz;long"
  RESOURCE_LOCK globalcube_fuzz_build ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
