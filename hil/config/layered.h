#pragma once
// The `file:` + inline-keys layering of the model readers: a mapping may hold `file: <path>`
// (relative to the document it is written in), inline keys, or both; the file is read first and
// the inline keys override it.
//   payload: {file: ../payloads/payload-4500kg.yaml, mass_kg: 4000}
// The file's errors are collected with the document's, each with the file's own file:line:col;
// a file that cannot be opened is reported at the `file:` key that names it.
#include <optional>
#include <string>

#include "hil/config/reader.h"

namespace moth::hil::config {

// Applies read(map, document, keys) to the root of `file:` (if given), then to `map`. Returns
// false when the file was named but could not be read (already reported): a caller then does
// not report the keys it lacks as missing, they may well be in that file.
template <class Keys, class Read>
bool read_layered(Map& map, const Document& doc, Keys& keys, Read read) {
  bool complete = true;
  if (map.has("file")) {
    const Where at = map.where("file");
    const std::string written = map.string("file");
    std::optional<Document> sub;
    if (!written.empty()) sub = doc.include(written, at);
    if (sub) {
      Map root = sub->root();
      read(root, *sub, keys);
      root.done();
    } else {
      complete = false;
    }
  }
  read(map, doc, keys);
  return complete;
}

}  // namespace moth::hil::config
