name: a goal and the kick-off that follows
description: >
  Seed 3's match: red's first goal in the yellow goal counts from the ball
  in the goal (WorldTruth), the clock stops for the celebration, then READY
  with the team that conceded (blue) kicking off from the centre spot.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: the first goal
    on_event: {type: goal, team: red}
    timeout_s: 40
    expect:
      - score: [1, 0]
      - event: {type: goal, detail_contains: "yellow goal"}
  - name: ready for the kick-off after the celebration
    when: [{state: ready}]
    timeout_s: 3
    expect:
      - kickoff: blue
      - event: {type: kickoff, team: blue}
      - score: [1, 0]
  - name: the ball is back on the centre spot
    after_ticks: 1
    expect:
      - ball_in: {x_m: [-0.01, 0.01], y_m: [-0.01, 0.01]}
      - ball_in_goal: none
