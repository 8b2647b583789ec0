// Each moth_msgs .msg file (what ROS tools decode with) and its IDL (what moth writes) declare the
// same fields, in the same order, with the same types: a field added to one but not the other
// would shift every byte after it on the wire.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace moth::hil::dds {
namespace {

namespace fs = std::filesystem;
using Fields = std::vector<std::pair<std::string, std::string>>;  // (ROS type, name)

const fs::path kDdsDir = fs::path(MOTH_SOURCE_DIR) / "hil" / "dds";

Fields read_msg(const fs::path& path) {
  std::ifstream in(path);
  Fields fields;
  static const std::regex kField(R"(^\s*([A-Za-z0-9_/\[\]]+)\s+([a-z][a-z0-9_]*)\s*$)");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, kField))
        << path.string() << ":" << n << ": expected '<type> <name>', got '" << line << "'";
    if (!m.empty()) fields.emplace_back(m[1], m[2]);
  }
  return fields;
}

// An IDL member type in the ROS spelling: pkg::msg::dds_::T_ -> pkg/T, sequence<T> -> T[].
std::string ros_type(const std::string& idl) {
  static const std::regex kSequence(R"(^sequence<\s*(.+?)\s*>$)");
  static const std::regex kNested(R"(^([a-z0-9_]+)::msg::dds_::([A-Za-z0-9]+)_$)");
  std::smatch m;
  if (std::regex_match(idl, m, kSequence)) return ros_type(m[1]) + "[]";
  if (std::regex_match(idl, m, kNested)) return std::string(m[1]) + "/" + std::string(m[2]);
  if (idl == "double") return "float64";
  if (idl == "float") return "float32";
  if (idl == "octet") return "byte";
  if (idl == "boolean") return "bool";
  return idl;  // int32, uint64, string, ... are spelled alike
}

// The members of the one struct in the file, in order.
Fields read_idl_struct(const fs::path& path) {
  std::ifstream in(path);
  Fields fields;
  static const std::regex kMember(R"(^\s*([A-Za-z0-9_:<> ]+?)\s+([a-z][a-z0-9_]*)\s*;\s*$)");
  bool inside = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("struct ") != std::string::npos) {
      inside = true;
      continue;
    }
    if (inside && line.find("};") != std::string::npos) break;
    std::smatch m;
    if (inside && std::regex_match(line, m, kMember)) fields.emplace_back(ros_type(m[1]), m[2]);
  }
  return fields;
}

TEST(DdsMsgIdl, MothMsgsMatchTheirIdl) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kDdsDir / "msg" / "moth_msgs" / "msg")) {
    if (entry.path().extension() != ".msg") continue;
    const fs::path idl =
        kDdsDir / "idl" / "moth_msgs" / "msg" / (entry.path().stem().string() + ".idl");
    ASSERT_TRUE(fs::exists(idl)) << entry.path().string() << ": expected its IDL at " << idl;
    const Fields from_msg = read_msg(entry.path());
    EXPECT_FALSE(from_msg.empty()) << entry.path().string();
    EXPECT_EQ(from_msg, read_idl_struct(idl)) << entry.path().string() << " vs " << idl.string();
    ++checked;
  }
  EXPECT_EQ(checked,
            3);  // CycleStats, ExecutiveState, OperatorInputStatus: raise when one is added
}

// The IDL-to-ROS spelling used above, on each form it handles.
TEST(DdsMsgIdl, IdlTypesInRosSpelling) {
  EXPECT_EQ(ros_type("std_msgs::msg::dds_::Header_"), "std_msgs/Header");
  EXPECT_EQ(ros_type("sequence<double>"), "float64[]");
  EXPECT_EQ(ros_type("sequence<diagnostic_msgs::msg::dds_::KeyValue_>"),
            "diagnostic_msgs/KeyValue[]");
  EXPECT_EQ(ros_type("uint64"), "uint64");
}

}  // namespace
}  // namespace moth::hil::dds
