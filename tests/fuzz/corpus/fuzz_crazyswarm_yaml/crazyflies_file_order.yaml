# A Crazyswarm2 swarm file for tst_missionimport (and tst_cli_import), written in the format of IMRCLab/crazyswarm2
# crazyflie/config/crazyflies.yaml (docs2/usage.rst): four Crazyflies in a row and one disabled,
# two robot types with battery thresholds, and keys SwarmStation has no use for.
fileversion: 3

robots:
  cf1:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [-0.75, 0.0, 0.0]
    type: cf21
  cf2:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E702
    initial_position: [-0.25, 0.0, 0.0]
    type: cf21  # see robot_types
    firmware_params:
      kalman:
        pNAcc_xy: 1.0
  cf3:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E703
    initial_position: [0.25, 0, 0]
    type: cf21_mocap_deck
    reference_frame: "world"
  cf7:
    enabled: false
    uri: radio://0/80/2M/E7E7E7E707
    initial_position: [0.0, -0.5, 0.0]
    type: cf21
  cf4:
    enabled: true
    uri: radio://0/90/2M/E7E7E7E704
    initial_position: [0.75, 0.0, 0.0]
    type: cf21_mocap_deck
    led_colour: blue  # not a Crazyswarm2 key

robot_types:
  cf21:
    motion_capture:
      tracking: "librigidbodytracker"
      marker: default_single_marker
      dynamics: default
    big_quad: false
    battery:
      voltage_warning: 3.8  # V
      voltage_critical: 3.7 # V
  cf21_mocap_deck:
    motion_capture:
      tracking: "librigidbodytracker"
      marker: mocap_deck
      dynamics: default
    big_quad: false
    battery:
      voltage_warning: 3.9
      voltage_critical: 3.75
  cf21_brushless:
    big_quad: false

all:
  firmware_logging:
    enabled: true
    default_topics:
      pose:
        frequency: 10 # Hz
  firmware_params:
    stabilizer:
      estimator: 2
      controller: 2
  reference_frame: "world"
  broadcasts:
    num_repeats: 15
    delay_between_repeats_ms: 1
