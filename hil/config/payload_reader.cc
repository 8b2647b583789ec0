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

std::string matrix_text(const Eigen::Matrix3d& m) {
  std::ostringstream out;
  out << "[[" << m(0, 0) << ", " << m(0, 1) << ", " << m(0, 2) << "], [" << m(1, 0) << ", "
      << m(1, 1) << ", " << m(1, 2) << "], [" << m(2, 0) << ", " << m(2, 1) << ", " << m(2, 2)
      << "]]";
  return out.str();
}

// The checks of control::validate(PayloadModel), made here so the error points at the key.
bool check_inertia(const Eigen::Matrix3d& inertia, const Where& at) {
  // Symmetric to a relative 1e-9 of its largest entry (YAML round-off is far below that).
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    at.error("expected a symmetric matrix, got " + matrix_text(inertia));
    return false;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  const double smallest = eigen.eigenvalues()(0);  // ascending
  if (!(smallest > 0.0)) {
    std::ostringstream out;
    out << "expected a positive definite matrix, got " << matrix_text(inertia)
        << " (smallest principal moment " << smallest << " kg*m^2)";
    at.error(out.str());
    return false;
  }
  return true;
}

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
  if (check_inertia(inertia, map.where("inertia_kgm2"))) keys.model.inertia_B_kgm2 = inertia;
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
