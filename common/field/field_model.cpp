#include "common/field/field_model.h"

#include <cmath>

#include "common/config/config_reader.h"

namespace legged {

FieldModel::FieldModel(FieldDef def) : def_(def) {
  const double hx = half_length_m(), hy = half_width_m();
  const double out = def_.beacon_outside_m;
  const double bx = hx + out * 0.5, by = hy + out;
  auto make = [&](const char* other_name, ColourClass other, double x, double y) {
    const bool pink_top = (y > 0) == def_.pink_on_top_at_positive_y;
    Beacon b;
    b.position_m = {x, y};
    b.top = pink_top ? ColourClass::kPink : other;
    b.bottom = pink_top ? other : ColourClass::kPink;
    b.name = pink_top ? std::string("pink-") + other_name : std::string(other_name) + "-pink";
    return b;
  };
  beacons_ = {make("yellow", ColourClass::kYellow, bx, by),   make("yellow", ColourClass::kYellow, bx, -by),
              make("green", ColourClass::kGreen, 0.0, by),     make("green", ColourClass::kGreen, 0.0, -by),
              make("blue", ColourClass::kBlue, -bx, by),       make("blue", ColourClass::kBlue, -bx, -by)};

  // Counter-clockwise from the yellow goal's left post, with bevelled
  // corners; the two goal mouths are the edges between the posts.
  const double c = def_.corner_bevel_m, gw = def_.goal_width_m / 2;
  border_ = {{hx, gw},   {hx, hy - c},   {hx - c, hy},   {-hx + c, hy}, {-hx, hy - c}, {-hx, gw},
             {-hx, -gw}, {-hx, -hy + c}, {-hx + c, -hy}, {hx - c, -hy}, {hx, -hy + c}, {hx, -gw}};
}

bool FieldModel::inside_field(const Vec2& p) const {
  const double hx = half_length_m(), hy = half_width_m(), c = def_.corner_bevel_m;
  if (std::abs(p.x) > hx || std::abs(p.y) > hy) return false;
  return (hx - std::abs(p.x)) + (hy - std::abs(p.y)) >= c;
}

bool FieldModel::in_goal(const Vec2& ball, GoalColour g) const {
  const double hx = half_length_m();
  const bool beyond = g == GoalColour::kYellow ? ball.x > hx : ball.x < -hx;
  return beyond && std::abs(ball.x) <= hx + def_.goal_depth_m && std::abs(ball.y) <= def_.goal_width_m / 2;
}

bool FieldModel::in_penalty_region(const Vec2& p, GoalColour g) const {
  const double hx = half_length_m();
  const double depth = g == GoalColour::kYellow ? hx - p.x : p.x + hx;
  return depth >= 0 && depth <= def_.penalty_depth_m && std::abs(p.y) <= def_.penalty_width_m / 2;
}

Expected<FieldModel> FieldModel::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  FieldDef d;
  ConfigMap m = file->root();
  m.optional("length_m", &d.length_m, Range{1.0, 20.0})
      .optional("width_m", &d.width_m, Range{0.5, 20.0})
      .optional("corner_bevel_m", &d.corner_bevel_m, Range{0.0, 1.0})
      .optional("wall_height_m", &d.wall_height_m, Range{0.01, 1.0})
      .optional("goal_width_m", &d.goal_width_m, Range{0.1, 5.0})
      .optional("goal_height_m", &d.goal_height_m, Range{0.05, 2.0})
      .optional("goal_depth_m", &d.goal_depth_m, Range{0.05, 2.0})
      .optional("penalty_depth_m", &d.penalty_depth_m, Range{0.05, 5.0})
      .optional("penalty_width_m", &d.penalty_width_m, Range{0.1, 10.0})
      .optional("beacon_diameter_m", &d.beacon_diameter_m, Range{0.01, 1.0})
      .optional("beacon_band_m", &d.beacon_band_m, Range{0.01, 1.0})
      .optional("beacon_base_m", &d.beacon_base_m, Range{0.0, 2.0})
      .optional("beacon_outside_m", &d.beacon_outside_m, Range{0.0, 1.0})
      .optional("ball_diameter_m", &d.ball_diameter_m, Range{0.01, 0.5})
      .optional("side_band_m", &d.side_band_m, Range{0.0, 2.0})
      .optional("pink_on_top_at_positive_y", &d.pink_on_top_at_positive_y);
  if (d.goal_width_m >= d.width_m - 2 * d.corner_bevel_m) {
    m.fail("goal_width_m", "goal mouth must be narrower than the end wall between the bevelled corners");
  }
  if (d.penalty_width_m > d.width_m) m.fail("penalty_width_m", "wider than the field");
  Status s = m.finish();
  if (!s.ok()) return s;
  return FieldModel(d);
}

}  // namespace legged
