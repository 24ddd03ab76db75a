cmake_minimum_required(VERSION 3.25)
project(AeroWorks
  VERSION 0.1.0
  DESCRIPTION "Flight simulator driving a six-degree-of-freedom motion platform"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AW_BUILD_TESTS "Build the doctest test suites" ON)
option(AW_BUILD_BENCHMARKS "Build the benchmark programs in tests/bench" OFF)
option(AW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AeroWorksWarnings)
include(AeroWorksDependencies)

if(AW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the bundled data files live; tests and the default command line resolve paths here.
set(AW_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
configure_file(cmake/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/aw/version.hpp" @ONLY)

add_subdirectory(common)
add_subdirectory(aircraft)
add_subdirectory(platform)
add_subdirectory(cueing)
add_subdirectory(comms)
add_subdirectory(apps)

if(AW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
