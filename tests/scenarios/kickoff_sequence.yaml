name: kick-off and the ready, set, playing sequence
description: >
  The referee leaves INITIAL at once: READY with red kicking off and the
  ball on the centre spot, then SET (robots still), then PLAYING with the
  clock running.
match: {home: unsw, away: cmu, half_s: 20, seed: 3, camera: blobs}
steps:
  - name: ready after the first tick
    at_tick: 0
    expect:
      - state: ready
      - kickoff: red
      - half: 1
      - event: {type: kickoff, team: red}
      - ball_in: {x_m: [-0.01, 0.01], y_m: [-0.01, 0.01]}
  - name: set
    when: [{state: set}]
    timeout_s: 5
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
    expect:
      - score: [0, 0]
      - paused: false
