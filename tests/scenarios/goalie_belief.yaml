name: the goalie knows where it is
description: >
  A robot's own belief (RobotStatus) against the truth: red's goalie,
  which starts on its kick-off spot and localises from the beacons, is
  within 0.25 m of its true position 3 s into play.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
  - name: localised
    after_s: 3
    expect:
      - pose_error: {robot: red-1, below_m: 0.25}
