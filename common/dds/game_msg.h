// GameState between the domain type and the IDL sample, both ways (the
// referee writes it, robots and the launcher read it).
#pragma once

#include "common/core/game_state.h"
#include "game.h"

namespace legged {

inline void to_msg(const GameState& g, legged::msg::GameState* m) {
  m->tick(static_cast<int32_t>(g.tick));
  m->revision(g.revision);
  m->state(static_cast<legged::msg::PlayState>(static_cast<int>(g.state)));
  m->half(static_cast<uint8_t>(g.half));
  m->half_remaining_s(g.half_remaining_s);
  m->kickoff_team(static_cast<uint8_t>(g.kickoff_team));
  m->paused(g.paused);
  m->last_control_seq(g.last_control_seq);
  for (int i = 0; i < 2; ++i) {
    const TeamGameState& t = g.teams[i];
    auto& mt = m->teams()[i];
    mt.name(t.name.substr(0, 32));
    mt.colour(static_cast<uint8_t>(i));
    mt.score(static_cast<uint16_t>(t.score));
    mt.attacks_yellow(t.attacks_yellow);
    for (int p = 0; p < 3; ++p) {
      mt.penalized()[p] = t.penalized[p];
      mt.penalty_remaining_s()[p] = static_cast<float>(t.penalty_remaining_s[p]);
      mt.active()[p] = t.active[p];
    }
  }
}

// False when the sample is malformed (unknown state or team index).
inline bool from_msg(const legged::msg::GameState& m, GameState* g) {
  const int state = static_cast<int>(m.state());
  if (state < 0 || state > static_cast<int>(PlayState::kFinished) || m.kickoff_team() > 1 ||
      (m.half() != 1 && m.half() != 2)) {
    return false;
  }
  g->tick = m.tick();
  g->revision = m.revision();
  g->state = static_cast<PlayState>(state);
  g->half = m.half();
  g->half_remaining_s = m.half_remaining_s();
  g->kickoff_team = static_cast<TeamColour>(m.kickoff_team());
  g->paused = m.paused();
  g->last_control_seq = m.last_control_seq();
  for (int i = 0; i < 2; ++i) {
    const auto& mt = m.teams()[i];
    TeamGameState& t = g->teams[i];
    t.name = mt.name();
    t.score = mt.score();
    t.attacks_yellow = mt.attacks_yellow();
    for (int p = 0; p < 3; ++p) {
      t.penalized[p] = mt.penalized()[p];
      t.penalty_remaining_s[p] = mt.penalty_remaining_s()[p];
      t.active[p] = mt.active()[p];
    }
  }
  return true;
}

}  // namespace legged
