name: a penalty shoot-out kick
description: >
  The shoot-out's kick inside a match: red's striker 0.35 m behind the ball
  on the penalty spot (0.65 m in front of the yellow goal line), blue's
  goalie on its line, every other robot penalised. The striker takes the
  ball past the goalie and scores within the shoot-out kick's 15 s.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: the set-up
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize red 1
      - ref: penalize red 3
      - ref: penalize blue 2
      - ref: penalize blue 3
      - place_ball: [0.85, 0.0]
      - place_robot: {robot: red-2, x_m: 0.5, y_m: 0.0, heading_rad: 0}
      - place_robot: {robot: blue-1, x_m: 1.42, y_m: 0.1, heading_rad: 3.14159}
  - name: the ball is kicked off the spot
    when: [{ball_in: {x_m: [0.9, 2.0]}}]
    timeout_s: 5
  - name: the goal
    on_event: {type: goal, team: red}
    timeout_s: 15
    expect:
      - score: [1, 0]
