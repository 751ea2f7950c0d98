#include "worldsim/physics/world.h"

#include "common/core/rng.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "common/core/hash.h"
#include "common/field/kickoff.h"
#include "worldsim/physics/field_bodies.h"
#include "worldsim/physics/leg_locomotion.h"

namespace legged::worldsim {

namespace {

constexpr double kSubstepSeconds = kTickS / kSubstepsPerTick;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x), static_cast<float>(v.y)); }
Vec2 from_b2(const b2Vec2& v) { return {v.x, v.y}; }

double clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

// Moves current toward target by at most max_step.
double slew(double current, double target, double max_step) {
  return current + clamp(target - current, -max_step, max_step);
}

FixtureTag tag_of(b2Fixture* f) { return static_cast<FixtureTag>(f->GetUserData().pointer); }

// Picks the restitution of each contact pair from PhysicsDef (Box2D's own
// mixing rule, the maximum of both fixtures, cannot express "the ball
// bounces off walls but the goal net swallows it").
class ContactRules : public b2ContactListener {
 public:
  explicit ContactRules(const PhysicsDef& p) : physics_(p) {}
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    const FixtureTag a = tag_of(contact->GetFixtureA()), b = tag_of(contact->GetFixtureB());
    const bool ball = a == FixtureTag::kBall || b == FixtureTag::kBall;
    const FixtureTag other = a == FixtureTag::kBall ? b : a;
    float r;
    if (ball) {
      r = static_cast<float>(other == FixtureTag::kGoalWall ? physics_.goal_restitution : physics_.ball_restitution);
    } else {
      r = static_cast<float>(physics_.robot_restitution);
    }
    contact->SetRestitution(r);
  }

 private:
  const PhysicsDef& physics_;
};

}  // namespace

Pose2D default_start_pose(const FieldModel& field, RobotId id) {
  const bool red = id.team == TeamColour::kRed;
  return kickoff_pose(field, id, /*attacks_yellow=*/red, /*kicking_off=*/red);
}

Pose2D parking_pose(const FieldModel& field, int wire_id) {
  return {-0.75 + 0.3 * wire_id, field.half_width_m() + 1.0, 0.0};
}

struct World::Impl {
  explicit Impl(const WorldDef& d)
      : def(d),
        rules(def.physics),
        b2(b2Vec2(0.0f, 0.0f)),
        rng(d.seed, RngEntity::kWorld),
        kick_rng(d.seed, RngEntity::kWorld, kKickStreamOffset) {
    LegDriveDef legs_def;
    legs_def.joint_max_speed_radps = deg_to_rad(def.physics.leg_joint_max_speed_dps);
    legs_def.ground_tolerance_mm = def.physics.leg_ground_tolerance_mm;
    legs.fill(LegDrive(legs_def));
  }

  WorldDef def;
  ContactRules rules;
  b2World b2;
  b2Body* ball_body = nullptr;
  std::array<b2Body*, kMaxRobots> robot_bodies{};
  BallState ball;
  std::array<RobotState, kMaxRobots> robots;
  int64_t tick = 0;
  bool paused = false;
  RngStream rng;  // walk slip
  RngStream kick_rng;  // kick success and direction
  std::array<LegDrive, kMaxRobots> legs;
  std::array<std::array<double, 12>, kMaxRobots> last_leg_target{};
  std::array<bool, kMaxRobots> has_last_leg_target{};

  void build();
  struct SlipFactors {
    double speed = 1.0;
    double turn = 1.0;
  };
  SlipFactors draw_slip();
  void walk_on_legs(int i, const RobotCommand& cmd, const SlipFactors& slip, int frame);
  void maybe_kick(int i, const RobotCommand& cmd, int frame);
  void push_ball_by_legs(int i, const LegJoints& joints_before);
  RobotCommand with_slip(const RobotCommand& cmd, const SlipFactors& slip);
  void drive_robot(int i, const RobotCommand& cmd);
  void move_head(int i, const RobotCommand& cmd);
  void roll_ball();
  void refresh();
};

// Legs slip on the carpet: the body achieves the commanded walk only up to
// a random factor, so odometry drifts as the seed says it does (5.1).
World::Impl::SlipFactors World::Impl::draw_slip() {
  SlipFactors f;
  f.speed = std::max(0.0, 1.0 + rng.normal(0.0, def.physics.walk_speed_noise_fraction));
  f.turn = std::max(0.0, 1.0 + rng.normal(0.0, def.physics.walk_turn_noise_fraction));
  return f;
}

RobotCommand World::Impl::with_slip(const RobotCommand& cmd, const SlipFactors& slip) {
  RobotCommand c = cmd;
  c.forward_mps *= slip.speed;
  c.left_mps *= slip.speed;
  c.turn_radps *= slip.turn;
  return c;
}

