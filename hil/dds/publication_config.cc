#include "hil/dds/publication_config.h"

#include <cerrno>
#include <cstdlib>

#include "hil/config/reader.h"
#include "hil/dds/embedded_config.h"
#include "hil/dds/topic_names.h"

namespace moth::hil::dds {
namespace {

std::string position(const config::Map& entry) {
  const config::Where where = entry.where();
  return entry.file() + ":" + std::to_string(where.mark.line + 1) + ":" +
         std::to_string(where.mark.column + 1);
}

// "f_s_x_N" -> that signal; "0" or "-9.81" -> a constant.
FieldSource field_source(const std::string& text) {
  FieldSource source;
  if (text.empty()) return source;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0' && errno == 0) {
    source.constant = value;
  } else {
    source.signal = text;
  }
  return source;
}

void read_axes(config::Map& entry, const char* key, const char* const (&names)[3], FieldSource* out,
               bool* present = nullptr) {
  auto m = entry.map_if(key);
  if (present != nullptr) *present = m.has_value();
  if (!m) return;
  for (int i = 0; i < 3; ++i) out[i] = field_source(m->string_or(names[i], ""));
  m->done();
}

constexpr const char* kXyz[3] = {"x", "y", "z"};
constexpr const char* kRpy[3] = {"roll", "pitch", "yaw"};

TopicSpec read_topic(config::Map& entry) {
  TopicSpec spec;
  spec.where = position(entry);
  spec.ros_name = entry.string("name");
  if (!spec.ros_name.empty()) {
    if (auto error = ros_topic_name_error(spec.ros_name)) entry.where("name").error(*error);
  }
  const std::string type =
      entry.choice("type", {"geometry_msgs/WrenchStamped", "geometry_msgs/TwistStamped",
                            "geometry_msgs/PoseStamped", "sensor_msgs/JointState"});
  spec.frame_id = entry.string_or("frame_id", spec.frame_id);
  spec.rate_hz = entry.number_or("rate_hz", 0.0, config::Range::positive());
  bool any = false;
  bool present = false;
  if (type == "geometry_msgs/WrenchStamped") {
    spec.kind = MessageKind::kWrenchStamped;
    read_axes(entry, "force", kXyz, &spec.axes[0], &present);
    any = present;
    read_axes(entry, "torque", kXyz, &spec.axes[3], &present);
    any = any || present;
  } else if (type == "geometry_msgs/TwistStamped") {
    spec.kind = MessageKind::kTwistStamped;
    read_axes(entry, "linear", kXyz, &spec.axes[0], &present);
    any = present;
    read_axes(entry, "angular", kXyz, &spec.axes[3], &present);
    any = any || present;
  } else if (type == "geometry_msgs/PoseStamped") {
    spec.kind = MessageKind::kPoseStamped;
    read_axes(entry, "position", kXyz, &spec.axes[0], &present);
    any = present;
    read_axes(entry, "rpy", kRpy, &spec.axes[3], &spec.has_orientation);
    any = any || spec.has_orientation;
  } else if (type == "sensor_msgs/JointState") {
    spec.kind = MessageKind::kJointState;
    if (auto joints = entry.list_if("joints")) {
      for (std::size_t i = 0; i < joints->size(); ++i) {
        config::Map j = joints->map_at(i);
        JointSource joint;
        joint.name = j.string("name");
        joint.position = field_source(j.string_or("position", ""));
        joint.velocity = field_source(j.string_or("velocity", ""));
        joint.effort = field_source(j.string_or("effort", ""));
        j.done();
        spec.joints.push_back(joint);
      }
      any = !spec.joints.empty();
    }
  }
  if (!any && !type.empty()) entry.where().error("expected at least one field for " + type);
  entry.done();
  return spec;
}

PublicationConfig read(config::Document& doc) {
  PublicationConfig out;
  config::Map root = doc.root();
  if (auto topics = root.list_if("topics")) {
    for (std::size_t i = 0; i < topics->size(); ++i) {
      config::Map entry = topics->map_at(i);
      out.topics.push_back(read_topic(entry));
    }
  }
  if (auto s = root.map_if("status")) {
    out.status.cycle_stats_hz =
        s->number_or("cycle_stats_hz", out.status.cycle_stats_hz, config::Range::positive());
    out.status.diagnostics_hz =
        s->number_or("diagnostics_hz", out.status.diagnostics_hz, config::Range::positive());
    s->done();
  }
  if (auto o = root.map_if("operator")) {
    OperatorInputConfig& op = out.operator_input;
    op.ros_name = o->string_or("name", op.ros_name);
    if (auto error = ros_topic_name_error(op.ros_name)) o->where("name").error(*error);
    op.max_force_N = o->number_or("max_force_N", op.max_force_N, config::Range::positive());
    op.max_torque_Nm = o->number_or("max_torque_Nm", op.max_torque_Nm, config::Range::positive());
    op.stale_timeout_s =
        o->number_or("stale_timeout_s", op.stale_timeout_s, config::Range::positive());
    o->done();
  }
  root.done();
  // Two entries for one topic would be two writers of different data on it.
  for (std::size_t i = 0; i < out.topics.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (out.topics[i].ros_name == out.topics[j].ros_name && !out.topics[i].ros_name.empty()) {
        root.where().error("topic " + out.topics[i].ros_name + " is listed twice (" +
                           out.topics[j].where + " and " + out.topics[i].where + ")");
      }
    }
  }
  doc.throw_if_errors();
  return out;
}

}  // namespace

const char* ros_type_name(MessageKind kind) noexcept {
  switch (kind) {
    case MessageKind::kWrenchStamped:
      return "geometry_msgs/WrenchStamped";
    case MessageKind::kTwistStamped:
      return "geometry_msgs/TwistStamped";
    case MessageKind::kPoseStamped:
      return "geometry_msgs/PoseStamped";
    case MessageKind::kJointState:
      return "sensor_msgs/JointState";
  }
  return "?";
}

std::vector<std::string> TopicSpec::signals() const {
  std::vector<std::string> out;
  auto add = [&](const FieldSource& f) {
    if (!f.signal.empty()) out.push_back(f.signal);
  };
  if (kind == MessageKind::kJointState) {
    for (const auto& j : joints) {
      add(j.position);
      add(j.velocity);
      add(j.effort);
    }
  } else {
    for (const auto& a : axes) add(a);
  }
  return out;
}

PublicationConfig read_publication_config(const std::string& path) {
  config::Document doc = config::Document::load(path);
  return read(doc);
}

PublicationConfig parse_publication_config(const std::string& text, const std::string& name) {
  config::Document doc = config::Document::parse(text, name);
  return read(doc);
}

PublicationConfig default_publication_config() {
  return parse_publication_config(kEmbeddedTopicsYaml, "config/dds/topics.yaml");
}

}  // namespace moth::hil::dds
