// One played tournament match's result: the match referee's own result
// file read back, a drawn knockout match decided by a shoot-out of kicks
// played on the engine (shootout_kick.h), and matches/<id>.json written:
// the referee's result plus "match_id", "stage", "tries", "domain" and any
// "shootout" ({home_kicks, away_kicks, score, kick_s, wall_s, by_lot}).
// Pure but for the files it reads and writes; safe to call from several
// threads at once for different matches.
#pragma once

#include <string>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "referee/app/tournament/tournament_files.h"
#include "referee/tournament/tournament.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::referee {

struct FixtureResultSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  TeamConfig home;
  TeamConfig away;
  double kick_s = 15.0;               // PLAYING time of one penalty kick
  int max_sudden_death_rounds = 50;
};

// Errors: no readable result, a match that did not finish, a result of
// other teams, a failed shoot-out, an unwritable file.
Expected<tournament::MatchResult> finish_fixture(const TournamentFiles& files, const tournament::Fixture& f,
                                                 const FixtureResultSetup& setup, int tries, int domain);

}  // namespace legged::referee
