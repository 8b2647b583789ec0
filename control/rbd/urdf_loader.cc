#include "control/rbd/urdf_loader.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "control/rbd/urdf_checks.h"
#include "control/rbd/urdf_xml.h"

namespace moth::control::rbd {
namespace {

using urdf_detail::CapturedLog;
using urdf_detail::XmlIndex;

Transform to_transform(const urdf::Pose& pose) {
  Transform X;
  X.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
            .normalized()
            .toRotationMatrix();
  X.p = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

Transform joint_motion(JointType type, const Vector3& axis, double position) {
  Transform X;
  if (type == JointType::kPrismatic) {
    X.p = axis * position;
  } else {
    X.R = axis_rotation(axis, position);
  }
  return X;
}

// The link's <inertial>, validated per link (finite, mass >= 0), in its own frame; nullopt
// when it has none or it is all zeros (frame-only links often carry one). Whether the inertia
// is physical is checked on the merged body (urdf_checks.h): a point mass is allowed.
std::optional<urdf_detail::LinkMass> link_mass(const urdf::Link& link, const XmlIndex& index) {
  if (!link.inertial) return std::nullopt;
  const urdf::Inertial& in = *link.inertial;
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!std::isfinite(in.mass) || !I.allFinite()) {
    throw UrdfError(index.at_link(link.name) + " <inertial>: a value is not finite");
  }
  if (in.mass < 0.0) {
    std::ostringstream os;
    os << index.at_link(link.name) << " <inertial> <mass>: expected a value >= 0, got " << in.mass;
    throw UrdfError(os.str());
  }
  if (in.mass == 0.0 && I.isZero(0.0)) return std::nullopt;
  const Transform X_LC = to_transform(in.origin);  // inertial frame in the link frame
  urdf_detail::LinkMass m;
  m.mass_kg = in.mass;
  m.com_B = X_LC.p;
  m.I_C_B = X_LC.R * I * X_LC.R.transpose();
  return m;
}

// How a link's own mass reads in messages.
std::string mass_description(const urdf::Link& link) {
  if (!link.inertial) return "it has no <inertial>";
  if (link.inertial->mass == 0.0) return "its <inertial> has mass 0";
  return "it has mass";
}

class TreeBuilder {
 public:
  TreeBuilder(Model& model, const urdf::ModelInterface& urdf, const XmlIndex& index,
              const UrdfOptions& options)
      : model_(model), urdf_(urdf), index_(index), options_(options) {}

  void add_root(const urdf::Link& root) {
    if (massless_subtree(root)) {
      throw UrdfError(index_.at_link(root.name) +
                      " (the root): no link of the robot has an <inertial> with mass");
    }
    add_body(-1, JointType::kFreeFlyer, Transform{}, Vector3::Zero());
    visit(root, 0, Transform{});
  }

  [[nodiscard]] const std::vector<urdf_detail::LinkMass>& link_masses() const {
    return link_masses_;
  }

 private:
  // No mass anywhere in the link and below it (through every joint).
  bool massless_subtree(const urdf::Link& link) {
    const auto it = massless_.find(&link);
    if (it != massless_.end()) return it->second;
    bool massless = !link_mass(link, index_).has_value();
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      massless = massless_subtree(*child) && massless;
    }
    massless_.emplace(&link, massless);
    return massless;
  }

  int add_body(int parent, JointType type, const Transform& placement, const Vector3& axis) {
    model_.parent.push_back(parent);
    model_.joint_type.push_back(type);
    model_.joint_placement.push_back(placement);
    model_.joint_axis.push_back(axis);
    Vector6 S = Vector6::Zero();
    if (type == JointType::kPrismatic) S.head<3>() = axis;
    if (type == JointType::kRevolute || type == JointType::kContinuous) S.tail<3>() = axis;
    model_.motion_subspace.push_back(S);
    model_.inertia.emplace_back();
    model_.body_link_frame.push_back(static_cast<int>(model_.frames.size()));
    return static_cast<int>(model_.parent.size()) - 1;
  }

