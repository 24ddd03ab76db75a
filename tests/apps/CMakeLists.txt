# Command-line tests run the real aeroworks executable.
add_test(NAME "apps: --version prints the project version"
  COMMAND aeroworks --version)
set_tests_properties("apps: --version prints the project version" PROPERTIES
  PASS_REGULAR_EXPRESSION "^aeroworks ${PROJECT_VERSION}")
add_test(NAME "apps: --help lists the program" COMMAND aeroworks --help)
set_tests_properties("apps: --help lists the program" PROPERTIES
  PASS_REGULAR_EXPRESSION "AeroWorks")

aw_add_test_suite(apps
  SOURCES test_scenario.cpp test_frame_pacer.cpp test_csv_log.cpp test_status_line.cpp test_motion_supervisor.cpp
          test_input_sources.cpp test_dds_publish.cpp test_monitor_line.cpp
  DEPS aeroworks::app)

# aeroworks trim, as a user runs it.
add_test(NAME "apps: trim of the F-16 at 502 ft/s converges and reports JSON"
  COMMAND aeroworks trim --aircraft data/aircraft/f16.yaml --airspeed 502ft/s --modes --format json
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim of the F-16 at 502 ft/s converges and reports JSON" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"converged\": true.*\"modes\": \\[.*\"name\": \"Dutch roll\"")
add_test(NAME "apps: trim below the stall speed fails and names the limit"
  COMMAND sh -c "\"$<TARGET_FILE:aeroworks>\" trim --aircraft data/aircraft/f16.yaml --airspeed 90ft/s 2>&1; echo exit=$?"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim below the stall speed fails and names the limit" PROPERTIES
  PASS_REGULAR_EXPRESSION "throttle saturates at 1.0: 27.43 m/s is below the power-on stall speed.*exit=1")

