# Benchmark programs (Google Benchmark). Built with the release preset, never run by CTest:
# run them by hand and quote their output.
function(aw_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_DEPS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  aw_target_warnings(${name})
endfunction()

aw_add_benchmark(bench_maestro SOURCES bench_maestro.cpp DEPS aeroworks::comms)
aw_add_benchmark(bench_cueing SOURCES bench_cueing.cpp DEPS aeroworks::cueing)
target_compile_definitions(bench_cueing PRIVATE AW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
aw_add_benchmark(bench_dds SOURCES bench_dds.cpp DEPS aeroworks::comms_dds)
aw_add_benchmark(bench_aircraft_core SOURCES bench_aircraft_core.cpp DEPS aeroworks::aircraft)
target_compile_definitions(bench_aircraft_core PRIVATE AW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
aw_add_benchmark(bench_platform SOURCES bench_platform.cpp DEPS aeroworks::platform)
target_compile_definitions(bench_platform PRIVATE AW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
aw_add_benchmark(bench_aircraft_forces SOURCES bench_aircraft_forces.cpp DEPS aeroworks::aircraft)
