#include "control/rbd/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace moth::control::rbd {
namespace {

// Collects urdfdom's console_bridge messages while it parses, so that they end up in our
// exception instead of on stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Line numbers of the <link> and <joint> elements, for messages (urdfdom does not keep them).
struct XmlIndex {
  std::string source;
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;

  [[nodiscard]] std::string at_link(const std::string& name) const {
    return at(link_line, name) + "link '" + name + "'";
  }
  [[nodiscard]] std::string at_joint(const std::string& name) const {
    return at(joint_line, name) + "joint '" + name + "'";
  }

 private:
  [[nodiscard]] std::string at(const std::map<std::string, int>& lines,
                               const std::string& name) const {
    const auto it = lines.find(name);
    if (it == lines.end()) return source + ": ";
    return source + ":" + std::to_string(it->second) + ": ";
  }
};

const char* attribute(const TiXmlElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr ? value : "";
}

const char* child_attribute(const TiXmlElement* e, const char* child, const char* name) {
  const TiXmlElement* c = e->FirstChildElement(child);
  return c != nullptr ? attribute(c, name) : "";
}

// First pass over the XML: line numbers, and the errors we can name more precisely than
// urdfdom (joint types; a link that is the child of two joints, which urdfdom silently accepts).
XmlIndex index_xml(const std::string& xml, const std::string& source) {
  XmlIndex index;
  index.source = source;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw UrdfError(source + ":" + std::to_string(doc.ErrorRow()) + ":" +
                    std::to_string(doc.ErrorCol()) + ": malformed XML: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw UrdfError(source + ": no <robot> element");

  std::map<std::string, std::string> parent_joint_of;  // child link -> joint
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const std::string tag = e->ValueStr();
    const std::string name = attribute(e, "name");
    if (tag == "link") {
      index.link_line.emplace(name, e->Row());
    } else if (tag == "joint") {
      index.joint_line.emplace(name, e->Row());
      const std::string type = attribute(e, "type");
      if (type == "floating" || type == "planar") {
        throw UrdfError(index.at_joint(name) + ": joint type '" + type +
                        "' is not supported (expected revolute, continuous, prismatic or fixed)");
      }
      if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
        throw UrdfError(index.at_joint(name) + ": unknown joint type '" + type +
                        "' (expected revolute, continuous, prismatic or fixed)");
      }
      const std::string child = child_attribute(e, "child", "link");
      const auto [it, inserted] = parent_joint_of.emplace(child, name);
      if (!inserted && !child.empty()) {
        throw UrdfError(index.at_joint(name) + ": its child link '" + child +
                        "' is already the child of joint '" + it->second + "' (line " +
                        std::to_string(index.joint_line[it->second]) +
                        "): the joints close a loop, and a URDF must describe a tree");
      }
    }
  }
  return index;
}

Transform to_transform(const urdf::Pose& pose) {
  Transform X;
  X.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
            .normalized()
            .toRotationMatrix();
  X.p = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// The link's <inertial> in its own frame, validated; mass 0 when it has none (or a declared
// zero mass and zero tensor, which frame-only links sometimes carry).
Inertia link_inertia(const urdf::Link& link, const XmlIndex& index) {
  if (!link.inertial) return Inertia{};
  const urdf::Inertial& in = *link.inertial;
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!std::isfinite(in.mass) || !I.allFinite()) {
    throw UrdfError(index.at_link(link.name) + ": <inertial> has a value that is not finite");
  }
  if (in.mass == 0.0 && I.isZero(0.0)) return Inertia{};
  if (!(in.mass > 0.0)) {
    std::ostringstream os;
    os << index.at_link(link.name) << ": <inertial> mass must be positive, got " << in.mass;
    throw UrdfError(os.str());
  }
  const Vector3 eig =
      Eigen::SelfAdjointEigenSolver<Matrix3>(I, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(eig.minCoeff() > 0.0)) {
    std::ostringstream os;
    os << index.at_link(link.name) << ": <inertial> inertia is not positive definite (eigenvalues "
       << eig(0) << ", " << eig(1) << ", " << eig(2) << " kg m^2; ixx=" << in.ixx
       << " ixy=" << in.ixy << " ixz=" << in.ixz << " iyy=" << in.iyy << " iyz=" << in.iyz
       << " izz=" << in.izz << ")";
    throw UrdfError(os.str());
  }
  const Transform X_LC = to_transform(in.origin);  // inertial frame in the link frame
  return Inertia::from_com(in.mass, X_LC.p, X_LC.R * I * X_LC.R.transpose());
}

