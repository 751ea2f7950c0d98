name: the goalie clears a ball in its penalty area
description: >
  Seed 8.2: with only the goalies on the field, a ball put down in red's
  penalty area (red defends the blue goal at -x) is cleared out of the area
  by red's goalie, and no goal is conceded meanwhile.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: the ball in red's penalty area
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize red 2
      - ref: penalize red 3
      - ref: penalize blue 2
      - ref: penalize blue 3
      - place_ball: [-1.1, 0.25]
  - name: cleared out of the area
    when: [{ball_in: {x_m: [-0.80, 1.6]}}]
    timeout_s: 20
    expect:
      - score: [0, 0]
      - no_event: goal
      - distance: {from: red-1, to: ball, below_m: 0.6}
