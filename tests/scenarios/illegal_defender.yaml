name: the illegal defender is penalised and returned
description: >
  Seed 1.2.2: one defender is allowed in the penalty region in front of its
  goal. Blue defends the yellow goal (+x) with its goalie in the region;
  two more blue robots put into the region are both penalised (the goalie
  entered first and stays), taken off for 30 s of game time, then returned
  on the halfway line by the +y wall in their own half.
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: playing
    when: [{state: playing}]
    timeout_s: 5
    do:
      - place_robot: {robot: blue-2, x_m: 1.2, y_m: 0.25, heading_rad: 3.14}
      - place_robot: {robot: blue-3, x_m: 1.1, y_m: -0.25, heading_rad: 3.14}
  - name: the second and third defenders are penalised
    on_event: {type: penalized, robot: blue-2, detail_contains: "illegal defender"}
    timeout_s: 2
    expect:
      - event: {type: penalized, robot: blue-3, detail_contains: "illegal defender"}
      - penalized: blue-2
      - penalized: blue-3
      - not_penalized: blue-1
  - name: off the field for the penalty
    after_s: 1
    expect:
      - robot_in: {robot: blue-2, x_m: [-10, 10], y_m: [1.0, 10]}
  - name: returned after 30 s of play
    on_event: {type: unpenalized, robot: blue-2}
    timeout_s: 40  # 30 s of game time; the clock stops for a goal and its kick-off
    expect:
      - not_penalized: blue-2
      - robot_in: {robot: blue-2, x_m: [0.0, 0.8], y_m: [0.4, 1.0]}
