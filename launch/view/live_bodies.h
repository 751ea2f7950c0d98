// The match log's record bodies (common/matchlog/log_record.h) made from
// the DDS samples the live view reads, so that live frames and replayed
// ones have the same shape. Pure functions.
#pragma once

#include <nlohmann/json.hpp>

#include "game.h"
#include "referee.h"
#include "status.h"
#include "world.h"

namespace legged::launch::view {

nlohmann::json truth_body(const legged::msg::WorldTruth& truth);
// The kGameState body's "game" object; null when the sample is malformed.
nlohmann::json game_body(const legged::msg::GameState& game);
nlohmann::json event_body(const legged::msg::RefereeEvent& event);
nlohmann::json status_body(const legged::msg::RobotStatus& status);

}  // namespace legged::launch::view
