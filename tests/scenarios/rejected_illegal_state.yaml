name: commands illegal in the current state are rejected and change nothing
description: >
  In READY a goal, a jump to PLAYING and a drop ball are illegal: each is
  answered as rejected ("illegal in this state") and the game goes on to
  SET as before. A ball placed off the field is refused as a bad argument.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: in READY
    at_tick: 5
    expect:
      - state: ready
    do:
      - ref: goal red
        id: early-goal
      - ref: state playing
        id: skip-set
      - ref: dropball
        id: early-drop
      - place_ball: [2.0, 0.0]
        id: off-field
  - name: all rejected
    after_ticks: 1
    expect:
      - answer: {id: early-goal, applied: false, detail_contains: "illegal in this state"}
      - answer: {id: skip-set, applied: false, detail_contains: "illegal in this state"}
      - answer: {id: early-drop, applied: false, detail_contains: "illegal in this state"}
      - answer: {id: off-field, applied: false, detail_contains: "off the field"}
      - score: [0, 0]
      - state: ready
      - no_event: goal
      - no_event: dropball
  - name: the sequence goes on unchanged
    when: [{state: set}]
    timeout_s: 3
    expect:
      - score: [0, 0]