  void visit(const urdf::Link& link, int body, const Transform& X_body_link) {
    if (!visited_.insert(link.name).second) {
      throw UrdfError(index_.at_link(link.name) +
                      ": reached twice from the root: the joints close a loop");
    }
    const bool at_origin = X_body_link.R == Matrix3::Identity() && X_body_link.p.isZero(0.0);
    const int frame = static_cast<int>(model_.frames.size());
    model_.frames.push_back(Frame{link.name, body, X_body_link, at_origin});
    if (std::optional<urdf_detail::LinkMass> m = link_mass(link, index_)) {
      m->frame = frame;
      m->com_B = X_body_link.R * m->com_B + X_body_link.p;
      m->I_C_B = X_body_link.R * m->I_C_B * X_body_link.R.transpose();
      model_.inertia[static_cast<std::size_t>(body)] +=
          Inertia::from_com(m->mass_kg, m->com_B, m->I_C_B);
      link_masses_.push_back(*m);
    }
    for (std::size_t k = 0; k < link.child_joints.size(); ++k) {
      const urdf::JointSharedPtr& joint = link.child_joints[k];
      const urdf::LinkSharedPtr child = k < link.child_links.size() ? link.child_links[k] : nullptr;
      if (!child || child->name != joint->child_link_name) {
        throw UrdfError(index_.at_joint(joint->name) + ": child link '" + joint->child_link_name +
                        "' not found");
      }
      const Transform X_body_joint =
          compose(X_body_link, to_transform(joint->parent_to_joint_origin_transform));
      if (joint->type == urdf::Joint::FIXED) {
        visit(*child, body, X_body_joint);
        continue;
      }
      add_movable(*joint, *child, body, X_body_joint);
    }
  }

  void add_movable(const urdf::Joint& joint, const urdf::Link& child, int body,
                   const Transform& X_body_joint) {
    JointType type = JointType::kRevolute;
    if (joint.type == urdf::Joint::CONTINUOUS) type = JointType::kContinuous;
    if (joint.type == urdf::Joint::PRISMATIC) type = JointType::kPrismatic;
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC) {
      throw UrdfError(index_.at_joint(joint.name) + ": unsupported joint type");
    }
    Vector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || !(axis.norm() > 1e-12)) {
      throw UrdfError(index_.at_joint(joint.name) + ": <axis> must be a non-zero vector");
    }
    axis.normalize();
    JointLimits limits;
    if (joint.limits) {
      if (type != JointType::kContinuous) {
        limits.lower = joint.limits->lower;
        limits.upper = joint.limits->upper;
        if (!(limits.lower <= limits.upper)) {
          std::ostringstream os;
          os << index_.at_joint(joint.name) << ": <limit> lower " << limits.lower
             << " is above upper " << limits.upper;
          throw UrdfError(os.str());
        }
      }
      limits.velocity = joint.limits->velocity;
      limits.effort = joint.limits->effort;
    }

    std::optional<LockedJoint> lock = lock_for(joint, child, type);
    if (lock) {
      const double position = lock->position;
      model_.locked_joints.push_back(std::move(*lock));  // in tree order, parents first
      visit(child, body, compose(X_body_joint, joint_motion(type, axis, position)));
      return;
    }
    const int child_body = add_body(body, type, X_body_joint, axis);
    model_.joint_name.push_back(joint.name);
    model_.limits.push_back(limits);
    if (massless_subtree(child)) model_.regularized_bodies.push_back(child_body);
    visit(child, child_body, Transform{});
  }

  // Whether the joint is held rigid, and where (UrdfOptions).
  std::optional<LockedJoint> lock_for(const urdf::Joint& joint, const urdf::Link& child,
                                      JointType type) {
    LockedJoint lock;
    lock.name = joint.name;
    lock.type = type;
    if (joint.mimic) {
      const urdf::JointMimic& mimic = *joint.mimic;
      if (!urdf_.getJoint(mimic.joint_name)) {
        throw UrdfError(index_.at_joint(joint.name) + " <mimic>: no joint named '" +
                        mimic.joint_name + "' to mimic");
      }
      if (!std::isfinite(mimic.multiplier) || !std::isfinite(mimic.offset)) {
        throw UrdfError(index_.at_joint(joint.name) +
                        " <mimic>: multiplier and offset must be "
                        "finite");
      }
      if (options_.mimic_joints == MimicJoints::kLock) {
        lock.reason = LockReason::kMimic;
        lock.master = mimic.joint_name;
        lock.multiplier = mimic.multiplier;
        lock.offset = mimic.offset;
        lock.position = mimic.offset + mimic.multiplier * 0.0;  // the master at its reference 0
        return lock;
      }
      model_.warnings.push_back("joint '" + joint.name + "' mimics '" + mimic.joint_name +
                                "' in the URDF but is an independent DOF here (mimic_joints: "
                                "independent)");
    }
    if (!massless_subtree(child)) return std::nullopt;
    switch (options_.massless_joints) {
      case MasslessJoints::kLock:
        lock.reason = LockReason::kMassless;
        lock.position = 0.0;
        return lock;
      case MasslessJoints::kRegularize:
        model_.warnings.push_back(
            "joint '" + joint.name + "' moves only massless links (from '" + child.name +
            "'): each massless body gets a regularising inertia (massless_joints: regularize)");
        return std::nullopt;
      case MasslessJoints::kError:
        break;
    }
    throw UrdfError(index_.at_link(child.name) + ": moved by joint '" + joint.name +
                    "' but nothing it moves has mass: " + mass_description(child) +
                    ", and no link fixed to it or below it has mass, so its acceleration is "
                    "undetermined (massless_joints: lock holds such a chain at q = 0, "
                    "regularize gives it a small inertia)");
  }

  Model& model_;
  const urdf::ModelInterface& urdf_;
  const XmlIndex& index_;
  const UrdfOptions& options_;
  std::set<std::string> visited_;
  std::map<const urdf::Link*, bool> massless_;
  std::vector<urdf_detail::LinkMass> link_masses_;
};

