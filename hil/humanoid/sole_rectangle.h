#pragma once
// A sole's support rectangle from the robot file: the generator's balance window
// (control/humanoid/sole_support.h) needs it, and only the URDF's <collision> boxes say it.
#include <string>

#include "control/humanoid/generator_model.h"
#include "control/rbd/model.h"

namespace moth::hil {

// The xy extent, in the sole frame, of the collision boxes on the sole's body whose bottom
// face lies in the sole plane (within 1 mm). Throws std::runtime_error naming the file and
// the frame when there is none. Configure time.
control::humanoid::SoleRectangle sole_rectangle(const control::rbd::Model& model,
                                                const std::string& urdf_path,
                                                const std::string& sole_frame);

}  // namespace moth::hil
