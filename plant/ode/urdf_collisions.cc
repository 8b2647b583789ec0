#include "plant/ode/urdf_collisions.h"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace moth::plant::ode {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  T.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

}  // namespace

std::vector<UrdfCollision> load_urdf_collisions(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  // The rbd loader has parsed this text already and passed urdfdom's complaints on; a second
  // parse that fails is therefore a file changed in between.
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(buffer.str());
  if (!model) throw std::runtime_error(path + ": urdfdom rejected the file on a second read");
  std::vector<UrdfCollision> shapes;
  for (const auto& [link_name, link] : model->links_) {
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      UrdfCollision shape;
      shape.link = link_name;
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
          throw std::runtime_error(path + ": link '" + link_name + "' <collision" +
                                   (c->name.empty() ? "" : " name='" + c->name + "'") +
                                   ">: only box, sphere and cylinder geometry is supported");
      }
      shapes.push_back(shape);
    }
  }
  return shapes;
}

}  // namespace moth::plant::ode