void World::Impl::build() {
  b2.SetAllowSleeping(false);
  b2.SetContactListener(&rules);
  StaticFieldMaterial material;
  material.wall_friction = static_cast<float>(def.physics.wall_friction);
  material.wall_restitution = static_cast<float>(def.physics.ball_restitution);
  add_field_bodies(&b2, def.field, material);

  {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.bullet = true;
    bd.linearDamping = static_cast<float>(def.physics.ball_linear_damping);
    bd.angularDamping = 5.0f;  // top-down: spin from wall friction should die out
    bd.position.Set(0.0f, 0.0f);
    ball_body = b2.CreateBody(&bd);
    const double r = def.field.def().ball_diameter_m / 2;
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(r);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(def.physics.ball_mass_kg / (kPi * r * r));
    fd.friction = static_cast<float>(def.physics.ball_friction);
    fd.restitution = static_cast<float>(def.physics.ball_restitution);
    fd.restitutionThreshold = static_cast<float>(def.physics.ball_restitution_threshold_mps);
    fd.userData.pointer = static_cast<uintptr_t>(FixtureTag::kBall);
    ball_body->CreateFixture(&fd);
  }

  const BodyDef& body = def.robot.body;
  for (int i = 0; i < kMaxRobots; ++i) {
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(i));
    const Pose2D start = default_start_pose(def.field, id);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2(start.position());
    bd.angle = static_cast<float>(start.heading_rad);
    robot_bodies[i] = b2.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(body.length_m / 2), static_cast<float>(body.width_m / 2));
    b2FixtureDef fd;
    fd.shape = &box;
    fd.density = static_cast<float>(body.mass_kg / (body.length_m * body.width_m));
    fd.friction = static_cast<float>(def.physics.robot_friction);
    fd.restitution = static_cast<float>(def.physics.robot_restitution);
    fd.userData.pointer = static_cast<uintptr_t>(FixtureTag::kRobot);
    robot_bodies[i]->CreateFixture(&fd);
    robots[i].id = id;
  }
  refresh();
}

void World::Impl::drive_robot(int i, const RobotCommand& cmd) {
  b2Body* b = robot_bodies[i];
  const WalkLimitsDef& walk = def.robot.walk;
  double fwd = 0, left = 0, turn = 0;
  if (cmd.present) {
    fwd = clamp(cmd.forward_mps, -walk.max_forward_mps, walk.max_forward_mps);
    left = clamp(cmd.left_mps, -walk.max_left_mps, walk.max_left_mps);
    turn = clamp(cmd.turn_radps, -walk.max_turn_radps, walk.max_turn_radps);
  }
  const double heading = b->GetAngle();
  const Vec2 want = Vec2{fwd, left}.rotated(heading);
  // First-order approach to the commanded velocity; Box2D's contact solver
  // then removes whatever part of it pushes into a wall or another body.
  const double k = std::min(1.0, def.physics.robot_speed_gain * kSubstepSeconds);
  const Vec2 v = from_b2(b->GetLinearVelocity());
  const Vec2 nv = v + (want - v) * k;
  const double w = b->GetAngularVelocity();
  b->SetLinearVelocity(to_b2(nv));
  b->SetAngularVelocity(static_cast<float>(w + (turn - w) * k));
}

// The legs' motion of one frame, scaled by the tick's random slip factors
// (the same draws with_slip() makes) and less the mean leg slip, set as the
// body's velocity for the substep; Box2D then resolves the contacts.
void World::Impl::walk_on_legs(int i, const RobotCommand& cmd, const SlipFactors& slip, int frame) {
  b2Body* b = robot_bodies[i];
  PlanarMotion m;
  if (cmd.present && cmd.has_leg_frames) {
    m = legs[i].frame(cmd.leg_frames[frame]);
  } else {
    legs[i].reset();
  }
  const double keep = std::max(0.0, 1.0 - def.physics.leg_slip_fraction);
  const double lin = keep * slip.speed, ang = keep * slip.turn;
  const Vec2 v = Vec2{m.dx_m, m.dy_m}.rotated(b->GetAngle()) * (lin / kSubstepSeconds);
  b->SetLinearVelocity(to_b2(v));
  b->SetAngularVelocity(static_cast<float>(m.dheading_rad * ang / kSubstepSeconds));
}

