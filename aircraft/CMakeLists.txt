aw_add_library(aircraft
  SOURCES
    wgs84.cpp geodetic.cpp earth_frames.cpp gravity.cpp attitude.cpp atmosphere.cpp
    aircraft_params.cpp equations_of_motion.cpp aircraft_state.cpp cvode_handles.cpp serial_vector.cpp dense_lu.cpp
    simulation.cpp turbulence.cpp
    tables.cpp aerodynamics.cpp propulsion.cpp controls.cpp landing_gear.cpp airframe.cpp
    modes.cpp newton_solver.cpp trim.cpp
  DEPS aeroworks::common Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::kinsol_shared
       SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
       SUNDIALS::sunmatrixdense_shared)
