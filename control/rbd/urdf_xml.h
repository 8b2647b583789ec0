#pragma once
// Internal to the URDF loader: the XML-level pass (TinyXML, which urdfdom links anyway) that
// keeps line numbers for messages and names the errors urdfdom reports vaguely or not at all,
// and the capture of urdfdom's console_bridge messages. Configure time; throws UrdfError.
#include <console_bridge/console.h>

#include <map>
#include <string>

namespace moth::control::rbd::urdf_detail {

// Collects urdfdom's console_bridge messages while it parses, so that they end up in our
// exception instead of on stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Line numbers of the <link> and <joint> elements, for messages (urdfdom does not keep them).
struct XmlIndex {
  std::string source;
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;

  [[nodiscard]] std::string at_link(const std::string& name) const {
    return at(link_line, name) + "link '" + name + "'";
  }
  [[nodiscard]] std::string at_joint(const std::string& name) const {
    return at(joint_line, name) + "joint '" + name + "'";
  }

 private:
  [[nodiscard]] std::string at(const std::map<std::string, int>& lines,
                               const std::string& name) const {
    const auto it = lines.find(name);
    if (it == lines.end()) return source + ": ";
    return source + ":" + std::to_string(it->second) + ": ";
  }
};

// First pass over the XML: line numbers, and the errors we can name more precisely than
// urdfdom (joint types; a link that is the child of two joints, which urdfdom silently accepts).
XmlIndex index_xml(const std::string& xml, const std::string& source);

}  // namespace moth::control::rbd::urdf_detail
