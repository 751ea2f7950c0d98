name: two robots locked together are separated
description: >
  Seed 8.1.1, in seed 5's match: red-3 and blue-2 push against each other
  for 3 s (centres closer than 0.3 m, each moving less than 5 cm); the
  referee moves each 0.2 m away from their midpoint, and play goes on.
  (Put down nose to nose by hand, two robots here turn off each other or
  squeeze the ball out before the 3 s are up, so the scenario uses the
  lock that this seeded match plays into.)
match: {home: unsw, away: cmu, half_s: 60, seed: 5, camera: blobs}
steps:
  - name: no separation while the robots play apart
    when: [{state: playing}]
    timeout_s: 5
  - name: separated
    on_event: robots_separated
    timeout_s: 40
    expect:
      - event: {type: robots_separated, robot: red-3}
      - event: {type: robots_separated, robot: blue-2}
  - name: apart
    after_ticks: 1
    expect:
      - distance: {from: red-3, to: blue-2, above_m: 0.35}
      - state: playing
