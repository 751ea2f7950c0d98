# Who may write and read which DDS topic, and how each topic is protected
# (docs/security.md). `legged keys init` turns this file into the signed
# governance document and one signed permissions document per identity.
#
# Identities: world, referee, robot-red-1 .. robot-blue-3, operator (runs
# `legged ref` and `legged match`), tournament (runs `legged tournament`),
# monitor (a viewer: reads, never writes). Anything not granted is denied.

# Certificates and grants are valid this many days from `keys init`;
# running it again makes new keys (rotation).
validity_days: 90
domains: {min: 0, max: 232}

# The partitions of the robot-written topics: a robot writes only in its
# own (red-1), readers listen on all six.
robots: &robots [red-1, red-2, red-3, blue-1, blue-2, blue-3]

# Discovery (which endpoints exist, their topics) is encrypted: an
# outsider learns nothing about the match. Liveliness is signed.
discovery_protection: encrypt
liveliness_protection: sign

# Protection per topic, first match wins. `metadata` protects each RTPS
# submessage of the topic: the DATA submessage with its payload, and the
# heartbeats, acknacks and gaps; `data` would protect the payload alone.
# encrypt: AES-GCM (confidential and authentic); sign: AES-GMAC (authentic,
# readable on the wire); none. Every topic is protected at the submessage
# and not again at the payload: that covers every sample's bytes as well,
# and Fast DDS 2.9.1's payload protection made readers fail to decode
# samples over and over (the launcher's RefereeEvent on one host, the
# referee's WorldTruth across hosts; docs/security.md).
topics:
  - topic: legged/TeamMessage/*
    data: none
    metadata: encrypt
    why: a team's plans are its own; the other team's robots must not read them, on the wire either
  - topic: legged/WorldTruth
    data: none
    metadata: encrypt
    why: ground truth (every pose, the ball) is what robots must never see
  - topic: legged/SensorFrame/*
    data: none
    metadata: encrypt
    why: a robot's camera is private to it
  - topic: legged/RobotStatus
    data: none
    metadata: encrypt
    why: a robot's belief (pose, ball, intention) would tell the other team as much as its team messages
  - topic: legged/ActuatorCommand
    data: none
    metadata: sign
    why: what a robot does is seen on the field anyway; it must come from that robot
  - topic: legged/GameState
    data: none
    metadata: sign
    why: public (everyone reads the score and the state) but only the referee may set it
  - topic: legged/WorldControl
    data: none
    metadata: sign
    why: the referee's orders to the world (place, pause, end) must be the referee's
  - topic: legged/RefereeCommand
    data: none
    metadata: sign
    why: an operator's command is public, but only the operator, the tournament runner and a scenario's launcher may give one
  - topic: legged/RefereeEvent
    data: none
    metadata: sign
    why: public answers and events, from the referee only
  - topic: legged/TournamentState
    data: none
    metadata: sign
    why: public (pools, tables, the bracket, live scores) but only the tournament referee may set it
  - topic: "*"
    data: none
    metadata: encrypt
    why: any other topic is protected; no grant below names one, so nobody may use it

identities:
  world:
    publish:
      - topics: [legged/SensorFrame/*, legged/WorldTruth]
    subscribe:
      - topics: [legged/ActuatorCommand]
        partitions: *robots
      - topics: [legged/GameState, legged/WorldControl]
  referee:
    publish:
      - topics: [legged/GameState, legged/WorldControl, legged/RefereeEvent, legged/TournamentState]
    subscribe:
      - topics: [legged/WorldTruth, legged/RefereeCommand]
      # The match log (--log) records each robot's belief.
      - topics: [legged/RobotStatus]
        partitions: *robots
  # One identity per robot, robot-${robot}: ${robot} is its partition
  # (red-1), ${team} its team (red).
  robot:
    publish:
      - topics: [legged/ActuatorCommand, legged/RobotStatus, "legged/TeamMessage/${team}"]
        partitions: ["${robot}"]
    subscribe:
      - topics: ["legged/SensorFrame/${robot}", legged/GameState]
      - topics: ["legged/TeamMessage/${team}"]
        partitions: *robots
  operator:
    publish:
      - topics: [legged/RefereeCommand]
    subscribe:
      - topics: [legged/RefereeEvent, legged/GameState]
  tournament:
    publish:
      - topics: [legged/RefereeCommand]
    subscribe:
      - topics: [legged/RefereeEvent, legged/GameState, legged/TournamentState]
  # A viewer (legged view, legged match --view): the field, the beliefs and
  # any robot's camera.
  monitor:
    subscribe:
      - topics: [legged/GameState, legged/RefereeEvent, legged/WorldTruth, legged/TournamentState]
      - topics: [legged/SensorFrame/*]
      - topics: [legged/RobotStatus]
        partitions: *robots
  # legged scenario's launcher: it gates the referee and gives its commands,
  # and checks the world's truth, the referee's orders to the world and the
  # robots' beliefs.
  scenario:
    publish:
      - topics: [legged/RefereeCommand]
    subscribe:
      - topics: [legged/RefereeEvent, legged/GameState, legged/WorldTruth, legged/WorldControl]
      - topics: [legged/RobotStatus]
        partitions: *robots
