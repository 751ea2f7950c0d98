name: a goal awarded by the operator
description: >
  `ref goal blue` while playing scores for blue, is answered as applied,
  and red (who conceded) kicks off next.
match: {home: unsw, away: cmu, half_s: 60, seed: 5, camera: blobs}
steps:
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: goal blue
        id: award
  - name: the goal is counted
    after_ticks: 1
    expect:
      - answer: {id: award, applied: true, detail_contains: "goal for blue"}
      - score: [0, 1]
      - kickoff: red
      - event: {type: goal, team: blue}
  - name: red kicks off
    when: [{state: ready}]
    timeout_s: 3
    expect:
      - event: {type: kickoff, team: red}
