// The field: dimensions, goals, beacons and border, loaded from
// configs/field.yaml (DESIGN section 8). Field frame: origin at the centre
// spot, +x toward the yellow goal, +y left facing +x. Units: metres.
//
// FieldDef carries the configurable numbers with the design's defaults;
// FieldModel derives the geometry everyone needs from it (beacon positions
// and colours, the border polygon, goal and penalty boxes).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/core/colour_class.h"
#include "common/core/geometry.h"
#include "common/core/status.h"

namespace legged {

struct FieldDef {
  double length_m = 3.0;             // goal line to goal line
  double width_m = 2.0;              // side wall to side wall
  double corner_bevel_m = 0.15;      // the angled border cuts each corner by this much along both walls
  double wall_height_m = 0.10;
  double goal_width_m = 0.6;         // mouth, post to post
  double goal_height_m = 0.3;
  double goal_depth_m = 0.25;        // behind the goal line
  double penalty_depth_m = 0.65;     // in front of each goal
  double penalty_width_m = 1.0;
  double beacon_diameter_m = 0.10;
  double beacon_band_m = 0.10;       // each of the two coloured bands
  double beacon_base_m = 0.20;       // white base below the bands
  double beacon_outside_m = 0.10;    // beacon centre beyond the border
  double ball_diameter_m = 0.085;
  double side_band_m = 0.30;         // behaviour regions: band along each side wall
  // Beacons on the +y side have pink on top; on the -y side pink is below.
  bool pink_on_top_at_positive_y = true;
};

struct Beacon {
  std::string name;          // e.g. "pink-yellow" (top colour first)
  Vec2 position_m;
  ColourClass top;
  ColourClass bottom;
};

enum class GoalColour { kYellow, kBlue };

class FieldModel {
 public:
  explicit FieldModel(FieldDef def = FieldDef());

  // Loads and validates configs/field.yaml; errors name file, line and key.
  static Expected<FieldModel> load(const std::string& path);

  const FieldDef& def() const { return def_; }
  double half_length_m() const { return def_.length_m / 2; }
  double half_width_m() const { return def_.width_m / 2; }

  const std::array<Beacon, 6>& beacons() const { return beacons_; }
  // The border polygon (counter-clockwise), goal mouths left open.
  const std::vector<Vec2>& border_m() const { return border_; }
  // Centre of a goal mouth on its goal line.
  Vec2 goal_centre_m(GoalColour g) const {
    return {g == GoalColour::kYellow ? half_length_m() : -half_length_m(), 0.0};
  }
  bool inside_field(const Vec2& p) const;
  // Whether the ball centre lies inside the goal box behind the line.
  bool in_goal(const Vec2& ball, GoalColour g) const;
  // The penalty region in front of a goal.
  bool in_penalty_region(const Vec2& p, GoalColour g) const;

 private:
  FieldDef def_;
  std::array<Beacon, 6> beacons_;
  std::vector<Vec2> border_;
};

}  // namespace legged
