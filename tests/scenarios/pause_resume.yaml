name: pause and resume
description: >
  `ref pause` stops the world and the clock: a ball put down with the pause
  stays where it is while robots stand still and no foul or goal is called;
  `ref resume` restarts play.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: pause with the ball beside red-2
    when: [{state: playing}]
    timeout_s: 5
    do:
      - place_ball: [-0.05, 0.0]
      - pause: true
        id: stop
  - name: paused
    after_ticks: 1
    expect:
      - answer: {id: stop, applied: true}
      - paused: true
      - event: paused
  - name: nothing moves for 3 s
    after_ticks: 0
    never: [goal, dropball, penalized]
    for_s: 3
  - name: still there, the clock stopped
    after_ticks: 0
    expect:
      - ball_in: {x_m: [-0.06, -0.04], y_m: [-0.01, 0.01]}
      - paused: true
      - clock_s: {above: 59.9}  # 60 s halves, paused within the first 0.1 s of play
    do:
      - resume: true
        id: go
  - name: play again
    after_ticks: 1
    expect:
      - answer: {id: go, applied: true}
      - paused: false
      - event: resumed
  - name: the clock runs again
    after_s: 1
    expect:
      - clock_s: {below: 59.0}
