# Every external dependency, each with the Debian package that provides it. The list of
# packages to install lives in scripts/install-deps; keep the two in step.
macro(aw_require package debian)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "AeroWorks needs ${package}: install the Debian package '${debian}' "
      "(or run scripts/install-deps, which installs everything the build needs).")
  endif()
endmacro()

aw_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
aw_require(SUNDIALS libsundials-dev 6.4)
aw_require(CycloneDDS cyclonedds-dev)
aw_require(yaml-cpp libyaml-cpp-dev)
aw_require(CLI11 libcli11-dev)
aw_require(fmt libfmt-dev)
aw_require(nlohmann_json nlohmann-json3-dev)
aw_require(SDL2 libsdl2-dev)
aw_require(Threads libc6-dev)
if(AW_BUILD_TESTS)
  aw_require(doctest doctest-dev)
endif()
if(AW_BUILD_BENCHMARKS)
  aw_require(benchmark libbenchmark-dev)
endif()

find_program(AW_IDLC idlc)
if(NOT AW_IDLC)
  message(FATAL_ERROR "AeroWorks needs Cyclone DDS's IDL compiler idlc: install 'cyclonedds-tools'.")
endif()

# yaml-cpp 0.7's Debian config names its target yaml-cpp (no namespace).
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
  target_link_libraries(yaml-cpp::yaml-cpp INTERFACE yaml-cpp)
endif()
