name: half time with ends switched
description: >
  At the end of the first half the referee announces half time, starts
  half 2 with the ends switched (blue now attacks the yellow goal) and
  gives the kick-off to blue, who did not kick off the first half.
match: {home: unsw, away: cmu, half_s: 6, seed: 3, camera: blobs}
steps:
  - name: first half, red attacks yellow
    when: [{state: playing}]
    timeout_s: 5
    expect:
      - half: 1
      - attacks_yellow: red
      - kickoff: red
  - name: half time
    on_event: half_time
    timeout_s: 10
    expect:
      - half: 2
      - attacks_yellow: blue
      - kickoff: blue
      - event: {type: kickoff, team: blue}
      - event: second_half
  - name: the second half is played
    when: [{state: playing}]
    timeout_s: 5
    expect:
      - half: 2
      - score: [0, 0]
