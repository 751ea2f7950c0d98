name: a manual match waits for the operator's start
description: >
  With `manual: true` the referee stays in INITIAL (robots standing) until
  the operator's `ref state ready`; then the kick-off sequence runs as
  usual.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs, manual: true}
steps:
  - name: still in INITIAL
    at_tick: 40
    expect:
      - state: initial
      - no_event: {type: kickoff, since_start: true}
    do:
      - ref: state ready
        id: start
  - name: started by the operator
    after_ticks: 1
    expect:
      - answer: {id: start, applied: true}
      - state: ready
      - event: {type: kickoff, team: red}
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
