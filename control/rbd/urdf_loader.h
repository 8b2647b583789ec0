#pragma once
// URDF -> Model (configure time; allocates and throws).
//
// Read with urdfdom. Supported joints: revolute, continuous, prismatic, fixed; the root link
// becomes the free-flyer base. Fixed joints are merged: the child link's inertia is added to
// the parent body and the link stays as a named frame. Bodies and movable joints come in
// depth-first pre-order of the tree, siblings in the order urdfdom lists them (alphabetical by
// joint name), which is also the order of plant/ode's UrdfWorld. <mimic> is ignored (the joint
// is an independent DOF).
//
// A bad file gets a UrdfError naming the file, the line and the element: unreadable or
// malformed XML, a joint type that is unknown or unsupported (floating, planar), a closed loop
// (a link that is the child of two joints, or no root), a zero joint axis, an inverted position
// range, a mass that is negative or not finite, an inertia that is not positive definite, and
// a moving link (the root, or the child of a movable joint) that has no mass, neither its own
// <inertial> nor one on a link fixed to it. urdfdom's own complaints are passed on verbatim.
#include <stdexcept>
#include <string>

#include "control/rbd/model.h"

namespace moth::control::rbd {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] Model load_urdf_file(const std::string& path);
// source names the text in messages (a file name, or e.g. "<string>").
[[nodiscard]] Model load_urdf_string(const std::string& xml, const std::string& source);

}  // namespace moth::control::rbd
