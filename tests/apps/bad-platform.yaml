# A platform file with a key nobody reads: loading must stop and name file, line and key.
name: misspelt rig
colour: red
head_offset_m: [0.0, 0.0, -1.0]
base: {radius_m: 1.0, angles_deg: [-10, 10, 110, 130, 230, 250]}
platform: {radius_m: 0.5, angles_deg: [-50, 50, 70, 170, 190, 290]}
max_condition_number: 60
actuator: {type: linear, min_length_m: 1.2, max_length_m: 1.6, max_speed_mps: 0.5, max_acceleration_mps2: 5}
