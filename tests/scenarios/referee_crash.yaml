name: the match survives its referee crashing
description: >
  The referee is killed (SIGKILL) mid-play; the supervisor restarts it with
  --resume, it rebuilds its state from its journal, and the match goes on
  from where it was: same score, still playing, and the scenario's later
  commands are still answered.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs, restart: on-failure}
steps:
  - name: kill the referee
    at_tick: 150
    expect:
      - state: playing
    do:
      - kill: referee
  - name: the game goes on
    at_tick: 300
    expect:
      - state: playing
      - score: [0, 0]
      - half: 1
    do:
      - ref: goal red
        id: after-crash
  - name: the restarted referee answers
    after_ticks: 1
    expect:
      - answer: {id: after-crash, applied: true}
      - score: [1, 0]
