#pragma once
// How a command's body ends: a configuration error prints its messages (every problem, file:line:
// col: key: ...) and exits 2 (bad input, as `moth run`); any other exception prints
// "moth WHO: what" and exits 1; a non-zero status returned by the body is the exit code.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>

#include "hil/config/reader.h"

namespace moth::cli {

inline void run_reporting_errors(const char* who, const std::function<int()>& body) {
  int code = 0;
  try {
    code = body();
  } catch (const hil::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth %s: %s\n", who, e.what());
    code = 1;
  }
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace moth::cli
