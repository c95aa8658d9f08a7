find_package(GTest REQUIRED)
include(GoogleTest)

# Reference solutions live beside the checkout (../shared/reference); CI has them there too.
set(GLOBALCUBE_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference"
  CACHE PATH "Directory holding the reference solutions (isothermal_cube.csv, ...)")

add_subdirectory(Cxx)
add_subdirectory(CommandLine)
add_subdirectory(Python)
add_subdirectory(ParaView)
add_subdirectory(Fuzz)
