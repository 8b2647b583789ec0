#pragma once
// Helpers for the space scenario tests: scenario copies in a private temp folder, with the
// shipped relative paths made absolute so the copy still finds config/.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace moth::hil::space_test {

inline const std::string kConfig = std::string(MOTH_SOURCE_DIR) + "/config";

inline std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "moth-space-test";
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// The shipped scenario `name` with its "../" paths made absolute, then `edits` applied in order,
// written to the temp folder as `out_name` (unique per test: ctest runs tests in parallel).
inline std::string scenario_copy(
    const std::string& name, const std::string& out_name,
    const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = read_text(kConfig + "/scenarios/" + name);
  replace_all(text, "../", kConfig + "/");
  for (const auto& [from, to] : edits) replace_all(text, from, to);
  const std::string path = temp_dir() + "/" + out_name;
  std::ofstream(path) << text;
  return path;
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace moth::hil::space_test
