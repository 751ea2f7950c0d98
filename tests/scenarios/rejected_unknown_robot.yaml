name: a command naming an unknown robot is rejected and changes nothing
description: >
  Commands for a team or a player that does not exist are answered as
  rejected ("unknown robot") and change neither the penalties, the score
  nor the state.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize green 2
        id: bad-team
      - ref: unpenalize red 4
        id: bad-player
      - ref: place blue 0 0.0 0.0 0.0
        id: bad-place
  - name: answered, rejected
    after_ticks: 1
    expect:
      - answer: {id: bad-team, applied: false, detail_contains: "unknown robot: no team green"}
      - answer: {id: bad-player, applied: false, detail_contains: "unknown robot: player 4"}
      - answer: {id: bad-place, applied: false, detail_contains: "unknown robot: player 0"}
      - no_event: penalized
      - no_event: placed
      - score: [0, 0]
      - state: playing
      - paused: false
      - not_penalized: blue-2