void World::Impl::maybe_kick(int i, const RobotCommand& cmd, int frame) {
  if (!cmd.present || !cmd.has_leg_frames) {
    has_last_leg_target[i] = false;
    return;
  }
  const auto& target = cmd.leg_frames[frame];
  const double front_a2 = 0.5 * (target[1] + target[4]);
  const bool strike = has_last_leg_target[i] &&
                      0.5 * (last_leg_target[i][1] + last_leg_target[i][4]) - front_a2 > def.physics.kick_trigger_drop_rad;
  last_leg_target[i] = target;
  has_last_leg_target[i] = true;
  if (!strike) return;
  const PhysicsDef& p = def.physics;
  b2Body* b = robot_bodies[i];
  const double heading = b->GetAngle();
  const Vec2 rel = (from_b2(ball_body->GetPosition()) - from_b2(b->GetPosition())).rotated(-heading);
  const double front = def.robot.body.length_m / 2;
  if (rel.x < front || rel.x > front + p.kick_zone_depth_m || std::abs(rel.y) > p.kick_zone_half_width_m) return;
  if (!kick_rng.bernoulli(p.kick_success_probability)) {
    ++robots[i].failed_kicks;
    return;
  }
  const double dir = heading + kick_rng.normal(0.0, p.kick_direction_sd_rad);
  ball_body->SetLinearVelocity(to_b2(Vec2{p.kick_speed_mps, 0.0}.rotated(dir)));
  ++robots[i].kicks;
}

void World::Impl::push_ball_by_legs(int i, const LegJoints& joints_before) {
  const PhysicsDef& p = def.physics;
  b2Body* b = robot_bodies[i];
  const Pose2D body{b->GetPosition().x, b->GetPosition().y, b->GetAngle()};
  const Vec2 ball_v = from_b2(ball_body->GetLinearVelocity());
  const BallPush push = push_ball(joints_before, legs[i].joints(), body, from_b2(b->GetLinearVelocity()),
                                  from_b2(ball_body->GetPosition()), ball_v, def.field.def().ball_diameter_m / 2.0,
                                  kSubstepSeconds, p.leg_ball_contact);
  if (push.delta_v_mps.x == 0.0 && push.delta_v_mps.y == 0.0) return;
  const Vec2 v = ball_v + push.delta_v_mps;
  ball_body->SetLinearVelocity(to_b2(v));
  if (ball_v.norm() < p.kick_count_speed_mps && v.norm() >= p.kick_count_speed_mps) ++robots[i].kicks;
}

void World::Impl::move_head(int i, const RobotCommand& cmd) {
  RobotState& r = robots[i];
  const HeadDef& head = def.robot.head;
  const double step = head.max_speed_radps * kSubstepSeconds;
  if (!cmd.present) return;  // a silent robot's head holds still
  const double tilt = clamp(cmd.head_tilt_rad, head.tilt_min_rad, head.tilt_max_rad);
  const double pan = clamp(cmd.head_pan_rad, head.pan_min_rad, head.pan_max_rad);
  r.head_tilt_rad = clamp(slew(r.head_tilt_rad, tilt, step), head.tilt_min_rad, head.tilt_max_rad);
  r.head_pan_rad = clamp(slew(r.head_pan_rad, pan, step), head.pan_min_rad, head.pan_max_rad);
  r.mouth_rad = slew(r.mouth_rad, cmd.mouth_rad, step);
}

void World::Impl::roll_ball() {
  const Vec2 v = from_b2(ball_body->GetLinearVelocity());
  const double speed = v.norm();
  const double dv = def.physics.ball_rolling_decel_mps2 * kSubstepSeconds;
  if (speed <= dv) {
    ball_body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  } else {
    ball_body->SetLinearVelocity(to_b2(v * ((speed - dv) / speed)));
  }
}

void World::Impl::refresh() {
  ball.position_m = from_b2(ball_body->GetPosition());
  ball.velocity_mps = from_b2(ball_body->GetLinearVelocity());
  for (int i = 0; i < kMaxRobots; ++i) {
    b2Body* b = robot_bodies[i];
    RobotState& r = robots[i];
    r.pose = {b->GetPosition().x, b->GetPosition().y, normalize_angle_rad(b->GetAngle())};
    r.velocity_mps = from_b2(b->GetLinearVelocity());
    r.omega_radps = b->GetAngularVelocity();
    r.leg_rad = legs[i].joints();
  }
}

World::World(const WorldDef& def) : impl_(std::make_unique<Impl>(def)) { impl_->build(); }
World::~World() = default;

void World::place_robot(int wire_id, const Pose2D& pose) {
  b2Body* b = impl_->robot_bodies.at(static_cast<size_t>(wire_id));
  b->SetTransform(to_b2(pose.position()), static_cast<float>(normalize_angle_rad(pose.heading_rad)));
  b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  b->SetAngularVelocity(0.0f);
  impl_->refresh();
}

