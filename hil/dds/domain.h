#pragma once
// The DDS domain moth joins: which Cyclone DDS configuration, which domain id, and the one
// participant every writer and reader of the process hangs off.
//
// Configuration, first found wins:
//   1. the value given to the program (moth run --dds-config VALUE),
//   2. the environment variable MOTH_DDS_CONFIG,
//   3. config/dds/loopback.xml as built into the program (this machine only).
// A value has CYCLONEDDS_URI's form: a file name, a file:// URI, a comma-separated list of them,
// or inline XML starting with '<'. Every file is checked to be readable before Cyclone sees it,
// and Cyclone's own rejection of the XML is reported too: both are DdsConfigError (moth exits 2).
// The domain id: the value given (--dds-domain), else ROS_DOMAIN_ID, else 0.
#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace moth::hil::dds {

class DdsConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DdsConfigChoice {
  std::string origin;  // "--dds-config", "MOTH_DDS_CONFIG" or "built-in config/dds/loopback.xml"
  std::string value;   // what Cyclone gets (file list or XML)
};

// flag_value: empty when not given. Throws DdsConfigError for an unreadable file.
DdsConfigChoice choose_dds_config(const std::string& flag_value);

// flag_value < 0: not given. Throws DdsConfigError for an invalid ROS_DOMAIN_ID or id > 232
// (Cyclone's port mapping, 7400 + 250 * id, must stay below 65536).
dds_domainid_t choose_domain_id(long flag_value);

// Owns the domain (created with the chosen configuration) and one participant in it.
class DdsDomain {
 public:
  // Throws DdsConfigError when Cyclone rejects the configuration or cannot start.
  DdsDomain(const DdsConfigChoice& config, dds_domainid_t domain_id);
  ~DdsDomain();
  DdsDomain(const DdsDomain&) = delete;
  DdsDomain& operator=(const DdsDomain&) = delete;

  [[nodiscard]] dds_entity_t participant() const noexcept { return participant_; }
  [[nodiscard]] dds_domainid_t domain_id() const noexcept { return domain_id_; }
  [[nodiscard]] const DdsConfigChoice& config() const noexcept { return config_; }

 private:
  DdsConfigChoice config_;
  dds_domainid_t domain_id_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

}  // namespace moth::hil::dds
