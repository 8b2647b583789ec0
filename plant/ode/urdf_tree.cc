#include "plant/ode/urdf_tree.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace moth::plant::ode {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  T.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

// Collects urdfdom's error and warning messages so that the exception can quote them instead
// of leaving them on stderr. Installed only around the parse, under a lock, because the
// console_bridge handler is process-global.
class CaptureHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CaptureHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(buffer.str());
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    fail(path, std::string("urdfdom rejected the file: ") + e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) fail(path, "urdfdom rejected the file: " + capture.text());
  return model;
}

// Mass and rotational inertia of one <inertial>, expressed about the COM in link axes.
void read_inertial(const std::string& source, const urdf::Link& in, UrdfLink& out) {
  if (!in.inertial) return;
  const urdf::Inertial& inertial = *in.inertial;
  const std::string where = "link '" + in.name + "' <inertial>";
  if (!(inertial.mass > 0.0) || !std::isfinite(inertial.mass)) {
    std::ostringstream got;
    got << inertial.mass;
    fail(source, where + " <mass>: expected a positive finite value, got " + got.str());
  }
  Eigen::Matrix3d I_I;
  I_I << inertial.ixx, inertial.ixy, inertial.ixz,  //
      inertial.ixy, inertial.iyy, inertial.iyz,     //
      inertial.ixz, inertial.iyz, inertial.izz;
  if (!I_I.allFinite()) fail(source, where + " <inertia>: non-finite entry");
  // A rigid body's principal moments are positive and each is at most the sum of the other
  // two: I_x = sum m (y^2 + z^2) <= sum m (2 x^2 + y^2 + z^2) = I_y + I_z. The slack, 1e-9 of
  // the trace, covers the eigen-solver's rounding and values printed to ~9 digits.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I_I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const double trace = I_I.trace();
  std::ostringstream found;
  found << "principal moments " << moments(0) << ", " << moments(1) << ", " << moments(2)
        << " kg m^2";
  if (!(moments(0) > 1e-12 * std::max(trace, 1.0))) {
    fail(source, where + " <inertia>: not positive definite (" + found.str() + ")");
  }
  if (moments(2) > moments(0) + moments(1) + 1e-9 * trace) {
    fail(source, where +
                     " <inertia>: breaks the triangle inequality, largest moment exceeds "
                     "the sum of the other two (" +
                     found.str() + ")");
  }
  const Eigen::Isometry3d T_LI = to_isometry(inertial.origin);
  out.has_inertial = true;
  out.mass_kg = inertial.mass;
  out.com_L = T_LI.translation();
  out.inertia_com_L = T_LI.linear() * I_I * T_LI.linear().transpose();
}

void read_collisions(const std::string& source, const urdf::Link& in, UrdfLink& out) {
  for (const urdf::CollisionSharedPtr& c : in.collision_array) {
    if (!c || !c->geometry) continue;
    const std::string where = "link '" + in.name + "' <collision" +
                              (c->name.empty() ? "" : " name='" + c->name + "'") + ">";
    UrdfCollision shape;
    shape.name = c->name;
    shape.T_LC = to_isometry(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*c->geometry);
        shape.shape = UrdfCollision::Shape::kBox;
        shape.size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        shape.shape = UrdfCollision::Shape::kSphere;
        shape.size_m.x() = static_cast<const urdf::Sphere&>(*c->geometry).radius;
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*c->geometry);
        shape.shape = UrdfCollision::Shape::kCylinder;
        shape.size_m = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
        break;
      }
      default:
        fail(source, where + ": only box, sphere and cylinder geometry is supported");
    }
    out.collisions.push_back(shape);
  }
}

void read_joint(const std::string& source, const urdf::Joint& joint, UrdfLink& out) {
  const std::string where = "joint '" + joint.name + "'";
  out.joint_name = joint.name;
  out.T_PJ = to_isometry(joint.parent_to_joint_origin_transform);
  switch (joint.type) {
    case urdf::Joint::FIXED:
      out.joint_type = UrdfJointType::kFixed;
      return;
    case urdf::Joint::REVOLUTE:
      out.joint_type = UrdfJointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      out.joint_type = UrdfJointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      out.joint_type = UrdfJointType::kPrismatic;
      break;
    case urdf::Joint::FLOATING:
      fail(source, where +
                       ": type 'floating' is not supported (the root is the only free "
                       "body; use revolute, continuous, prismatic or fixed)");
    case urdf::Joint::PLANAR:
      fail(source, where +
                       ": type 'planar' is not supported (use revolute, continuous, "
                       "prismatic or fixed)");
    default:
      fail(source, where + ": unknown joint type");
  }
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!(axis.norm() > 1e-9)) fail(source, where + " <axis>: zero axis");
  out.axis_J = axis.normalized();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  out.lower = -kInf;
  out.upper = kInf;
  if (joint.limits) {
    if (out.joint_type != UrdfJointType::kContinuous) {
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
    }
    out.velocity = joint.limits->velocity;
    out.effort = joint.limits->effort;
  }
}

void visit(const std::string& source, const urdf::LinkConstSharedPtr& link, int parent,
           UrdfTree& tree) {
  UrdfLink out;
  out.name = link->name;
  out.parent = parent;
  if (link->parent_joint) read_joint(source, *link->parent_joint, out);
  read_inertial(source, *link, out);
  read_collisions(source, *link, out);
  if (out.joint_type == UrdfJointType::kRevolute || out.joint_type == UrdfJointType::kContinuous ||
      out.joint_type == UrdfJointType::kPrismatic) {
    out.movable_index = static_cast<int>(tree.joint_links.size());
    tree.joint_links.push_back(static_cast<int>(tree.links.size()));
  }
  const int index = static_cast<int>(tree.links.size());
  tree.links.push_back(std::move(out));
  for (const urdf::LinkSharedPtr& child : link->child_links) visit(source, child, index, tree);
}

}  // namespace

int UrdfTree::link_index(std::string_view name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfTree::joint_index(std::string_view name) const {
  for (std::size_t i = 0; i < joint_links.size(); ++i) {
    if (links[static_cast<std::size_t>(joint_links[i])].joint_name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

UrdfTree load_urdf_tree(const std::string& urdf_path) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf_path);
  if (!model->getRoot()) fail(urdf_path, "<robot>: no root link");
  UrdfTree tree;
  tree.source = urdf_path;
  visit(urdf_path, model->getRoot(), -1, tree);
  return tree;
}

}  // namespace moth::plant::ode