# Numbers beyond any flight envelope, or too many sweep points, are refused by option.
foreach(case IN ITEMS
    "an altitude beyond the atmosphere|--altitude 1e308|--altitude: altitude 1e\\+308 m is outside \\[-500, 30000\\] m"
    "a sweep step too small for its span|--altitude 1000 --sweep airspeed=50:1e3:1e-320|--sweep: more than 10000 points"
    "a sweep past the envelope|--altitude 1000 --sweep airspeed=50:1e300:1e200|--sweep: airspeed 1e\\+300 m/s is outside"
    "a throttle that is not a number|--airspeed 50 --throttle nan|--throttle: Value nan not a number in"
    # Numbers beyond what the trim can solve, and options with no effect in the combination
    # given, are refused by option before any point is trimmed (hence the ^).
    "a sideslip beyond the aerodynamic data|--airspeed 50 --altitude 1000 --sideslip 31deg|^--sideslip: sideslip 31 deg is outside \\[-30, 30\\] deg"
    "a turn rate beyond any sustained turn|--airspeed 50 --altitude 1000 --turn-rate 1e9|^--turn-rate: turn rate [0-9.e+]+ deg/s is outside \\[-60, 60\\] deg/s"
    "a flight-path angle beyond the vertical|--airspeed 50 --altitude 1000 --gamma 91deg|^--gamma: gamma 91 deg is outside \\[-90, 90\\] deg"
    "a swept flight-path angle beyond the vertical|--altitude 1000 --sweep gamma=-2:0:0.5|^--sweep: gamma -114\\.592 deg is outside \\[-90, 90\\] deg"
    "a latitude beyond the pole|--airspeed 50 --altitude 1000 --lat 91deg|^--lat: latitude 91 deg is outside \\[-90, 90\\] deg"
    "a longitude beyond the antimeridian|--airspeed 50 --altitude 1000 --lon -181deg|^--lon: longitude -181 deg is outside \\[-180, 180\\] deg"
    "flaps that are not a number|--airspeed 50 --altitude 1000 --flaps nan|^--flaps: Value nan not a number in"
    "flaps beyond the aircraft's range|--airspeed 50 --altitude 1000 --flaps 40|^--flaps: 40 deg is outside the flap range of Cessna 172P .*, \\[0, 30\\] deg"
    "--gamma with --throttle|--airspeed 50 --altitude 1000 --throttle 0.5 --gamma 2deg|^--gamma: has no effect with --throttle"
    "--airspeed on the ground|--ground --airspeed 5|^--airspeed: has no effect with --ground"
    "--altitude on the ground|--ground --altitude 5|^--altitude: has no effect with --ground"
    "--gamma on the ground|--ground --gamma 1deg|^--gamma: has no effect with --ground"
    "--modes on the ground|--ground --modes|^--modes: has no effect with --ground"
    "a sweep on the ground|--ground --sweep airspeed=10:20:5|^--sweep: has no effect with --ground"
    "the modes as CSV|--airspeed 50 --altitude 1000 --modes --format csv|^--modes: the modes are printed as table or json, not csv"
    "a swept airspeed also given by --airspeed|--airspeed 50 --altitude 1000 --sweep airspeed=40:50:5|^--sweep: sweeps airspeed: give --sweep or --airspeed, not both"
    "a swept gamma with --throttle|--altitude 1000 --throttle 0.5 --sweep gamma=0:1:1|^--sweep: gamma cannot be swept with --throttle"
    "an unknown sweep variable|--altitude 1000 --sweep mach=100:200:1|^--sweep: unknown sweep variable 'mach': the known ones are airspeed, altitude and gamma"
    "a sweep from zero airspeed|--altitude 1000 --sweep airspeed=0:1000:500|^--sweep: a flight trim needs a positive airspeed"
    "a sweep folder that is a device|--altitude 1000 --sweep airspeed=40:50:5 --out /dev/null|^--out: '/dev/null' is not a folder"
    "a sweep folder under a plain file|--altitude 1000 --sweep airspeed=40:50:5 --out README.md/sweep|^--out: cannot make the folder 'README.md/sweep'"
    "--out without a sweep|--airspeed 50 --altitude 1000 --out sweep|^--out: only a --sweep writes files")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 what)
  list(GET fields 1 args)
  list(GET fields 2 expected)
  separate_arguments(args)
  add_test(NAME "apps: trim refuses ${what}"
    COMMAND aeroworks trim --aircraft data/aircraft/c172p.yaml ${args}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("apps: trim refuses ${what}" PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}" LABELS apps)
endforeach()

# The monitor's options, refused before it joins any DDS domain.
foreach(case
    "a count of zero|--count 0|^--count: must be a whole number of lines, 1 or more"
    "a fractional count|--count 2.5|^--count: must be a whole number of lines, 1 or more"
    "a negative duration|--duration -1|^--duration: must be positive"
    "a duration in an unknown unit|--duration 3parsecs|^--duration: '3parsecs': unknown unit 'parsecs'")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 what)
  list(GET fields 1 args)
  list(GET fields 2 expected)
  separate_arguments(args)
  add_test(NAME "apps: monitor refuses ${what}"
    COMMAND sh -c "\"$0\" monitor \"$@\" 2>&1; echo exit=$?" $<TARGET_FILE:aeroworks> ${args}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("apps: monitor refuses ${what}" PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}.*exit=105" LABELS apps)
endforeach()

# Options that would be taken and do nothing: an identity without the secured domain, and
# empty names (an unset variable in a script; through the shell, as an empty argument
# does not survive a CMake list).
add_test(NAME "apps: monitor refuses an identity without --secure-dir"
  COMMAND sh -c "$<TARGET_FILE:aeroworks> monitor --duration 1 --identity cockpit 2>&1; echo exit=$?"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: monitor refuses an identity without --secure-dir" PROPERTIES
  PASS_REGULAR_EXPRESSION "^--identity requires --secure-dir.*exit=107" LABELS apps)
foreach(option record secure-dir)
  add_test(NAME "apps: monitor refuses an empty --${option}"
    COMMAND sh -c "$<TARGET_FILE:aeroworks> monitor --duration 1 --${option} '' 2>&1; echo exit=$?"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("apps: monitor refuses an empty --${option}" PROPERTIES
    PASS_REGULAR_EXPRESSION "^--${option}: needs a (file|folder) name, not an empty one.*exit=105"
    LABELS apps)
endforeach()
add_test(NAME "apps: run refuses an empty --out"
  COMMAND sh -c "$<TARGET_FILE:aeroworks> run data/scenarios/cruise.yaml --duration 1 --fast --out '' 2>&1; echo exit=$?"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: run refuses an empty --out" PROPERTIES
  PASS_REGULAR_EXPRESSION "^--out: needs a folder name, not an empty one.*exit=105" LABELS apps)

add_test(NAME "apps: trim refuses flaps on an aircraft without flaps"
  COMMAND aeroworks trim --aircraft data/aircraft/f16.yaml --airspeed 150 --flaps 10
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim refuses flaps on an aircraft without flaps" PROPERTIES
  PASS_REGULAR_EXPRESSION "^--flaps: 10 deg is outside the flap range of F-16 .*\\[0, 0\\] deg \\(it has no flaps\\)" LABELS apps)

# A failed trim names what failed, and reports controls within their travel. At idle the
# F-16 glides at -6.2 deg at 150 m/s (--throttle 0), so -8 deg is beyond idle, not full power;
# a 100 deg/s pull-up at 150 m/s needs 1 + V q / g = 27.7 g.
function(aw_trim_failure_test name aircraft args expected)
  add_test(NAME "apps: trim ${name}"
    COMMAND sh -c "\"$<TARGET_FILE:aeroworks>\" trim --aircraft ${aircraft} ${args} 2>&1; echo exit=$?"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("apps: trim ${name}" PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}.*exit=1" FAIL_REGULAR_EXPRESSION "full power either"
    LABELS apps)
endfunction()
aw_trim_failure_test("of a descent beyond the idle glide names idle and keeps the throttle at 0"
  data/aircraft/f16.yaml "--airspeed 150 --gamma -8deg"
  "throttle saturates at 0.0: the drag at 150 m/s cannot hold this flight-path angle \\(idle: -6\\.2[0-9] deg\\).*throttle 0\\.0000 ")
aw_trim_failure_test("of a pull-up beyond the wing's lift names the load factor"
  data/aircraft/f16.yaml "--airspeed 150 --pull-up 100deg/s"
  "this pull-up needs a load factor of 27\\.7 g, and the wing and full thrust give at most [0-9.]+ g at 150 m/s")
aw_trim_failure_test("on the ground without gear says there is no landing gear"
  data/aircraft/f16.yaml "--ground" "the aircraft has no landing gear")
aw_trim_failure_test("of an aircraft without forces says it has no force model"
  data/aircraft/rigid-body.yaml "--airspeed 50 --altitude 1000" "the aircraft has no force model")
aw_trim_failure_test("that Newton cannot solve says so and gives the residual"
  data/aircraft/f16.yaml "--airspeed 150 --xcg 2" "Newton did not converge: .*; scaled residual [0-9.e+]+ remains")
add_test(NAME "apps: trim of an aircraft with a 1e12 W engine says Newton did not converge"
  COMMAND sh -c "sed 's/max_power_w: 73500.0/max_power_w: 1.0e12/' data/aircraft/sportstar.yaml > \"${CMAKE_CURRENT_BINARY_DIR}/sportstar-1e12w.yaml\" && \"$<TARGET_FILE:aeroworks>\" trim --aircraft \"${CMAKE_CURRENT_BINARY_DIR}/sportstar-1e12w.yaml\" --airspeed 50 --altitude 1000 2>&1; echo exit=$?"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim of an aircraft with a 1e12 W engine says Newton did not converge" PROPERTIES
  PASS_REGULAR_EXPRESSION "Newton did not converge: .*; scaled residual [0-9.e+]+ remains.*exit=1"
  FAIL_REGULAR_EXPRESSION "saturates" LABELS apps)

# At rest the dynamic pressure is ~0: no coefficients or ratios.
add_test(NAME "apps: trim on the ground prints no coefficients"
  COMMAND aeroworks trim --aircraft data/aircraft/c172p.yaml --ground
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim on the ground prints no coefficients" PROPERTIES
  PASS_REGULAR_EXPRESSION ": converged\n.*L/D n/a\n  CL n/a   CD n/a   Cm\\(CG\\) n/a   qbar 0\\.0 Pa" LABELS apps)
add_test(NAME "apps: trim on the ground writes null coefficients in JSON"
  COMMAND aeroworks trim --aircraft data/aircraft/c172p.yaml --ground --format json
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim on the ground writes null coefficients in JSON" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"cd\": null,\n  \"cl\": null,\n  \"cm_cg\": null,.*\"l_over_d\": null," LABELS apps)
add_test(NAME "apps: trim shows the flap setting in its header"
  COMMAND aeroworks trim --aircraft data/aircraft/c172p.yaml --airspeed 50 --altitude 1000 --flaps 10
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim shows the flap setting in its header" PROPERTIES
  PASS_REGULAR_EXPRESSION "straight trim at 50\\.00 m/s TAS, 1000 m, flaps 10 deg: converged\n" LABELS apps)

# The F-16 at xcg 0.35 (relaxed static stability) has a divergent real root at 502 ft/s. A
# mode has only the quantities it can have: a real one no period, a divergent one a time to
# double and no time constant, a decaying one a time constant and no time to double; none
# is given as 0 (JSON null, text n/a).
add_test(NAME "apps: trim --modes gives a divergent real mode a time to double and no period in JSON"
  COMMAND aeroworks trim --aircraft data/aircraft/f16.yaml --airspeed 502ft/s --modes --format json
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim --modes gives a divergent real mode a time to double and no period in JSON" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"imag\": 0\\.0,\n *\"name\": \"[^\"]*\",\n *\"period_s\": null,\n *\"real\": [0-9][^,]*,\n *\"time_constant_s\": null,\n *\"time_to_double_s\": [0-9]"
  FAIL_REGULAR_EXPRESSION "\"(period_s|time_constant_s|time_to_double_s)\": 0\\.0,;\"imag\": 0\\.0,\n *\"name\": \"[^\"]*\",\n *\"period_s\": [0-9];\"real\": -[^,]*,\n *\"time_constant_s\": [^,]*,\n *\"time_to_double_s\": [0-9];\"real\": [0-9][^,]*,\n *\"time_constant_s\": [0-9]"
  LABELS apps)
add_test(NAME "apps: trim --modes prints n/a for what a mode does not have"
  COMMAND aeroworks trim --aircraft data/aircraft/f16.yaml --airspeed 502ft/s --modes
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim --modes prints n/a for what a mode does not have" PROPERTIES
  PASS_REGULAR_EXPRESSION "\n  [a-zA-Z() ]+ +0\\.[0-9]+ +0\\.0000 +[0-9.]+ +-1\\.0000 +n/a +[0-9.]+ \\(doubles\\)\n"
  FAIL_REGULAR_EXPRESSION "\\.[0-9][0-9][0-9][0-9] +0\\.000 ;\\.[0-9][0-9][0-9][0-9] +[^ ]+ +0\\.000( |\n)"
  LABELS apps)

# A sweep's file holds every point it trimmed, as stdout does. At idle the F-16 glides at
# -6.2 deg at 150 m/s, so of gamma -0.3:0.3:0.1 rad the two steepest descents (-17.2 and
# -11.5 deg) cannot be trimmed: they keep their gamma and have converged 0 and no values,
# and the plot says that they are not drawn.
add_test(NAME "apps: trim sweep writes the points that did not converge with converged 0"
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" trim --aircraft data/aircraft/f16.yaml --airspeed 150 --sweep gamma=-0.3:0.3:0.1 --out \"$1\" --format csv >/dev/null 2>&1; echo exit=$?; cat \"$1/trim_sweep.csv\" \"$1/trim_sweep.gp\""
    $<TARGET_FILE:aeroworks> "${CMAKE_CURRENT_BINARY_DIR}/trim-sweep-gamma"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim sweep writes the points that did not converge with converged 0" PROPERTIES
  PASS_REGULAR_EXPRESSION "^exit=1\nairspeed_mps,[^\n]*,converged\n150,0,-17\\.18[0-9]*,nan,[^\n]*,0\n150,0,-11\\.4[0-9]*,nan,[^\n]*,0\n150,0,-5\\.7[0-9]*,[0-9][^\n]*,1\n(150,0,[^\n]*,1\n)(150,0,[^\n]*,1\n)(150,0,[^\n]*,1\n)(150,0,[^\n]*,1\n)#.*set xlabel 'gamma_deg \\(2 of 7 points did not converge and are not drawn\\)'"
  LABELS apps)

# The README's trim examples, exactly as written there: each converges.
set(AW_README_TRIMS
  "--aircraft data/aircraft/f16.yaml --airspeed 502ft/s --modes"
  "--aircraft data/aircraft/c172p.yaml --airspeed 100kt --altitude 1000ft --gamma 3deg"
  "--aircraft data/aircraft/c172p.yaml --airspeed 45m/s --altitude 300m --turn-rate 3deg/s")
set(AW_README_TRIM_N 0)
foreach(args IN LISTS AW_README_TRIMS)
  math(EXPR AW_README_TRIM_N "${AW_README_TRIM_N} + 1")
  separate_arguments(argv UNIX_COMMAND "${args}")
  add_test(NAME "apps: README trim example ${AW_README_TRIM_N} converges"
    COMMAND aeroworks trim ${argv} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("apps: README trim example ${AW_README_TRIM_N} converges" PROPERTIES
    PASS_REGULAR_EXPRESSION ": converged\n" LABELS apps)
endforeach()

# aeroworks ik (platform inverse kinematics), run from the repository root.
function(aw_ik_test name expected)
  add_test(NAME "apps: ik ${name}" COMMAND ${ARGN})
  set_tests_properties("apps: ik ${name}" PROPERTIES
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "${expected}" LABELS apps)
endfunction()
set(AW_MODEL data/platform/aeroworks-model.yaml)
aw_ik_test("neutral pose of the desktop model: level arms, 1500 us on every channel"
  "feasible: yes.*  0 +0.11288 +0.000 +0 +1500.0 +6000\n.*  5 +0.11288 +0.000 +5 +1500.0 +6000\n"
  aeroworks ik --platform ${AW_MODEL} --pose 0 0 0 0 0 0)
aw_ik_test("JSON has every documented key"
  "\"leg_lengths_m\": .*\"servo_angles_deg\": .*\"maestro_targets\": .*\"jacobian_det\": .*\"condition_number\": .*\"feasible\": true.*\"limited_pose\": .*\"base_joints_m\": .*\"platform_joints_m\": "
  aeroworks ik --platform ${AW_MODEL} --pose 0.01 -0.005 -0.003 5deg -2deg 0 --format json)
aw_ik_test("JSON parses even where servo angles are not numbers"
  "\"feasible\": false"
  sh -c "$<TARGET_FILE:aeroworks> ik --platform ${AW_MODEL} --pose 1 0 0 0 0 0 --format json | python3 -m json.tool")
aw_ik_test("an unreachable pose is pulled back and flagged"
  "feasible: no.*commanded pose \\(pulled back: OUT OF RANGE\\): x \\+0\\.0[0-9]+ m"
  aeroworks ik --platform ${AW_MODEL} --pose 1 0 0 0 0 0)
# Each row of the commanded table is one pose: channel 0's pulse is 1500 us plus 10 us a
# degree of its own servo angle (the model's file), 36.643 deg at the pulled-back roll, not
# the 61.7 deg the unreachable 30 deg roll asks for.
aw_ik_test("the commanded pose's table pairs its own servo angles with the pulses sent"
  "  0 +0\\.13264 +61\\.691\n.*commanded pose \\(pulled back: OUT OF RANGE\\).*\n  0 +0\\.12658 +36\\.643 +0 +1866\\.5 +7466\n"
  aeroworks ik --platform ${AW_MODEL} --pose 0 0 0 30deg 0 0)
aw_ik_test("a unit the angle does not take is refused"
  "'10furlong': unknown unit 'furlong' \\(accepted: deg, rad\\)"
  aeroworks ik --platform data/platform/full-size.yaml --pose 0 0 0 10furlong 0 0)
aw_ik_test("a bad platform file names file, line and key"
  "tests/apps/bad-platform.yaml:3: colour: unknown key"
  aeroworks ik --platform tests/apps/bad-platform.yaml --pose 0 0 0 0 0 0)
aw_ik_test("the workspace report lists every axis"
  "x +-0\\.[0-9]+ +0\\.[0-9]+ +m.*yaw +-[0-9.]+ +[0-9.]+ +deg.*combined: .*translation .*sweep: .*rotation .*sweep: "
  aeroworks ik --platform data/platform/full-size.yaml --workspace --grid 5)
# Two views of 6 base edges, 6 plate edges, 6 servo arms and 6 rods; parsed as XML.
aw_ik_test("--draw writes an SVG with the base, plate, arms and rods in two views"
  "^48 lines\n$"
  sh -c "$<TARGET_FILE:aeroworks> ik --platform ${AW_MODEL} --pose 0 0 0 0 0 10deg --draw ${CMAKE_CURRENT_BINARY_DIR}/ik-draw.svg >/dev/null && python3 -c \"print(len(__import__('xml.dom.minidom').dom.minidom.parse(__import__('sys').argv[1]).getElementsByTagName('line')), 'lines')\" ${CMAKE_CURRENT_BINARY_DIR}/ik-draw.svg")

# An empty --draw path is refused (it used to write nothing and exit 0); one that cannot be
# written says why. Through the shell: an empty argument does not survive a CMake list
# (and no ";" either: the function would split the command there).
aw_ik_test("refuses an empty --draw path"
  "--draw: needs a file name, not an empty one.*exit=[1-9]"
  sh -c "$<TARGET_FILE:aeroworks> ik --platform ${AW_MODEL} --pose 0 0 0 0 0 0 --draw '' 2>&1 || echo exit=$?")
aw_ik_test("--draw into a missing directory names the system's reason"
  "cannot write /nonexistent-aeroworks-dir/ik.svg: No such file or directory.*exit=1"
  sh -c "$<TARGET_FILE:aeroworks> ik --platform ${AW_MODEL} --pose 0 0 0 0 0 0 --draw /nonexistent-aeroworks-dir/ik.svg 2>&1 || echo exit=$?")

# aeroworks run's command line: numbers out of range, NaN included, are refused by name.
function(aw_run_option_test name expected)
  add_test(NAME "apps: run ${name}" COMMAND aeroworks run data/scenarios/cruise.yaml ${ARGN}
    --out ${CMAKE_CURRENT_BINARY_DIR}/run-option-test)
  set_tests_properties("apps: run ${name}" PROPERTIES
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "${expected}" LABELS apps)
endfunction()
aw_run_option_test("refuses a duration that is not a number"
  "--duration: Value nan not a number in \\[0, 86400\\]" --duration nan)
aw_run_option_test("refuses a frame rate that is not a number"
  "--rate: Value nan not a number in \\[20, 1000\\]" --rate nan)
aw_run_option_test("refuses a frame rate below 20 Hz"
  "--rate: Value 19 not a number in \\[20, 1000\\]" --rate 19)
# An empty argument does not survive a CMake list, so this one goes through the shell.
add_test(NAME "apps: run refuses an input timeout given no value"
  COMMAND sh -c "$<TARGET_FILE:aeroworks> run data/scenarios/cruise.yaml --input-timeout '' --out ${CMAKE_CURRENT_BINARY_DIR}/run-option-test")
set_tests_properties("apps: run refuses an input timeout given no value" PROPERTIES
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "--input-timeout: '' is not a number" LABELS apps)
aw_run_option_test("refuses an input timeout in a unit of another dimension"
  "--input-timeout: '3kg': unknown unit 'kg'" --input-timeout 3kg)
aw_run_option_test("refuses an input timeout of zero"
  "--input-timeout: must be between 0 and 600 s" --input-timeout 0)

# An --out that names a file is a usage error (105), with the file named, as trim's is.
add_test(NAME "apps: run refuses an --out that names a file"
  COMMAND sh -c "$<TARGET_FILE:aeroworks> run data/scenarios/cruise.yaml --duration 1 --fast --out README.md 2>&1 || echo exit=$?")
set_tests_properties("apps: run refuses an --out that names a file" PROPERTIES
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "--out: 'README.md' is not a folder.*exit=105" LABELS apps)

# aeroworks run end to end, on the real executable.
aw_add_test_suite(apps_run
  SOURCES test_run.cpp test_manoeuvres.cpp
  DEPS aeroworks::app nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps_run PRIVATE AW_AEROWORKS="$<TARGET_FILE:aeroworks>")
target_link_libraries(test_apps_run PRIVATE util)
add_dependencies(test_apps_run aeroworks)

# aeroworks run as a DDS peer: the real executable with aeroworks monitor and the test peer
# (tests/comms/dds/aw_dds_peer) as other processes, on loopback only.
aw_add_test_suite(apps_run_dds
  SOURCES test_run_dds.cpp
  DEPS aeroworks::app nlohmann_json::nlohmann_json)
add_dependencies(test_apps_run_dds aeroworks aw_dds_peer)
