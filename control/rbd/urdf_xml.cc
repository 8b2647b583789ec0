#include "control/rbd/urdf_xml.h"

#include <tinyxml.h>

#include "control/rbd/urdf_loader.h"

namespace moth::control::rbd::urdf_detail {
namespace {

const char* attribute(const TiXmlElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr ? value : "";
}

const char* child_attribute(const TiXmlElement* e, const char* child, const char* name) {
  const TiXmlElement* c = e->FirstChildElement(child);
  return c != nullptr ? attribute(c, name) : "";
}

}  // namespace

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

}  // namespace moth::control::rbd::urdf_detail
