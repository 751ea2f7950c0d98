// The match log's record bodies (common/matchlog/log_record.h) of the DDS
// samples the live view reads that the referee's log makes from its own
// state: the GameState sample and the RefereeEvent. Truth and RobotStatus
// bodies come from common/matchlog/wire_bodies.h, as in the log, so live
// frames and replayed ones are the same JSON. Pure functions.
#pragma once

#include <nlohmann/json.hpp>

#include "game.h"
#include "referee.h"

namespace legged::launch::view {

// The kGameState body's "game" object; null when the sample is malformed.
nlohmann::json game_body(const legged::msg::GameState& game);
nlohmann::json event_body(const legged::msg::RefereeEvent& event);

}  // namespace legged::launch::view
