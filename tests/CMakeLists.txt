include("${doctest_DIR}/doctest.cmake")

# One doctest executable per library, mirrored by folder. Each test case becomes one CTest
# test, run from the repository root so data paths read as in the README.
function(aw_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE doctest::doctest ${ARG_DEPS})
  target_include_directories(test_${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(test_${name} PRIVATE
    AW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AW_BINARY_DIR="${PROJECT_BINARY_DIR}")
  aw_target_warnings(test_${name})
  # doctest_discover_tests splits a test name at ';' into CTest tests that run nothing and
  # pass: such a name is refused here rather than silently never run. The sources are
  # configure dependencies, so an edit is checked by the next build, not only by a fresh
  # configure.
  foreach(source IN LISTS ARG_SOURCES)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
    file(STRINGS "${source}" bad REGEX "TEST_CASE\\(\"[^\"]*;")
    if(bad)
      message(FATAL_ERROR "${source}: a TEST_CASE name contains ';' (CTest would split it): ${bad}")
    endif()
  endforeach()
  doctest_discover_tests(test_${name}
    TEST_PREFIX "${name}: "
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(common)
add_subdirectory(aircraft)
add_subdirectory(platform)
add_subdirectory(cueing)
add_subdirectory(comms)
add_subdirectory(apps)

if(AW_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
