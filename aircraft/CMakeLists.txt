aw_add_library(aircraft
  SOURCES wgs84.cpp
          tables.cpp aerodynamics.cpp
  DEPS aeroworks::common Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::kinsol_shared
       SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
       SUNDIALS::sunmatrixdense_shared)
