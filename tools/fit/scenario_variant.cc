#include "tools/fit/scenario_variant.h"

#include <yaml-cpp/yaml.h>

#include "hil/catalog/catalog.h"
#include "hil/config/reader.h"
#include "hil/config/slave_rig_reader.h"
#include "tools/fit/rig_parameters.h"

namespace moth::tools::fit {

plant::SlaveRigModel scenario_slave_rig(const std::string& scenario_path) {
  hil::config::Document doc = hil::config::Document::load(scenario_path);
  hil::config::Map root = doc.root();
  hil::config::Map rig = root.map("slave_rig");
  plant::SlaveRigModel model = hil::config::read_slave_rig(rig, doc);
  rig.done();
  doc.throw_if_errors();
  return model;
}

hil::Scenario load_with_slave_rig(const std::string& scenario_path,
                                  const plant::SlaveRigModel& rig) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(scenario_path);
  } catch (const YAML::Exception& e) {
    throw hil::config::ConfigError({scenario_path + ": " + e.what()});
  }
  root["slave_rig"] = slave_rig_yaml(rig);
  YAML::Emitter text;
  text << root;
  return hil::load_scenario(hil::config::Document::parse(text.c_str(), scenario_path));
}

}  // namespace moth::tools::fit
