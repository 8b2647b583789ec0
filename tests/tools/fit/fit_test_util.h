#pragma once
// A short fit for the tests: hils1 cut to 3 s (the push from 1 s), the grip stiffness free.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/common/temp_file.h"

namespace moth::tools::fit::test {

inline const std::string kConfig = std::string(MOTH_SOURCE_DIR) + "/config";

// One folder per test process: ctest runs the fit tests in parallel, and two of them writing
// the same fit-hils1.yaml read each other's half-written file.
inline std::string folder() { return "moth-fit-test-" + std::to_string(::getpid()); }

inline std::string temp_dir() { return moth::test::temp_folder(folder()); }

inline std::string write_file(const std::string& name, const std::string& text) {
  return moth::test::write_temp_file(folder(), name, text);
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// hils1 for 3 s, its relative paths made absolute.
inline std::string short_hils1() {
  std::ifstream in(kConfig + "/scenarios/hils1.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  replace_all(text, "../", kConfig + "/");
  replace_all(text, "duration_s: 30", "duration_s: 3");
  return write_file("fit-hils1.yaml", text);
}

inline std::string short_fit(const std::string& name, const std::string& extra = "") {
  const std::string scenario = short_hils1();
  return write_file(
      name,
      "name: test-fit\n"
      "description: the grip stiffness against a 1 mm error\n"
      "base: " +
          kConfig +
          "/rig/slave-rig.yaml\n"
          "output: " +
          temp_dir() + "/" + name +
          "-rig.yaml\n"
          "scenarios: [" +
          scenario +
          "]\n"
          "parameters:\n"
          "  - {name: k_N_per_m, key: grip.stiffness, axes: [0, 1, 2], min: 5.0e3,\n"
          "     max: 1.0e5, start: 2.0e4, scale: log}\n"
          "figures:\n"
          "  - {name: error, value: fit-hils1:max_position_error_m, thesis: 0.001}\n"
          "relations:\n"
          "  - {name: at most 2 mm, left: fit-hils1:max_position_error_m, op: \"<=\",\n"
          "     right_value: 0.002}\n"
          "search: {max_evaluations: 12}\n" +
          extra);
}

}  // namespace moth::tools::fit::test
