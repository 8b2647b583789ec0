#pragma once
// The include rules of moth's layers, checked on the source tree by the `layering` tests:
//
//   rt <- drivers <- control <- plant <- hil <- tools
//
// 1. A file may include its own layer and the layers below it, never one above: control never
//    includes plant, hil or tools; rt includes only rt.
// 2. plant may use control's math and models, never its controllers (teleop laws, QP, motion
//    generators, delay-time compensation): a plant file may include only the control
//    subsystems in kPlantMayUse, and those subsystems may include, within control, only each
//    other, so a controller cannot be reached through them either.
// 3. rt uses the standard library (and the OS) only: no third-party headers in rt.
//
// A project include is #include "layer/..." or #include <layer/...> with layer one of the six;
// includes without a layer prefix (a file next to the includer) are not checked.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace moth::layering {

// The layers, lowest first. A layer's index is its rank.
inline constexpr std::string_view kLayers[] = {"rt", "drivers", "control", "plant", "hil", "tools"};

// control subsystems plant may include: the 6-vectors, poses and rotation conversions
// (control/math) and the rigid-body model with its URDF reader (control/rbd). Not
// control/payload: the payload is the virtual half of the rig, computed by the executive, and no
// plant model needs it.
inline constexpr std::string_view kPlantMayUse[] = {"control/math", "control/rbd"};

// Third-party include prefixes that rt may not use (rule 3).
inline constexpr std::string_view kNotInRt[] = {
    "Eigen/", "unsupported/Eigen", "yaml-cpp/", "urdf",  "ode/", "CLI/",
    "dds/",   "benchmark/",        "gtest/",    "gmock/"};

struct Violation {
  std::string file;     // relative to the scanned root, '/' separators
  int line{};           // 1-based
  std::string include;  // the included path as written, with its quotes or brackets
  std::string rule;     // which rule, in words
};

// The rule `include` (the text between the quotes or brackets) breaks when written in `file`
// (a path relative to the root, e.g. "plant/rig/slave_arm.cc"), or nullopt when it is allowed.
// `angle` says whether it was written <...>.
[[nodiscard]] std::optional<std::string> check_include(std::string_view file,
                                                       std::string_view include, bool angle);

// Every violation in the .h and .cc files under root/{rt,drivers,control,plant,hil,tools}, in
// path then line order. Throws std::runtime_error when a file cannot be read or there is none
// (a wrong root would otherwise pass as clean).
[[nodiscard]] std::vector<Violation> check_tree(const std::filesystem::path& root);

// "file:line: #include "x": rule".
[[nodiscard]] std::string to_string(const Violation& v);

}  // namespace moth::layering
