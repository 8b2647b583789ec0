#pragma once
// Fixed-size vectors (Eigen) from a YAML list, for every model reader.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "hil/config/reader.h"

namespace moth::hil::config {

// Reads `key` (exactly N numbers, each in `range`) into `v`. When the key is absent, or wrong
// (the error is recorded), `v` keeps its value. Returns true when the key was given and valid.
template <int N>
bool read_vector(Map& map, const std::string& key, Eigen::Matrix<double, N, 1>& v, Range range) {
  if (!map.has(key)) return false;
  const std::size_t before = map.error_count();
  const std::vector<double> read = map.numbers(key, N, range);
  if (map.error_count() != before) return false;
  for (int i = 0; i < N; ++i) v(i) = read[static_cast<std::size_t>(i)];
  return true;
}

}  // namespace moth::hil::config
