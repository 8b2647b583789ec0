#include "hil/config/payload_reader.h"

#include <Eigen/Eigenvalues>
#include <sstream>
#include <vector>

#include "hil/config/layered.h"

namespace moth::hil::config {
namespace {

struct PayloadKeys {
  control::PayloadModel model;
  bool mass_given = false;  // in either layer, valid or not (a bad one is reported already)
  bool inertia_given = false;
};

void read_payload_keys(Map& map, const Document&, PayloadKeys& keys) {
  (void)map.string_or("name", "");
  if (map.has("mass_kg")) {
    keys.mass_given = true;
    keys.model.mass_kg = map.number_or("mass_kg", keys.model.mass_kg, Range::positive());
  }
  if (!map.has("inertia_kgm2")) return;
  keys.inertia_given = true;
  const std::size_t before = map.error_count();
  const std::vector<double> v = map.numbers("inertia_kgm2", 0, Range::any());
  if (map.error_count() != before) return;
  Eigen::Matrix3d inertia;
  if (v.size() == 3) {
    inertia = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
  } else if (v.size() == 9) {
    inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
  } else {
    map.where("inertia_kgm2")
        .error("expected 3 numbers (the diagonal) or 9 (the tensor, row-major), got " +
               std::to_string(v.size()));
    return;
  }
  // The model's own check, reported at the key.
  const std::string problem = control::inertia_problem(inertia);
  if (problem.empty()) {
    keys.model.inertia_B_kgm2 = inertia;
  } else {
    map.where("inertia_kgm2").error(problem);
  }
}

}  // namespace

control::PayloadModel read_payload(Map& map, const Document& doc) {
  PayloadKeys keys;
  if (!read_layered(map, doc, keys, read_payload_keys)) return keys.model;
  const std::string where = map.has("file") ? ", here or in its file" : "";
  if (!keys.mass_given) map.missing("mass_kg", "a positive number" + where);
  if (!keys.inertia_given) map.missing("inertia_kgm2", "3 or 9 numbers" + where);
  return keys.model;
}

}  // namespace moth::hil::config
