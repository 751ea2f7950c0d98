name: the striker challenge set-up scores
description: >
  Seed 9.1, the striker challenge: one red robot alone on the field (every
  other robot penalised), the ball in the front half between the striker and
  the yellow goal; the striker scores within 60 s.
match: {home: unsw, away: cmu, half_s: 120, seed: 7, camera: blobs}
steps:
  - name: the set-up
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize red 1
      - ref: penalize red 3
      - ref: penalize blue 1
      - ref: penalize blue 2
      - ref: penalize blue 3
      - place_robot: {robot: red-2, x_m: -0.4, y_m: 0.1, heading_rad: 0.3}
      - place_ball: [0.6, 0.2]
  - name: goal
    on_event: {type: goal, team: red}
    timeout_s: 60
    expect:
      - score: [1, 0]
