// What the cameras see of the world this tick: the ball and every robot's
// body pose and head angles, as a Scene for BlobCamera and ImageCamera.
#pragma once

#include "worldsim/camera/blob_camera.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {

Scene scene_of(const World& world);

}  // namespace legged::worldsim
