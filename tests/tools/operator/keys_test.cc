// The console's key handling: terminal escape sequences to keys (split reads included), and keys
// to the commanded force with its steps and bound.
#include "tools/operator/keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tools/operator/force_command.h"

namespace moth::tools::op {
namespace {

std::vector<Key> parse(const std::string& bytes) {
  KeyParser p;
  return p.feed(bytes.data(), bytes.size());
}

TEST(OperatorKeys, ArrowsWithAndWithoutShift) {
  EXPECT_EQ(
      parse("\x1b[A\x1b[B\x1b[C\x1b[D"),
      (std::vector<Key>{{KeyCode::kUp}, {KeyCode::kDown}, {KeyCode::kRight}, {KeyCode::kLeft}}));
  EXPECT_EQ(parse("\x1bOC"), (std::vector<Key>{{KeyCode::kRight}}));           // application mode
  EXPECT_EQ(parse("\x1b[1;2C"), (std::vector<Key>{{KeyCode::kRight, true}}));  // xterm shift
  EXPECT_EQ(parse("\x1b[1;6D"), (std::vector<Key>{{KeyCode::kLeft, true}}));   // ctrl+shift
  EXPECT_EQ(parse("\x1b[1;5D"), (std::vector<Key>{{KeyCode::kLeft, false}}));  // ctrl only
  EXPECT_EQ(parse("\x1b[c"), (std::vector<Key>{{KeyCode::kRight, true}}));     // rxvt shift
  EXPECT_EQ(parse("\x1b[5~\x1b[6~"), (std::vector<Key>{{KeyCode::kPageUp}, {KeyCode::kPageDown}}));
  EXPECT_EQ(parse("q"), (std::vector<Key>{{KeyCode::kChar, false, 'q'}}));
  EXPECT_TRUE(parse("\x1b[15~").empty());  // F5: consumed, ignored
}

TEST(OperatorKeys, ASequenceSplitAcrossReadsIsCompleted) {
  KeyParser p;
  EXPECT_TRUE(p.feed("\x1b", 1).empty());
  EXPECT_TRUE(p.feed("[1;", 3).empty());
  EXPECT_EQ(p.feed("2A", 2), (std::vector<Key>{{KeyCode::kUp, true}}));
  EXPECT_TRUE(p.feed("\x1b", 1).empty());
  EXPECT_EQ(p.flush(), (std::vector<Key>{{KeyCode::kChar, false, '\x1b'}}));  // a lone Escape
}

TEST(OperatorForce, StepsShiftStepsZeroAndBound) {
  const ForceCommandModel model{0.5, 5.0, 8.0};
  ForceCommand c;
  EXPECT_TRUE(apply_key(model, {KeyCode::kRight}, c));
  EXPECT_TRUE(apply_key(model, {KeyCode::kRight, true}, c));
  EXPECT_DOUBLE_EQ(c.force_N[0], 5.5);
  apply_key(model, {KeyCode::kRight, true}, c);
  EXPECT_DOUBLE_EQ(c.force_N[0], 8.0);  // clamped to the bound
  apply_key(model, {KeyCode::kDown}, c);
  apply_key(model, {KeyCode::kPageUp, true}, c);
  EXPECT_DOUBLE_EQ(c.force_N[1], -0.5);
  EXPECT_DOUBLE_EQ(c.force_N[2], 5.0);
  apply_key(model, {KeyCode::kUp}, c);
  EXPECT_EQ(c.force_N[1], 0.0);
  EXPECT_FALSE(std::signbit(c.force_N[1]));  // shown as +0.00, not -0.00
  EXPECT_FALSE(apply_key(model, {KeyCode::kChar, false, 'x'}, c));
  EXPECT_TRUE(apply_key(model, {KeyCode::kChar, false, ' '}, c));
  EXPECT_EQ(c.force_N[0], 0.0);
  EXPECT_EQ(c.force_N[2], 0.0);
}

}  // namespace
}  // namespace moth::tools::op
