name: the referee places the ball and a robot by hand
description: >
  `place ball X Y` and `place red 3 X Y HEADING` move them through
  WorldControl at the next tick; the world truth shows them there.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
    do:
      - place_ball: [0.2, -0.3]
        id: ball
      - place_robot: {robot: red-3, x_m: -0.6, y_m: -0.7, heading_rad: 1.57}
        id: robot
  - name: placed
    after_ticks: 1
    expect:
      - answer: {id: ball, applied: true}
      - answer: {id: robot, applied: true}
      - event: {type: placed, robot: red-3}
      - robot_at: {robot: red-3, x_m: -0.6, y_m: -0.7, within_m: 0.02}
      - ball_in: {x_m: [0.19, 0.21], y_m: [-0.31, -0.29]}
      - distance: {from: red-3, to: ball, above_m: 0.8}
