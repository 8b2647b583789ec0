#pragma once
// The DDS types moth's recorder and console can subscribe to: the idlc-generated descriptors of
// hil/dds/idl, keyed by the DDS type name a writer announces in DCPSPublication
// ("geometry_msgs::msg::dds_::WrenchStamped_").

#include <dds/dds.h>

#include <string>

namespace moth::tools::record {

// nullptr for a type moth has no idlc type for.
const dds_topic_descriptor_t* descriptor_for(const std::string& dds_type_name);

}  // namespace moth::tools::record
