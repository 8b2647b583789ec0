#pragma once
// What loading a scenario file reports: the ConfigError's text (every problem, file:line:col:
// key: ...), or "" when it loads. For the tests of what a bad file is told.
#include <string>

#include "hil/catalog/catalog.h"
#include "hil/config/reader.h"

namespace moth::test {

inline std::string scenario_load_error(const std::string& path) {
  try {
    (void)hil::load_scenario(path);
  } catch (const hil::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace moth::test
