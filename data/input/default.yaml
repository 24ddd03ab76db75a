# Joystick mapping: which SDL axis and button drives which pilot command.
#
# Axis and button numbers are SDL's (print them with `sdl2-jstest --list` or jstest).
# Each axis is shaped in order: invert, dead zone, expo (comms/input_mapping.hpp):
#   dead_zone  fraction of full travel around centre that reads 0 (0..0.5)
#   expo       0 = linear, 1 = cubic; softer near centre, same full deflection (0..1)
# Command signs (DESIGN.md): +elevator = stick pushed (nose down), +aileron = stick left
# (roll left), +rudder = left pedal (yaw left). A typical stick reads pushed and left as
# negative and right as positive, hence the inversions below. Throttle and brakes are
# 0..1; a throttle lever that reads -1 at full power is inverted.

device_name_contains: ""   # the first joystick whose name contains this text; "" = any

axes:
  elevator: {axis: 1, invert: true, dead_zone: 0.05, expo: 0.3}
  aileron:  {axis: 0, invert: true, dead_zone: 0.05, expo: 0.3}
  rudder:   {axis: 3, invert: true, dead_zone: 0.08, expo: 0.2}
  throttle: {axis: 2, invert: true, dead_zone: 0.02}

buttons:
  brakes: 0       # full brakes while held
  flaps_up: 4     # one detent up per press
  flaps_down: 5   # one detent down per press
  pause: 7        # toggles the simulation's pause (thesis 8.5.5, PAUSE indicator)

flaps:
  detents_deg: [0, 10, 20, 30]   # Cessna 172P flap settings
