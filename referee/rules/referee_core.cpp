#include "referee/rules/referee_core.h"

#include <utility>

#include "common/field/kickoff.h"

namespace legged::referee {

namespace {

// Everything a reader of GameState could notice, tick and revision aside.
bool same_game(const GameState& a, const GameState& b) {
  if (a.state != b.state || a.half != b.half || a.half_remaining_s != b.half_remaining_s ||
      a.kickoff_team != b.kickoff_team || a.paused != b.paused || a.last_control_seq != b.last_control_seq) {
    return false;
  }
  for (int t = 0; t < 2; ++t) {
    const TeamGameState& x = a.teams[t];
    const TeamGameState& y = b.teams[t];
    if (x.name != y.name || x.score != y.score || x.attacks_yellow != y.attacks_yellow || x.penalized != y.penalized ||
        x.penalty_remaining_s != y.penalty_remaining_s || x.active != y.active) {
      return false;
    }
  }
  return true;
}

// The team that scores when the ball is inside goal g: the one attacking it.
TeamColour scorer_for(const GameState& s, GoalColour g) {
  const bool yellow = g == GoalColour::kYellow;
  return s.team(TeamColour::kRed).attacks_yellow == yellow ? TeamColour::kRed : TeamColour::kBlue;
}

}  // namespace

RefereeCore::RefereeCore(const RulesDef& rules, const FieldModel& field, std::string home_team, std::string away_team)
    : rules_(rules),
      field_(field),
      ready_ticks_(ticks_for_s(rules.ready_s)),
      set_ticks_(ticks_for_s(rules.set_s)),
      half_ticks_(ticks_for_s(rules.half_s)),
      half_time_ticks_(ticks_for_s(rules.half_time_s)),
      celebration_ticks_(ticks_for_s(rules.goal_celebration_s)),
      stuck_ball_ticks_(ticks_for_s(rules.stuck_ball_s)),
      penalty_ticks_(ticks_for_s(rules.penalty_s)),
      locked_ticks_(ticks_for_s(rules.locked_s)) {
  region_entry_tick_.fill(-1);
  state_.teams[0].name = std::move(home_team);
  state_.teams[1].name = std::move(away_team);
  state_.teams[0].attacks_yellow = true;
  state_.teams[1].attacks_yellow = false;
  state_.kickoff_team = TeamColour::kRed;
  first_half_kickoff_ = TeamColour::kRed;
  half_remaining_ticks_ = half_ticks_;
  state_.half_remaining_s = static_cast<double>(half_remaining_ticks_) * kTickS;
}

RefereeStep RefereeCore::step(const TruthView& truth) { return step(truth, {}); }

RefereeStep RefereeCore::step(const TruthView& truth, const std::vector<RefereeOrder>& orders) {
  const GameState before = state_;
  RefereeStep out;
  tick_ = truth.tick;
  ball_m_ = truth.ball_m;
  state_.tick = truth.tick;
  ++ticks_stepped_;

  if (phase_ != Phase::kFinished) track_answers(truth, &out);
  // While paused (tick t-1 was paused in the world) nothing advances.
  if (phase_ != Phase::kFinished && !state_.paused) {
    // Steps already shown in the current phase, step t-1 included: a phase
    // of n ticks is left at the step where this reaches n.
    ++phase_ticks_;
    switch (phase_) {
      case Phase::kInitial:
        if (rules_.auto_start || start_requested_) enter_ready(&out);
        break;
      case Phase::kHalfTimeBreak:
        if (phase_ticks_ >= half_time_ticks_) {
          emit(&out, RefereeEventType::kSecondHalf, "second half", {}, std::nullopt);
          enter_ready(&out);
        }
        break;
      case Phase::kReady:
        if (phase_ticks_ >= ready_ticks_) enter(Phase::kSet, &out);
        break;
      case Phase::kSet:
        if (phase_ticks_ >= set_ticks_) enter(Phase::kPlaying, &out);
        break;
      case Phase::kGoalCelebration:
        if (phase_ticks_ >= celebration_ticks_) enter_ready(&out);
        break;
      case Phase::kPlaying: {
        // Step t-1 was played: the ball may have entered a goal during it.
        --half_remaining_ticks_;
        count_down_penalties(&out);
        if (truth.ball_in_goal) {
          const GoalColour g = *truth.ball_in_goal;
          score(scorer_for(state_, g), std::string("in the ") + (g == GoalColour::kYellow ? "yellow" : "blue") + " goal",
                &out);
          if (half_remaining_ticks_ > 0) enter(Phase::kGoalCelebration, &out);
        }
        if (half_remaining_ticks_ <= 0) {
          end_half(&out);
        } else if (phase_ == Phase::kPlaying) {
          run_fouls(truth, &out);
        }
        break;
      }
      case Phase::kFinished:
        break;
    }
  }
  for (const RefereeOrder& order : orders) {
    if (auto it = answered_ids_.find(order.command_id); it != answered_ids_.end()) {
      out.answers.push_back(answers_[it->second]);  // a resend: the original answer, applied once
      continue;
    }
    OrderAnswer a = apply(order, &out);
    a.command_id = order.command_id;
    a.verb = order.verb;
    a.tick = tick_;
    if (!order.command_id.empty()) answered_ids_[order.command_id] = answers_.size();
    answers_.push_back(a);
    out.answers.push_back(std::move(a));
  }
  if (clock_running()) ++playing_ticks_;
  for (int wire = 0; wire < kMaxRobots; ++wire) {
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
    state_.team(id.team).penalty_remaining_s[id.player - 1] = static_cast<double>(penalty_ticks_left_[wire]) * kTickS;
  }

  state_.half_remaining_s = static_cast<double>(half_remaining_ticks_) * kTickS;
  if (!same_game(before, state_)) ++state_.revision;
  out.state = state_;
  return out;
}

void RefereeCore::enter(Phase phase, RefereeStep* out) {
  phase_ = phase;
  phase_ticks_ = 0;
  switch (phase) {
    case Phase::kInitial:
    case Phase::kHalfTimeBreak:
      state_.state = PlayState::kInitial;
      if (phase == Phase::kHalfTimeBreak && half_time_ticks_ == 0) {
        emit(out, RefereeEventType::kSecondHalf, "second half", {}, std::nullopt);
        enter_ready(out);
      }
      break;
    case Phase::kReady:
      state_.state = PlayState::kReady;
      if (ready_ticks_ == 0) enter(Phase::kSet, out);
      break;
    case Phase::kSet:
      state_.state = PlayState::kSet;
      if (set_ticks_ == 0) enter(Phase::kPlaying, out);
      break;
    case Phase::kPlaying:
      state_.state = PlayState::kPlaying;
      reset_fouls();
      break;
    case Phase::kGoalCelebration:
      state_.state = PlayState::kPlaying;
      if (celebration_ticks_ == 0) enter_ready(out);
      break;
    case Phase::kFinished:
      state_.state = PlayState::kFinished;
      break;
  }
}

void RefereeCore::enter_ready(RefereeStep* out) {
  const TeamColour kicking = state_.kickoff_team;
  for (int wire = 0; wire < kMaxRobots; ++wire) {
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
    if (penalized(wire) || lost_[wire]) continue;  // stays off the field until it returns
    ControlRequest c;
    c.kind = ControlKind::kPlaceRobot;
    c.robot_wire_id = wire;
    c.pose = kickoff_pose(field_, id, state_.team(id.team).attacks_yellow, id.team == kicking);
    control(out, c);
  }
  ControlRequest ball;
  ball.kind = ControlKind::kPlaceBall;
  ball.pose = Pose2D{0.0, 0.0, 0.0};
  control(out, ball);
  emit(out, RefereeEventType::kKickoff,
       std::string(team_colour_name(kicking)) + " (" + state_.team(kicking).name + ") kicks off, half " +
           std::to_string(state_.half),
       {}, kicking);
  enter(Phase::kReady, out);
}

void RefereeCore::end_half(RefereeStep* out) {
  half_remaining_ticks_ = 0;
  const std::string score = std::to_string(state_.teams[0].score) + "-" + std::to_string(state_.teams[1].score);
  if (state_.half == 1) {
    emit(out, RefereeEventType::kHalfTime, "half time: " + score, {}, std::nullopt);
    state_.half = 2;
    if (rules_.switch_ends_at_half) {
      for (TeamGameState& t : state_.teams) t.attacks_yellow = !t.attacks_yellow;
    }
    state_.kickoff_team = other_team(first_half_kickoff_);
    half_remaining_ticks_ = half_ticks_;
    enter(Phase::kHalfTimeBreak, out);
    return;
  }
  finish(out);
}

void RefereeCore::finish(RefereeStep* out) {
  const std::string score = std::to_string(state_.teams[0].score) + "-" + std::to_string(state_.teams[1].score);
  emit(out, RefereeEventType::kFinished, "full time: " + score, {}, std::nullopt);
  enter(Phase::kFinished, out);
  if (!end_sent_) {
    ControlRequest end;
    end.kind = ControlKind::kEnd;
    control(out, end);
    end_sent_ = true;
  }
}

void RefereeCore::score(TeamColour scorer, const std::string& how, RefereeStep* out) {
  TeamGameState& team = state_.team(scorer);
  ++team.score;
  state_.kickoff_team = other_team(scorer);
  const std::string detail = std::string(team_colour_name(scorer)) + " (" + team.name + ") scores " + how + ": " +
                             std::to_string(state_.teams[0].score) + "-" + std::to_string(state_.teams[1].score);
  emit(out, RefereeEventType::kGoal, detail, {}, scorer);
}

void RefereeCore::track_answers(const TruthView& truth, RefereeStep* out) {
  for (int wire = 0; wire < kMaxRobots; ++wire) {
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
    bool& active = state_.team(id.team).active[id.player - 1];
    if (truth.robots[wire].answered) {
      missed_[wire] = 0;
      if (lost_[wire] && tick_ > lost_at_tick_[wire]) {
        lost_[wire] = false;
        active = true;
        if (penalized(wire)) {
          emit(out, RefereeEventType::kRobotReturned, id.name() + " answers again after its restart; it stays off until its penalty ends",
               {wire}, id.team);
        } else {
          put_back(wire, out);
          emit(out, RefereeEventType::kRobotReturned, id.name() + " answers again after its restart; it returns at the halfway line",
               {wire}, id.team);
        }
      } else if (!active && !lost_[wire]) {
        active = true;
        emit(out, RefereeEventType::kRobotActive, id.name() + " answers again", {wire}, id.team);
      }
    } else if (++missed_[wire] >= rules_.inactive_after_ticks && active && !lost_[wire]) {
      active = false;
      emit(out, RefereeEventType::kRobotInactive, id.name() + " missed " + std::to_string(missed_[wire]) + " ticks in a row", {wire},
           id.team);
    }
  }
}

void RefereeCore::emit(RefereeStep* out, RefereeEventType type, std::string detail, std::vector<int> robots,
                       std::optional<TeamColour> team) {
  GameEvent e;
  e.tick = tick_;
  e.type = type;
  e.detail = std::move(detail);
  e.robots = std::move(robots);
  e.team = team;
  out->events.push_back(e);
  events_.push_back(std::move(e));
}

void RefereeCore::control(RefereeStep* out, ControlRequest request) {
  ++state_.last_control_seq;
  out->controls.push_back(request);
}

}  // namespace legged::referee
