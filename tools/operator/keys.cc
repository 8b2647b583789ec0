#include "tools/operator/keys.h"

#include <cstdlib>

namespace moth::tools::op {
namespace {

bool arrow(char c, KeyCode& code) {
  switch (c) {
    case 'A':
      code = KeyCode::kUp;
      return true;
    case 'B':
      code = KeyCode::kDown;
      return true;
    case 'C':
      code = KeyCode::kRight;
      return true;
    case 'D':
      code = KeyCode::kLeft;
      return true;
    default:
      return false;
  }
}

}  // namespace

std::vector<Key> KeyParser::feed(const char* data, std::size_t size) {
  pending_.append(data, size);
  std::vector<Key> keys;
  std::size_t i = 0;
  while (i < pending_.size()) {
    const char c = pending_[i];
    if (c != '\x1b') {
      keys.push_back({KeyCode::kChar, false, c});
      ++i;
      continue;
    }
    // An escape sequence: ESC [ params final, or ESC O final.
    if (i + 1 >= pending_.size()) break;  // wait for the rest
    const char kind = pending_[i + 1];
    if (kind != '[' && kind != 'O') {  // ESC then an ordinary key (alt+key): ESC, then the key
      keys.push_back({KeyCode::kChar, false, '\x1b'});
      ++i;
      continue;
    }
    std::size_t j = i + 2;
    while (j < pending_.size() &&
           ((pending_[j] >= '0' && pending_[j] <= '9') || pending_[j] == ';'))
      ++j;
    if (j >= pending_.size()) break;  // incomplete
    const std::string params = pending_.substr(i + 2, j - i - 2);
    const char final = pending_[j];
    i = j + 1;
    KeyCode code{};
    if (arrow(final, code)) {
      int modifier = 1;
      if (const auto semi = params.find(';'); semi != std::string::npos)
        modifier = std::atoi(params.c_str() + semi + 1);
      keys.push_back({code, modifier > 1 && ((modifier - 1) & 1) != 0, 0});
    } else if (kind == '[' && final >= 'a' && final <= 'd' && params.empty()) {
      arrow(static_cast<char>(final - 'a' + 'A'), code);  // rxvt shift+arrow
      keys.push_back({code, true, 0});
    } else if (final == '~' && (params.rfind("5", 0) == 0 || params.rfind("6", 0) == 0)) {
      const bool shift = params.find(";2") != std::string::npos;
      keys.push_back({params[0] == '5' ? KeyCode::kPageUp : KeyCode::kPageDown, shift, 0});
    }
    // Any other sequence (function keys, focus events) is consumed and ignored.
  }
  pending_.erase(0, i);
  return keys;
}

std::vector<Key> KeyParser::flush() {
  std::vector<Key> keys;
  if (pending_ == "\x1b") keys.push_back({KeyCode::kChar, false, '\x1b'});
  pending_.clear();
  return keys;
}

}  // namespace moth::tools::op
