#include "tools/record/ros2msg.h"

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tools/record/msg_table.h"

namespace moth::tools::record {
namespace {

struct Field {
  std::string type;  // primitive ("float64") or full message name
  std::string name;
  bool is_array = false;
  std::size_t fixed = 0;  // > 0: T[N]; 0 with is_array: sequence T[] or T[<=N]
};

// Primitive sizes in CDR; strings are handled apart.
const std::map<std::string, std::size_t>& primitive_sizes() {
  static const std::map<std::string, std::size_t> sizes = {
      {"bool", 1},   {"byte", 1},    {"char", 1},   {"int8", 1},   {"uint8", 1},
      {"int16", 2},  {"uint16", 2},  {"int32", 4},  {"uint32", 4}, {"int64", 8},
      {"uint64", 8}, {"float32", 4}, {"float64", 8}};
  return sizes;
}

bool is_string(const std::string& type) {
  return type == "string" || type.rfind("string<=", 0) == 0;
}

std::string package_of(const std::string& full) { return full.substr(0, full.find('/')); }

// "Point" in geometry_msgs -> geometry_msgs/msg/Point; "std_msgs/Header" -> std_msgs/msg/Header.
std::string resolve(const std::string& type, const std::string& package) {
  if (primitive_sizes().count(type) != 0 || is_string(type)) return type;
  const std::size_t slash = type.find('/');
  if (slash == std::string::npos) return package + "/msg/" + type;
  if (type.find('/', slash + 1) != std::string::npos) return type;
  return type.substr(0, slash) + "/msg/" + type.substr(slash + 1);
}

const std::vector<Field>& fields_of(const std::string& full) {
  static std::map<std::string, std::vector<Field>> cache;
  if (auto it = cache.find(full); it != cache.end()) return it->second;
  const auto& texts = msg_texts();
  const auto text = texts.find(full);
  if (text == texts.end()) throw std::invalid_argument(full + ": no .msg definition");
  std::vector<Field> fields;
  std::istringstream lines(text->second);
  std::string line;
  int line_no = 0;
  while (std::getline(lines, line)) {
    ++line_no;
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type, name;
    if (!(words >> type)) continue;
    if (!(words >> name)) {
      throw std::invalid_argument(full + ".msg:" + std::to_string(line_no) +
                                  ": expected 'TYPE NAME', got '" + line + "'");
    }
    if (name.find('=') != std::string::npos) continue;  // a constant, not on the wire
    Field f;
    f.name = name;
    if (const std::size_t bracket = type.find('['); bracket != std::string::npos) {
      f.is_array = true;
      const std::string inside = type.substr(bracket + 1, type.size() - bracket - 2);
      if (!inside.empty() && inside.rfind("<=", 0) != 0) f.fixed = std::stoul(inside);
      type = type.substr(0, bracket);
    }
    f.type = resolve(type, package_of(full));
    fields.push_back(f);
  }
  return cache.emplace(full, std::move(fields)).first->second;
}

void collect_dependencies(const std::string& full, std::vector<std::string>& order,
                          std::set<std::string>& seen) {
  for (const Field& f : fields_of(full)) {
    if (primitive_sizes().count(f.type) != 0 || is_string(f.type)) continue;
    if (!seen.insert(f.type).second) continue;
    order.push_back(f.type);
    collect_dependencies(f.type, order, seen);
  }
}

// Reads plain CDR: each primitive aligned to its size from the start of the body (after the
// 4-byte encapsulation header), little or big endian as the header says.
class CdrReader {
 public:
  CdrReader(const std::string& type, std::span<const uint8_t> cdr) : type_(type), cdr_(cdr) {
    if (cdr.size() < 4) fail("shorter than the 4-byte encapsulation header");
    if (cdr[0] != 0 || (cdr[1] != 0 && cdr[1] != 1)) {
      fail("encapsulation " + std::to_string(cdr[0]) + "," + std::to_string(cdr[1]) +
           ": expected plain CDR (0,0 or 0,1)");
    }
    little_ = cdr[1] == 1;
    pos_ = 4;
  }
  std::string primitive(const std::string& t, std::size_t size) {
    align(size);
    need(size);
    uint64_t raw = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const uint64_t byte = cdr_[pos_ + i];
      raw |= little_ ? byte << (8 * i) : byte << (8 * (size - 1 - i));
    }
    pos_ += size;
    char text[40];
    if (t == "float64") {
      double d;
      std::memcpy(&d, &raw, 8);
      std::snprintf(text, sizeof(text), "%.17g", d);
    } else if (t == "float32") {
      float f;
      const auto r32 = static_cast<uint32_t>(raw);
      std::memcpy(&f, &r32, 4);
      std::snprintf(text, sizeof(text), "%.9g", static_cast<double>(f));
    } else if (t == "bool") {
      return raw != 0 ? "true" : "false";
    } else if (t[0] == 'i') {  // signed: sign-extend from `size` bytes
      const int shift = 64 - 8 * static_cast<int>(size);
      const auto s = static_cast<int64_t>(raw << shift) >> shift;
      std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(s));
    } else {
      std::snprintf(text, sizeof(text), "%llu", static_cast<unsigned long long>(raw));
    }
    return text;
  }
  uint32_t length() { return static_cast<uint32_t>(std::stoul(primitive("uint32", 4))); }
  std::string string() {
    const uint32_t n = length();  // includes the terminating NUL
    need(n);
    if (n == 0) fail("string length 0 (a CDR string carries at least its NUL)");
    std::string s(reinterpret_cast<const char*>(cdr_.data() + pos_), n - 1);
    pos_ += n;
    return s;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(type_ + ": CDR byte " + std::to_string(pos_) + ": " + what);
  }