void regularize(Model& model, const UrdfOptions& options) {
  const double m = options.regularization_mass_kg;
  const double r = options.regularization_radius_m;
  if (model.regularized_bodies.empty()) return;
  if (!(m > 0.0) || !std::isfinite(m) || !(r > 0.0) || !std::isfinite(r)) {
    throw std::invalid_argument(model.source +
                                ": regularization mass and radius must be positive and finite");
  }
  for (const int b : model.regularized_bodies) {
    model.inertia[static_cast<std::size_t>(b)] +=
        Inertia::from_com(m, Vector3::Zero(), m * r * r * Matrix3::Identity());
    model.regularization_mass_kg += m;
  }
}

}  // namespace

MasslessJoints parse_massless_joints(std::string_view text) {
  if (text == "lock") return MasslessJoints::kLock;
  if (text == "regularize") return MasslessJoints::kRegularize;
  if (text == "error") return MasslessJoints::kError;
  throw std::invalid_argument("massless_joints: expected lock, regularize or error, got '" +
                              std::string(text) + "'");
}

MimicJoints parse_mimic_joints(std::string_view text) {
  if (text == "lock") return MimicJoints::kLock;
  if (text == "independent") return MimicJoints::kIndependent;
  throw std::invalid_argument("mimic_joints: expected lock or independent, got '" +
                              std::string(text) + "'");
}

const char* massless_joints_name(MasslessJoints value) {
  switch (value) {
    case MasslessJoints::kLock:
      return "lock";
    case MasslessJoints::kRegularize:
      return "regularize";
    case MasslessJoints::kError:
      return "error";
  }
  return "?";
}

const char* mimic_joints_name(MimicJoints value) {
  return value == MimicJoints::kLock ? "lock" : "independent";
}

Model load_urdf_string(const std::string& xml, const std::string& source,
                       const UrdfOptions& options) {
  const XmlIndex index = urdf_detail::index_xml(xml, source);

  urdf::ModelInterfaceSharedPtr urdf;
  std::string urdfdom_messages;
  {
    CapturedLog log;
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      urdfdom_messages = e.what();
    }
    if (urdfdom_messages.empty()) urdfdom_messages = log.text();
  }
  if (!urdf) {
    throw UrdfError(source + ": urdfdom rejected the file: " +
                    (urdfdom_messages.empty() ? std::string("(no message)") : urdfdom_messages));
  }
  if (!urdf->getRoot()) throw UrdfError(source + ": no root link (the joints close a loop)");

  Model model;
  model.name = urdf->getName();
  model.source = source;
  TreeBuilder builder(model, *urdf, index, options);
  builder.add_root(*urdf->getRoot());
  if (model.frames.size() != urdf->links_.size()) {
    throw UrdfError(source + ": " + std::to_string(urdf->links_.size() - model.frames.size()) +
                    " link(s) are not connected to the root link '" + urdf->getRoot()->name + "'");
  }

  model.nbodies = static_cast<int>(model.parent.size());
  model.njoints = model.nbodies - 1;
  model.nq = 7 + model.njoints;
  model.nv = 6 + model.njoints;
  model.subtree_end.resize(static_cast<std::size_t>(model.nbodies));
  for (int b = 0; b < model.nbodies; ++b) model.subtree_end[static_cast<std::size_t>(b)] = b + 1;
  for (int b = model.nbodies - 1; b >= 1; --b) {
    int& end =
        model.subtree_end[static_cast<std::size_t>(model.parent[static_cast<std::size_t>(b)])];
    end = std::max(end, model.subtree_end[static_cast<std::size_t>(b)]);
  }
  const urdf_detail::Locator at_link = [&](const std::string& n) { return index.at_link(n); };
  const urdf_detail::Locator at_joint = [&](const std::string& n) { return index.at_joint(n); };
  urdf_detail::check_body_inertias(model, builder.link_masses(), at_link,
                                   options.inertia_triangle == InertiaTriangle::kError,
                                   model.warnings);
  regularize(model, options);
  model.mass_kg = 0.0;
  for (const Inertia& I : model.inertia) model.mass_kg += I.mass;
  model.inertia_with_virtual = model.inertia;
  urdf_detail::check_mass_matrix(model, at_link, at_joint);
  return model;
}

Model load_urdf_file(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path);
  if (!in) throw UrdfError(path + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return load_urdf_string(text.str(), path, options);
}

}  // namespace moth::control::rbd
