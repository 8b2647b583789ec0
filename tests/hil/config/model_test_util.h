#pragma once
// Helpers for the model reader tests: files in a private temp folder, read with one reader.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hil/config/reader.h"
#include "tests/common/temp_file.h"

namespace moth::hil::config::test {

inline std::string temp_dir() { return moth::test::temp_folder("moth-model-readers-test"); }

inline std::string write_file(const std::string& name, const std::string& text) {
  return moth::test::write_temp_file("moth-model-readers-test", name, text);
}

// Writes `text` as `name`, reads its root mapping with read(root, doc), closes it (unknown keys)
// and returns every error recorded: the file's and those of the files it refers to.
template <class Read>
std::vector<std::string> errors_of(const std::string& name, const std::string& text, Read read) {
  Document doc = Document::load(write_file(name, text));
  Map root = doc.root();
  read(root, doc);
  root.done();
  return doc.errors();
}

}  // namespace moth::hil::config::test
