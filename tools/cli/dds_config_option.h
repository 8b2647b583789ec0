#pragma once
// --dds-config FILE for the DDS tools (moth record, moth operator): the Cyclone DDS
// configuration. First found wins: the flag, a CYCLONEDDS_URI already set in the environment
// (Cyclone's own variable, for a user who configures every DDS program alike), then what
// `moth run` would choose (hil/dds/domain.h: MOTH_DDS_CONFIG, else the built-in loopback-only
// config/dds/loopback.xml), so that by default the tools see a run started on this machine. It is passed to Cyclone as CYCLONEDDS_URI before the
// participant is created. An unreadable file is a DdsConfigError (exit 2); XML Cyclone cannot
// parse fails the participant's creation, which the commands report as an error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "hil/dds/domain.h"

namespace moth::cli {

inline void add_dds_config_option(CLI::App* cmd, std::shared_ptr<std::string> path) {
  cmd->add_option("--dds-config", *path,
                  "Cyclone DDS XML configuration (default: $CYCLONEDDS_URI, else $MOTH_DDS_CONFIG, "
                  "else the built-in loopback-only config/dds/loopback.xml, as for moth run)")
      ->check(CLI::ExistingFile);
}

// False (the reason printed on stderr: bad input, exit 2) when MOTH_DDS_CONFIG names a file
// that cannot be read.
inline bool apply_dds_config(const std::string& path) {
  if (path.empty() && std::getenv("CYCLONEDDS_URI") != nullptr) return true;
  std::string value;
  try {
    value = path.empty() ? hil::dds::choose_dds_config("").value
                         : "file://" + std::filesystem::absolute(path).string();
  } catch (const hil::dds::DdsConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return false;
  }
  setenv("CYCLONEDDS_URI", value.c_str(), 1);
  return true;
}

}  // namespace moth::cli
