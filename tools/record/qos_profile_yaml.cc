#include "tools/record/qos_profile_yaml.h"

#include <cstdint>

namespace moth::tools::record {
namespace {

std::string duration(const char* key, dds_duration_t d) {
  int64_t sec = 2147483647;
  int64_t nsec = 4294967295;
  if (d != DDS_INFINITY) {
    sec = d / DDS_NSECS_IN_SEC;
    nsec = d % DDS_NSECS_IN_SEC;
  }
  return std::string("  ") + key + ":\n    sec: " + std::to_string(sec) +
         "\n    nsec: " + std::to_string(nsec) + "\n";
}

}  // namespace

std::string offered_qos_profiles_yaml(const std::vector<const dds_qos_t*>& writer_qos) {
  std::string yaml;
  for (const dds_qos_t* q : writer_qos) {
    // DDS defaults for a policy the writer did not announce (DDS spec defaults for a writer).
    dds_history_kind_t history = DDS_HISTORY_KEEP_LAST;
    int32_t depth = 1;
    dds_reliability_kind_t reliability = DDS_RELIABILITY_RELIABLE;
    dds_duration_t max_blocking = 0;
    dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
    dds_duration_t deadline = DDS_INFINITY, lifespan = DDS_INFINITY, lease = DDS_INFINITY;
    dds_liveliness_kind_t liveliness = DDS_LIVELINESS_AUTOMATIC;
    dds_qget_history(q, &history, &depth);
    dds_qget_reliability(q, &reliability, &max_blocking);
    dds_qget_durability(q, &durability);
    dds_qget_deadline(q, &deadline);
    dds_qget_lifespan(q, &lifespan);
    dds_qget_liveliness(q, &liveliness, &lease);
    const bool keep_all = history == DDS_HISTORY_KEEP_ALL;
    yaml += "- history: " + std::to_string(keep_all ? 2 : 1) + "\n";
    yaml += "  depth: " + std::to_string(keep_all ? 0 : depth) + "\n";
    yaml +=
        "  reliability: " + std::to_string(reliability == DDS_RELIABILITY_RELIABLE ? 1 : 2) + "\n";
    // rmw knows volatile and transient local only; transient/persistent are offered as the
    // latter, which is what a reader of them receives at least.
    yaml += "  durability: " + std::to_string(durability == DDS_DURABILITY_VOLATILE ? 2 : 1) + "\n";
    yaml += duration("deadline", deadline);
    yaml += duration("lifespan", lifespan);
    yaml +=
        "  liveliness: " + std::to_string(liveliness == DDS_LIVELINESS_MANUAL_BY_TOPIC ? 3 : 1) +
        "\n";
    yaml += duration("liveliness_lease_duration", lease);
    yaml += "  avoid_ros_namespace_conventions: false\n";
  }
  return yaml;
}

}  // namespace moth::tools::record
