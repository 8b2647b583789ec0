#include "tools/record/known_types.h"

#include <map>

#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "moth_msgs/msg/CycleStats.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "sensor_msgs/msg/JointState.h"

namespace moth::tools::record {

const dds_topic_descriptor_t* descriptor_for(const std::string& dds_type_name) {
  // The descriptors' m_typename is the DDS type name, so the table cannot disagree with idlc.
  static const std::map<std::string, const dds_topic_descriptor_t*> table = [] {
    std::map<std::string, const dds_topic_descriptor_t*> t;
    for (const dds_topic_descriptor_t* d :
         {&geometry_msgs_msg_dds__WrenchStamped__desc, &geometry_msgs_msg_dds__PoseStamped__desc,
          &geometry_msgs_msg_dds__TwistStamped__desc, &sensor_msgs_msg_dds__JointState__desc,
          &diagnostic_msgs_msg_dds__DiagnosticArray__desc, &moth_msgs_msg_dds__CycleStats__desc,
          &moth_msgs_msg_dds__ExecutiveState__desc}) {
      t.emplace(d->m_typename, d);
    }
    return t;
  }();
  const auto it = table.find(dds_type_name);
  return it == table.end() ? nullptr : it->second;
}

}  // namespace moth::tools::record
