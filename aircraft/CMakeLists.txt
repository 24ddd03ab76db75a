aw_add_library(aircraft
  SOURCES wgs84.cpp
          tables.cpp aerodynamics.cpp propulsion.cpp controls.cpp landing_gear.cpp
          airframe.cpp
  DEPS aeroworks::common Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::kinsol_shared
       SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
       SUNDIALS::sunmatrixdense_shared)
