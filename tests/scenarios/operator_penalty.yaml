name: an operator penalty and its expiry
description: >
  `ref penalize blue 2 --reason pushing` takes blue-2 off the field for
  30 s of game time; it is then put back by itself (unpenalized) and plays
  on. A second penalize of the same robot meanwhile is rejected.
match: {home: unsw, away: cmu, half_s: 60, seed: 5, camera: blobs}
steps:
  - name: penalize
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize blue 2
        reason: pushing
        id: push
  - name: off the field
    after_ticks: 1
    expect:
      - answer: {id: push, applied: true}
      - event: {type: penalized, robot: blue-2, detail_contains: "pushing"}
      - penalized: blue-2
    do:
      - ref: penalize blue 2
        id: again
  - name: a second penalty is refused
    after_ticks: 1
    expect:
      - answer: {id: again, applied: false, detail_contains: "already penalized"}
  - name: no return before the 30 s are up
    after_ticks: 0
    never: [{type: unpenalized, robot: blue-2}]
    for_s: 29
  - name: back on the field
    on_event: {type: unpenalized, robot: blue-2}
    timeout_s: 10  # 30 s of game time; the clock stops for a goal and its kick-off
    expect:
      - not_penalized: blue-2
