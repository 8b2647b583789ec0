#include "hil/dds/domain.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "hil/dds/embedded_config.h"

namespace moth::hil::dds {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Every file a CYCLONEDDS_URI-style value names must be readable: Cyclone would otherwise only
// log a warning for it and carry on with its defaults (multicast on every interface).
void check_files(const std::string& origin, const std::string& value) {
  const std::string v = trim(value);
  if (v.empty()) throw DdsConfigError("dds config (" + origin + "): empty value");
  if (v[0] == '<') return;  // inline XML: Cyclone parses it
  std::size_t start = 0;
  while (start <= v.size()) {
    std::size_t comma = v.find(',', start);
    if (comma == std::string::npos) comma = v.size();
    std::string item = trim(v.substr(start, comma - start));
    start = comma + 1;
    if (item.empty()) continue;
    if (item[0] == '<') break;  // XML from here on
    if (item.rfind("file://", 0) == 0) item = item.substr(7);
    std::ifstream in(item);
    if (!in) {
      throw DdsConfigError("dds config (" + origin + "): " + item + ": cannot read the file (" +
                           std::strerror(errno) + ")");
    }
  }
}

}  // namespace

DdsConfigChoice choose_dds_config(const std::string& flag_value) {
  DdsConfigChoice choice;
  if (!flag_value.empty()) {
    choice = {"--dds-config", flag_value};
  } else if (const char* env = std::getenv("MOTH_DDS_CONFIG"); env != nullptr && *env != '\0') {
    choice = {"MOTH_DDS_CONFIG", env};
  } else {
    return {"built-in config/dds/loopback.xml", kEmbeddedLoopbackXml};
  }
  check_files(choice.origin, choice.value);
  return choice;
}

dds_domainid_t choose_domain_id(long flag_value) {
  long id = 0;
  std::string origin = "--dds-domain";
  if (flag_value >= 0) {
    id = flag_value;
  } else if (const char* env = std::getenv("ROS_DOMAIN_ID"); env != nullptr && *env != '\0') {
    origin = "ROS_DOMAIN_ID";
    char* end = nullptr;
    errno = 0;
    id = std::strtol(env, &end, 10);
    if (*end != '\0' || errno != 0 || id < 0) {
      throw DdsConfigError(std::string("ROS_DOMAIN_ID: expected an integer in [0, 232], got '") +
                           env + "'");
    }
  }
  if (id > 232) {
    throw DdsConfigError(origin + ": expected a domain id in [0, 232], got " + std::to_string(id));
  }
  return static_cast<dds_domainid_t>(id);
}

DdsDomain::DdsDomain(const DdsConfigChoice& config, dds_domainid_t domain_id)
    : config_(config), domain_id_(domain_id) {
  domain_ = dds_create_domain(domain_id, config.value.c_str());
  if (domain_ < 0) {
    throw DdsConfigError("dds config (" + config.origin + "): Cyclone DDS rejected it (" +
                         dds_strretcode(domain_) + "; its own message is above)");
  }
  participant_ = dds_create_participant(domain_id, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    dds_delete(domain_);
    throw DdsConfigError("dds: cannot create a participant in domain " + std::to_string(domain_id) +
                         " (" + dds_strretcode(rc) + ")");
  }
}

DdsDomain::~DdsDomain() {
  if (domain_ > 0) dds_delete(domain_);
}

}  // namespace moth::hil::dds
