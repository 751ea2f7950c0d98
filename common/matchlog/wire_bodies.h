// The match log's record bodies (log_record.h) made from the wire samples
// and the GameState, one definition for every writer of them: the
// referee's log (referee/app/match_record) and the live view's frames
// (launch/view), so a frame seen live and the same tick replayed are the
// same JSON.
//
// Numbers: the physics is single precision, so most poses are floats
// widened to double (-1.2999999523162842); log_number() writes those as
// the shortest decimal that reads back as the same float (-1.3), a third
// of the characters and far better compressed. Any other value is exact.
// Pure functions.
#pragma once

#include <nlohmann/json.hpp>

#include "common/core/game_state.h"
#include "status.h"
#include "world.h"

namespace legged::matchlog {

double log_number(double v);

// The kTruth body.
nlohmann::json truth_body(const legged::msg::WorldTruth& truth);
// The "game" object of the kGameState body.
nlohmann::json game_object(const GameState& game);
// The kRobotStatus body.
nlohmann::json robot_status_body(const legged::msg::RobotStatus& status);

}  // namespace legged::matchlog
