#include "robot/localisation/percepts_adapter.h"

namespace legged::robot::localisation {

LandmarkObservations landmarks_from_percepts(const Percepts& percepts, bool attacks_yellow) {
  LandmarkObservations out;
  for (const BeaconPercept& b : percepts.beacons) {
    if (!b.object.seen || b.beacon_index < 0) continue;
    out.beacons.push_back(
        {b.beacon_index, b.object.position_m.norm(), b.object.position_m.angle_rad(), b.object.confidence});
  }
  auto add_goal = [&](const ObjectPercept& g, bool yellow) {
    if (!g.seen) return;
    GoalObservation o;
    o.goal = yellow == attacks_yellow ? TeamGoal::kTarget : TeamGoal::kOwn;
    o.distance_m = g.position_m.norm();
    o.bearing_rad = g.position_m.angle_rad();
    o.confidence = g.confidence;
    out.goals.push_back(o);
  };
  add_goal(percepts.yellow_goal, true);
  add_goal(percepts.blue_goal, false);
  return out;
}

std::optional<BallObservation> ball_from_percepts(const Percepts& percepts) {
  if (!percepts.ball.seen) return std::nullopt;
  return BallObservation{percepts.ball.position_m.norm(), percepts.ball.position_m.angle_rad(),
                         percepts.ball.confidence};
}

std::vector<ObstacleSighting> obstacles_from_percepts(const Percepts& percepts) {
  std::vector<ObstacleSighting> out;
  for (const RobotPercept& r : percepts.robots) {
    if (!r.object.seen) continue;
    out.push_back({r.team == TeamColour::kRed ? ObstacleId::kRed : ObstacleId::kBlue, r.object.position_m.norm(),
                   r.object.position_m.angle_rad()});
  }
  return out;
}

}  // namespace legged::robot::localisation
