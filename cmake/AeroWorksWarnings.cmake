# Warnings are errors for the project's own code only. Imported targets (Eigen, SUNDIALS,
# Cyclone DDS, ...) are included as system headers and idlc-generated C sources get their
# own target without this function, so neither can break the build.
function(aw_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough)
endfunction()

# One library per folder: aw_add_library(NAME sources... DEPS targets...) creates
# aeroworks_NAME with the alias aeroworks::NAME, includes from the repository root
# (so code says #include "platform/stewart.hpp").
function(aw_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(aeroworks_${name} ${ARG_SOURCES})
  add_library(aeroworks::${name} ALIAS aeroworks_${name})
  target_include_directories(aeroworks_${name} PUBLIC
    "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(aeroworks_${name} PUBLIC ${ARG_DEPS})
  target_compile_features(aeroworks_${name} PUBLIC cxx_std_20)
  aw_target_warnings(aeroworks_${name})
endfunction()
