#include <filesystem>

#include "hil/config/executive_reader.h"
#include "hil/scenario/scenario.h"

namespace moth::hil {

std::string read_common_keys(config::Map& root, const config::Document& doc, Scenario& out) {
  out.file = doc.file();
  out.name = root.string_or("name", std::filesystem::path(doc.file()).stem().string());
  out.description = root.string_or("description", "");
  out.kind = root.string("kind");
  out.executive.duration_s = root.number("duration_s", config::Range::positive());
  if (auto e = root.map_if("executive")) {
    config::read_executive(*e, out.executive);
    e->done();
  }
  return out.kind;
}

}  // namespace moth::hil