void World::place_ball(const Vec2& position_m) {
  impl_->ball_body->SetTransform(to_b2(position_m), 0.0f);
  impl_->ball_body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  impl_->ball_body->SetAngularVelocity(0.0f);
  impl_->refresh();
}

void World::set_ball_velocity(const Vec2& velocity_mps) {
  impl_->ball_body->SetLinearVelocity(to_b2(velocity_mps));
  impl_->refresh();
}

void World::set_active(int wire_id, bool active) {
  RobotState& r = impl_->robots.at(static_cast<size_t>(wire_id));
  if (r.active == active) return;
  r.active = active;
  b2Body* b = impl_->robot_bodies[static_cast<size_t>(wire_id)];
  if (!active) {
    place_robot(wire_id, parking_pose(impl_->def.field, wire_id));
    b->SetEnabled(false);
  } else {
    b->SetEnabled(true);
  }
  impl_->refresh();
}

void World::set_paused(bool paused) { impl_->paused = paused; }

void World::step(const std::array<RobotCommand, kMaxRobots>& commands) {
  Impl& w = *impl_;
  ++w.tick;
  for (int i = 0; i < kMaxRobots; ++i) w.robots[i].answered = commands[i].present;
  if (w.paused) return;
  // One slip draw per robot per tick, in wire-id order, so the sequence of
  // draws never depends on anything but the commands.
  std::array<Impl::SlipFactors, kMaxRobots> slip;
  std::array<RobotCommand, kMaxRobots> slipped;
  for (int i = 0; i < kMaxRobots; ++i) {
    slip[i] = w.draw_slip();
    slipped[i] = w.with_slip(commands[i], slip[i]);
  }
  const bool legs = w.def.physics.legs_move_bodies;
  const bool contact_kick = w.def.physics.kick_model == KickModel::kLegContact;
  for (int s = 0; s < kSubstepsPerTick; ++s) {
    for (int i = 0; i < kMaxRobots; ++i) {
      if (!w.robots[i].active) continue;
      if (legs && contact_kick) {
        const LegJoints before = w.legs[i].joints();
        w.walk_on_legs(i, commands[i], slip[i], s);
        w.push_ball_by_legs(i, before);
      } else if (legs) {
        w.walk_on_legs(i, commands[i], slip[i], s);
      } else {
        w.drive_robot(i, slipped[i]);
        if (commands[i].present && commands[i].has_leg_frames) w.legs[i].track(commands[i].leg_frames[s]);
      }
      w.move_head(i, commands[i]);
      if (!contact_kick) w.maybe_kick(i, commands[i], s);
    }
    w.roll_ball();
    w.b2.Step(static_cast<float>(kSubstepSeconds), kVelocityIterations, kPositionIterations);
  }
  // Keep body angles small so float precision does not decay over a match.
  for (b2Body* b : w.robot_bodies) {
    const float a = b->GetAngle();
    if (std::abs(a) > 2 * kPi) {
      b->SetTransform(b->GetPosition(), static_cast<float>(normalize_angle_rad(a)));
    }
  }
  w.refresh();
}

int64_t World::tick() const { return impl_->tick; }
double World::sim_time_s() const { return static_cast<double>(impl_->tick) * kTickS; }
bool World::paused() const { return impl_->paused; }
const BallState& World::ball() const { return impl_->ball; }
const RobotState& World::robot(int wire_id) const { return impl_->robots.at(static_cast<size_t>(wire_id)); }
const WorldDef& World::def() const { return impl_->def; }

std::optional<GoalColour> World::ball_in_goal() const {
  const FieldModel& f = impl_->def.field;
  for (GoalColour g : {GoalColour::kYellow, GoalColour::kBlue}) {
    if (f.in_goal(impl_->ball.position_m, g)) return g;
  }
  return std::nullopt;
}

uint64_t World::state_hash() const {
  Fnv1a64 h;
  h.add(impl_->tick);
  h.add(impl_->ball.position_m.x);
  h.add(impl_->ball.position_m.y);
  h.add(impl_->ball.velocity_mps.x);
  h.add(impl_->ball.velocity_mps.y);
  for (const RobotState& r : impl_->robots) {
    h.add(static_cast<uint64_t>(r.id.wire()));
    h.add(r.pose.x_m);
    h.add(r.pose.y_m);
    h.add(r.pose.heading_rad);
    h.add(r.velocity_mps.x);
    h.add(r.velocity_mps.y);
    h.add(r.omega_radps);
    h.add(r.head_tilt_rad);
    h.add(r.head_pan_rad);
    h.add(r.mouth_rad);
    h.add(static_cast<uint64_t>(r.active));
  }
  return h.value();
}

}  // namespace legged::worldsim
