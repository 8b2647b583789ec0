// check_layers ROOT: prints every include in ROOT/{rt,drivers,control,plant,hil,tools} that breaks
// the layer rules (layer_rules.h) as file:line: #include "...": rule, and exits 1 if there is
// one (0 when the tree is clean, 2 on a usage or read error).
#include <cstdio>
#include <exception>

#include "layer_rules.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SOURCE_ROOT\n", argv[0]);
    return 2;
  }
  try {
    const auto violations = moth::layering::check_tree(argv[1]);
    for (const auto& v : violations) std::printf("%s\n", moth::layering::to_string(v).c_str());
    if (!violations.empty()) {
      std::printf("%zu include(s) break the layer rules\n", violations.size());
      return 1;
    }
    std::printf("layers: no include breaks the rules\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_layers: %s\n", e.what());
    return 2;
  }
}
