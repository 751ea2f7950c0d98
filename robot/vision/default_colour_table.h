// Where the robot finds its colour table when no --colour-table is given.
//
// PROVIDES: default_colour_table_path(): $LEGGED_COLOUR_TABLE if set and
//           not empty, else the table the build made (tools/CMakeLists.txt:
//           <build dir>/colour/default.lct, compiled in like the configs'
//           source path); load_colour_table(path): the table, or an error
//           that names the path and says how to get a table.
#pragma once

#include <memory>
#include <string>

#include "common/core/status.h"
#include "robot/vision/colour_table.h"

namespace legged::robot::vision {

std::string default_colour_table_path();

Expected<std::shared_ptr<const ColourTable>> load_colour_table(const std::string& path);

}  // namespace legged::robot::vision
