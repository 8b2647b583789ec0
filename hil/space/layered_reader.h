#pragma once
// The `file:` + inline-keys layering shared by the space HIL readers (space_config.cc,
// teleop_config.cc): a mapping may hold `file: <path>` (relative to the document it is written
// in), inline keys, or both; the file is read first and the inline keys override it. Errors in
// the file are reported with the file's own file:line:col.
#include <string>

#include "hil/config/reader.h"

namespace moth::hil {

// Applies read(map, document, model) to the root of `file:` (if given), then to `map`.
template <class Model, class Read>
void read_layered(config::Map& map, const config::Document& doc, Model& model, Read read) {
  if (map.has("file")) {
    const std::string path = doc.resolve(map.string("file"));
    config::Document sub = config::Document::load(path);
    config::Map root = sub.root();
    read(root, sub, model);
    root.done();
    sub.throw_if_errors();
  }
  read(map, doc, model);
}

}  // namespace moth::hil
