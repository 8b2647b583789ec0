#pragma once
// Keys from a terminal in raw mode: bytes to key events. Arrow keys arrive as escape sequences,
// ESC [ A..D (or ESC O A..D in application cursor mode); with a modifier as ESC [ 1 ; m A..D,
// where m - 1 is a bit set (1 shift, 2 alt, 4 ctrl), as xterm and tmux send them; rxvt sends
// shift+arrow as ESC [ a..d. Page Up/Down are ESC [ 5 ~ / ESC [ 6 ~.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace moth::tools::op {

enum class KeyCode { kUp, kDown, kLeft, kRight, kPageUp, kPageDown, kChar };

struct Key {
  KeyCode code;
  bool shift = false;
  char ch = 0;  // for kChar
  bool operator==(const Key&) const = default;
};

// Feeds bytes as read(2) returns them; a sequence split over two reads is completed by the
// next feed. An ESC followed by nothing for one feed is returned as the character ESC.
class KeyParser {
 public:
  std::vector<Key> feed(const char* data, std::size_t size);
  // A lone ESC still pending (the user pressed Escape): flush it as a key.
  std::vector<Key> flush();

 private:
  std::string pending_;
};

}  // namespace moth::tools::op