class TreeBuilder {
 public:
  TreeBuilder(Model& model, const XmlIndex& index) : model_(model), index_(index) {}

  void add_root(const urdf::Link& root) {
    add_body(-1, JointType::kFreeFlyer, Transform{}, Vector3::Zero());
    visit(root, 0, Transform{});
  }

 private:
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
    model_.frames.push_back(Frame{link.name, body, X_body_link, at_origin});
    const Inertia I_L = link_inertia(link, index_);
    if (I_L.mass > 0.0) {
      model_.inertia[static_cast<std::size_t>(body)] += inertia_to_parent(X_body_link, I_L);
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
      JointType type = JointType::kRevolute;
      if (joint->type == urdf::Joint::CONTINUOUS) type = JointType::kContinuous;
      if (joint->type == urdf::Joint::PRISMATIC) type = JointType::kPrismatic;
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
          joint->type != urdf::Joint::PRISMATIC) {
        throw UrdfError(index_.at_joint(joint->name) + ": unsupported joint type");
      }
      Vector3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!axis.allFinite() || !(axis.norm() > 1e-12)) {
        throw UrdfError(index_.at_joint(joint->name) + ": <axis> must be a non-zero vector");
      }
      axis.normalize();
      JointLimits limits;
      if (joint->limits) {
        if (type != JointType::kContinuous) {
          limits.lower = joint->limits->lower;
          limits.upper = joint->limits->upper;
          if (!(limits.lower <= limits.upper)) {
            std::ostringstream os;
            os << index_.at_joint(joint->name) << ": <limit> lower " << limits.lower
               << " is above upper " << limits.upper;
            throw UrdfError(os.str());
          }
        }
        limits.velocity = joint->limits->velocity;
        limits.effort = joint->limits->effort;
      }
      const int child_body = add_body(body, type, X_body_joint, axis);
      model_.joint_name.push_back(joint->name);
      model_.limits.push_back(limits);
      joint_of_body_.resize(static_cast<std::size_t>(child_body) + 1);
      joint_of_body_[static_cast<std::size_t>(child_body)] = joint->name;
      visit(*child, child_body, Transform{});
    }
  }

 public:
  // Every body must carry mass, or its joint acceleration is undetermined (M singular).
  void check_masses() const {
    for (int b = 0; b < static_cast<int>(model_.parent.size()); ++b) {
      if (model_.inertia[static_cast<std::size_t>(b)].mass > 0.0) continue;
      const Frame& link = model_.frames[static_cast<std::size_t>(
          model_.body_link_frame[static_cast<std::size_t>(b)])];
      if (b == 0) {
        throw UrdfError(index_.at_link(link.name) +
                        ": the root link (the floating base) has no <inertial>, nor has any "
                        "link fixed to it: every moving link needs a mass");
      }
      throw UrdfError(index_.at_link(link.name) + ": moved by joint '" +
                      joint_of_body_[static_cast<std::size_t>(b)] +
                      "' but has no <inertial>, nor has any link fixed to it: every moving "
                      "link needs a mass");
    }
  }

 private:
  Model& model_;
  const XmlIndex& index_;
  std::set<std::string> visited_;
  std::vector<std::string> joint_of_body_;
};

}  // namespace

Model load_urdf_string(const std::string& xml, const std::string& source) {
  const XmlIndex index = index_xml(xml, source);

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
  TreeBuilder builder(model, index);
  builder.add_root(*urdf->getRoot());
  if (model.frames.size() != urdf->links_.size()) {
    throw UrdfError(source + ": " + std::to_string(urdf->links_.size() - model.frames.size()) +
                    " link(s) are not connected to the root link '" + urdf->getRoot()->name + "'");
  }
  builder.check_masses();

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
  model.mass_kg = 0.0;
  for (const Inertia& I : model.inertia) model.mass_kg += I.mass;
  model.inertia_with_virtual = model.inertia;
  return model;
}

Model load_urdf_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UrdfError(path + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return load_urdf_string(text.str(), path);
}

}  // namespace moth::control::rbd
