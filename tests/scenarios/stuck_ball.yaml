name: a stuck ball is dropped on the nearest neutral spot
description: >
  With only the goalies on the field (the others penalised) a ball put
  down by the +y wall makes no progress; after 10 s the referee drops it
  on the nearest neutral spot, (0.75, 0.5).
match: {home: unsw, away: cmu, half_s: 60, seed: 3, camera: blobs}
steps:
  - name: clear the field
    when: [{state: playing}]
    timeout_s: 5
    do:
      - ref: penalize red 2
      - ref: penalize red 3
      - ref: penalize blue 2
      - ref: penalize blue 3
      - place_ball: [0.3, 0.85]
  - name: no drop ball before 10 s
    after_ticks: 1
    never: [dropball]
    for_s: 9.5
  - name: dropped
    on_event: dropball
    timeout_s: 2
    expect:
      - event: {type: dropball, detail_contains: "(0.75, 0.5)"}
  - name: the ball is on the spot
    after_ticks: 1
    expect:
      - ball_in: {x_m: [0.74, 0.76], y_m: [0.49, 0.51]}
