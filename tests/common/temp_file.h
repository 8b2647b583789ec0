#pragma once
// Files a test writes for a reader to load: one folder per suite under the system's temporary
// directory, so that suites running at once (ctest -j) do not overwrite each other's files.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace moth::test {

// The folder (created if missing), e.g. temp_folder("moth-fit-test").
inline std::string temp_folder(const std::string& folder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Writes `text` as folder/name and returns the path; throws when the file cannot be written.
inline std::string write_temp_file(const std::string& folder, const std::string& name,
                                   const std::string& text) {
  const std::string path = temp_folder(folder) + "/" + name;
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

}  // namespace moth::test
