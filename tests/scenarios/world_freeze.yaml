name: the match survives its world server freezing
description: >
  worldsim is stopped (SIGSTOP) for 1.5 s of wall time and then continued;
  the lockstep waits for it and play goes on without a robot being lost.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: freeze the world
    at_tick: 120
    do:
      - stop: worldsim
        ms: 1500
  - name: play goes on
    at_tick: 200
    never: [robot_lost, robot_inactive]
    for_s: 4
  - name: still playing
    after_ticks: 0
    expect:
      - state: playing
