#include "launch/eval/shootout_eval.h"

#include "worldsim/physics/world.h"

namespace legged::launch::eval {

std::vector<ShootoutEvalCell> evaluate_shootout_kicks(const ShootoutEvalSetup& setup,
                                                      const std::function<void(size_t, size_t)>& progress) {
  std::vector<ShootoutEvalCell> cells;
  for (size_t s = 0; s < setup.strikers.size(); ++s) {
    for (size_t g = 0; g < setup.goalies.size(); ++g) {
      if (progress) progress(s, g);
      const ShootoutGoalie& goalie = setup.goalies[g];
      ShootoutEvalCell cell;
      cell.striker = setup.strikers[s].name;
      cell.goalie = goalie.label;
      int64_t ticks = 0;
      for (int k = 1; k <= setup.kicks; ++k) {
        KickSetup kick{setup.field, setup.robot, setup.robot_distance, setup.strikers[s], goalie.team, kick_seed(setup.seed, 0, k),
                       setup.kick_duration_s};
        kick.goalie_plays = goalie.plays;
        const KickOutcome outcome = simulate_kick(kick);
        cell.goals += outcome.goal ? 1 : 0;
        ticks += outcome.ticks;
      }
      cell.kicks = setup.kicks;
      cell.mean_kick_s = setup.kicks > 0 ? ticks * kTickS / setup.kicks : 0.0;
      cells.push_back(cell);
    }
  }
  return cells;
}

}  // namespace legged::launch::eval
