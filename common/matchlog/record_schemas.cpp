#include "common/matchlog/record_schemas.h"

#include <string>
#include <utility>

namespace legged::matchlog {

using nlohmann::json;

namespace {

json typed(const char* type, const char* description) { return {{"type", type}, {"description", description}}; }
json integer(const char* description) { return typed("integer", description); }
json number(const char* description) { return typed("number", description); }
json boolean(const char* description) { return typed("boolean", description); }
json string(const char* description) { return typed("string", description); }

json xy(const char* description) {
  return {{"type", "array"},
          {"description", description},
          {"items", {{"type", "number"}}},
          {"minItems", 2},
          {"maxItems", 2}};
}

json array_of(json items, const char* description) {
  return {{"type", "array"}, {"description", description}, {"items", std::move(items)}};
}

// An object whose every listed property is required.
json object(const char* description, json properties) {
  json required = json::array();
  for (const auto& [name, _] : properties.items()) required.push_back(name);
  return {{"type", "object"},
          {"description", description},
          {"properties", std::move(properties)},
          {"required", std::move(required)}};
}

json meta_schema() {
  return object("The match this log records (the first record)",
                {{"home", string("home team config name (plays red)")},
                 {"away", string("away team config name (plays blue)")},
                 {"seed", integer("the match seed")},
                 {"half_s", number("half length, simulated seconds")},
                 {"camera", {{"type", "string"}, {"enum", {"blobs", "image"}}, {"description", "camera mode"}}}});
}

json truth_schema() {
  json robot = object("one robot's true state",
                      {{"id", integer("wire robot id: team * 3 + player - 1 (red 0..2, blue 3..5)")},
                       {"x_m", number("field frame x, metres (+x toward the yellow goal)")},
                       {"y_m", number("field frame y, metres")},
                       {"heading_rad", number("heading, radians counter-clockwise from +x, in (-pi, pi]")},
                       {"active", boolean("on the field (not removed by the referee)")},
                       {"answered", boolean("its command for this tick reached the world in time")}});
  return object("WorldTruth of one tick: the world's exact state",
                {{"tick", integer("lockstep tick (40 ms of simulated time)")},
                 {"sim_time_s", number("simulated time, seconds")},
                 {"ball", xy("ball position [x_m, y_m], field frame, metres")},
                 {"ball_velocity", xy("ball velocity [vx, vy], metres per second")},
                 {"robots", array_of(std::move(robot), "every robot, by wire id")},
                 {"paused", boolean("the world is paused")},
                 {"state_hash", string("hash of the exact physics state, 16 hex digits")}});
}

json game_state_schema() {
  json team = object("one team's game state (red first)",
                     {{"name", string("team config name")},
                      {"score", integer("goals")},
                      {"attacks_yellow", boolean("the team attacks the yellow goal")},
                      {"penalized", array_of({{"type", "boolean"}}, "per player 1..3: penalized")},
                      {"active", array_of({{"type", "boolean"}}, "per player 1..3: on the field")}});
  json game =
      object("the referee's GameState",
             {{"tick", integer("tick the state was decided at")},
              {"revision", integer("GameState revision")},
              {"state",
               {{"type", "string"},
                {"enum", {"initial", "ready", "set", "playing", "finished"}},
                {"description", "play state"}}},
              {"half", integer("1 or 2")},
              {"half_remaining_s", number("game clock: simulated seconds left in the half")},
              {"kickoff_team", {{"type", "string"}, {"enum", {"red", "blue"}}, {"description", "team kicking off"}}},
              {"paused", boolean("the referee paused the game")},
              {"teams", array_of(std::move(team), "red, blue")}});
  return object("A GameState change (the clock counting down is not a change)", {{"game", std::move(game)}});
}

json event_schema() {
  return object("A referee event", {{"tick", integer("tick of the decision")},
                                    {"type", string("kickoff, goal, half_time, second_half, finished, penalized, ...")},
                                    {"detail", string("human-readable")},
                                    {"robots", array_of({{"type", "integer"}}, "wire ids of the robots involved")}});
}

json robot_status_schema() {
  json belief = object("the robot's own pose estimate, field frame",
                       {{"x_m", number("metres")},
                        {"y_m", number("metres")},
                        {"heading_rad", number("radians counter-clockwise from +x")},
                        {"confidence", number("pose confidence, 0..1")}});
  return object("A robot's belief (RobotStatus): what its world model holds",
                {{"tick", integer("tick of the robot cycle that produced it")},
                 {"id", integer("wire robot id")},
                 {"belief", std::move(belief)},
                 {"ball_known", boolean("the robot has a ball estimate")},
                 {"ball", xy("estimated ball [x_m, y_m], field frame, metres")},
                 {"ball_confidence", number("ball confidence, 0..1")},
                 {"skill", string("the skill its behaviour runs")}});
}

}  // namespace

std::string record_schema_name(RecordKind kind) { return std::string("legged.matchlog.") + record_kind_name(kind); }

json record_schema(RecordKind kind) {
  json s;
  switch (kind) {
    case RecordKind::kMeta:
      s = meta_schema();
      break;
    case RecordKind::kTruth:
      s = truth_schema();
      break;
    case RecordKind::kGameState:
      s = game_state_schema();
      break;
    case RecordKind::kEvent:
      s = event_schema();
      break;
    case RecordKind::kRobotStatus:
      s = robot_status_schema();
      break;
  }
  s["$schema"] = "http://json-schema.org/draft-07/schema#";
  s["title"] = record_schema_name(kind);
  return s;
}

}  // namespace legged::matchlog
