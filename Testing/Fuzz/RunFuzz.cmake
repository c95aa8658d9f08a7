# Driver of the Fuzz.ImageInput tests (cmake -P; see CMakeLists.txt): build the clang project,
# then fuzz a fresh copy of the seed corpus for SECONDS, or for RUNS inputs from seed 1 (the same
# inputs on every run of the same build). Passes when libFuzzer exits 0, i.e. no crash, hang,
# abort, leak or out-of-memory; else the input that did it is kept in
# ${BINARY_DIR}/artifacts-${NAME}/.
#   cmake -DSOURCE_DIR=... -DBINARY_DIR=... -DGENERATOR=... -DNAME=short -DSECONDS=60 -P RunFuzz.cmake
foreach (_gc_variable IN ITEMS SOURCE_DIR BINARY_DIR GENERATOR NAME)
  if (NOT DEFINED ${_gc_variable})
    message(FATAL_ERROR "RunFuzz.cmake needs -D${_gc_variable}=...")
  endif ()
endforeach ()
if (DEFINED RUNS)
  set(bound -seed=1 -runs=${RUNS})
elseif (DEFINED SECONDS)
  set(bound -max_total_time=${SECONDS})
else ()
  message(FATAL_ERROR "RunFuzz.cmake needs -DSECONDS=... or -DRUNS=...")
endif ()

function (gc_fuzz_run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result})")
  endif ()
endfunction ()

set(build "${BINARY_DIR}/build")
gc_fuzz_run("configuring the fuzz project" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Project"
  -B "${build}" -G "${GENERATOR}" -C "${BINARY_DIR}/InitialCache.cmake" -Wno-deprecated)
gc_fuzz_run("building the fuzz target" "${CMAKE_COMMAND}" --build "${build}")

# libFuzzer writes what it finds into the first corpus directory: a copy, so that the seeds stay as
# they are in the checkout.
set(corpus "${BINARY_DIR}/corpus-${NAME}")
set(artifacts "${BINARY_DIR}/artifacts-${NAME}")
file(REMOVE_RECURSE "${corpus}" "${artifacts}")
file(MAKE_DIRECTORY "${corpus}" "${artifacts}")
file(GLOB seeds "${SOURCE_DIR}/corpus/*")
file(COPY ${seeds} DESTINATION "${corpus}")

# -timeout: no input may take 10 s (they take milliseconds); -rss_limit_mb: nor 4 GiB.
execute_process(COMMAND "${build}/FuzzImageInput" "${corpus}" "-dict=${SOURCE_DIR}/vti.dict"
    ${bound} -timeout=10 -rss_limit_mb=4096 -print_final_stats=1
    "-artifact_prefix=${artifacts}/"
  RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  file(GLOB found "${artifacts}/*")
  message(FATAL_ERROR "the fuzzer failed (${result}); the input: ${found}\n"
    "reproduce with: ${build}/FuzzImageInput <input>")
endif ()