 private:
  void align(std::size_t a) { pos_ = 4 + (pos_ - 4 + a - 1) / a * a; }
  void need(std::size_t n) const {
    if (pos_ + n > cdr_.size()) fail("needs " + std::to_string(n) + " more bytes, sample ends");
  }
  std::string type_;
  std::span<const uint8_t> cdr_;
  std::size_t pos_ = 0;
  bool little_ = true;
};

void flatten(const std::string& type, const std::string& prefix, CdrReader& in, FlatSample& out) {
  auto one = [&](const std::string& t, const std::string& name) {
    if (is_string(t)) {
      out.emplace_back(name, in.string());
    } else if (auto p = primitive_sizes().find(t); p != primitive_sizes().end()) {
      out.emplace_back(name, in.primitive(t, p->second));
    } else {
      flatten(t, name + ".", in, out);
    }
  };
  for (const Field& f : fields_of(type)) {
    const std::string name = prefix + f.name;
    if (!f.is_array) {
      one(f.type, name);
      continue;
    }
    const std::size_t n = f.fixed > 0 ? f.fixed : in.length();
    if (n > (1u << 24)) in.fail(name + ": sequence of " + std::to_string(n) + " elements");
    for (std::size_t i = 0; i < n; ++i) one(f.type, name + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

std::optional<std::string> ros_type_from_dds(const std::string& dds) {
  const std::string marker = "::msg::dds_::";
  const std::size_t at = dds.find(marker);
  if (at == std::string::npos || at == 0 || dds.size() < at + marker.size() + 2 ||
      dds.back() != '_') {
    return std::nullopt;
  }
  const std::string package = dds.substr(0, at);
  const std::string type = dds.substr(at + marker.size(), dds.size() - at - marker.size() - 1);
  if (package.find(':') != std::string::npos || type.find(':') != std::string::npos)
    return std::nullopt;
  return package + "/msg/" + type;
}

bool has_msg_definition(const std::string& ros_type) {
  try {
    std::vector<std::string> order;
    std::set<std::string> seen;
    collect_dependencies(ros_type, order, seen);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

std::string ros2msg_schema(const std::string& ros_type) {
  std::vector<std::string> order;
  std::set<std::string> seen{ros_type};
  collect_dependencies(ros_type, order, seen);
  std::string text = msg_texts().at(ros_type);
  for (const std::string& dep : order) {
    if (!text.empty() && text.back() != '\n') text += '\n';
    // "MSG: pkg/Type" (without /msg/), the form rosbag2 writes.
    const std::string short_name = package_of(dep) + "/" + dep.substr(dep.rfind('/') + 1);
    text += std::string(80, '=') + "\nMSG: " + short_name + "\n" + msg_texts().at(dep);
  }
  return text;
}

FlatSample flatten_cdr(const std::string& ros_type, std::span<const uint8_t> cdr) {
  CdrReader in(ros_type, cdr);
  FlatSample out;
  flatten(ros_type, "", in, out);
  return out;
}

}  // namespace moth::tools::record
