// Random but plausible camera views for labelled frame sets: robots standing
// on the field, a ball on the carpet, the viewer's head pointed at the ball,
// at the horizon or anywhere in its range.
//
// REQUIRES: the field and robot model, a seeded RngStream.
// PROVIDES: a Scene, the viewer's wire id and the camera's angular speed
//           (uniform in [0, max_angular_speed_radps]).
// Deterministic for the stream's seed.
#pragma once

#include "common/config/robot_model.h"
#include "common/core/rng.h"
#include "common/field/field_model.h"
#include "worldsim/camera/blob_camera.h"

namespace legged::tools {

struct SampledView {
  worldsim::Scene scene;
  int viewer = 0;
  double angular_speed_radps = 0.0;
};

SampledView sample_view(const FieldModel& field, const RobotModel& model, RngStream* rng,
                        double max_angular_speed_radps = 0.0);

}  // namespace legged::tools
