name: a robot that crashes is taken off and comes back
description: >
  blue-3's process is killed (SIGKILL) mid-play; the launcher reports the
  loss, the referee takes the robot off the field (robot_lost), the
  supervisor restarts it as a rebooted robot, and when it answers again the
  referee puts it back (robot_returned). The match ends normally.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs, restart: on-failure}
steps:
  - name: kill blue-3
    at_tick: 150
    do:
      - kill: blue-3
  - name: lost
    on_event: {type: robot_lost, robot: blue-3}
    timeout_s: 10
  - name: returned
    on_event: {type: robot_returned, robot: blue-3}
    timeout_s: 20
    expect:
      - state: playing
