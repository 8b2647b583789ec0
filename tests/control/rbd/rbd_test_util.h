#pragma once
// Shared by the control/rbd tests: the models every oracle runs on, random states, and
// finite-difference helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "control/rbd/configuration.h"
#include "control/rbd/data.h"
#include "control/rbd/model.h"
#include "control/rbd/urdf_loader.h"

namespace moth::control::rbd::testing {

inline std::string test_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/tests/control/rbd/urdf/" + name + ".urdf";
}

inline std::string robot_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/config/robots/" + name + ".urdf";
}

// A test model is a URDF path, optionally followed by "|regularize": loaded with
// massless_joints: regularize instead of the default lock.
constexpr const char* kRegularizeSuffix = "|regularize";

inline std::string model_file(const std::string& param) { return param.substr(0, param.find('|')); }

inline UrdfOptions model_options(const std::string& param) {
  UrdfOptions options;
  if (param.find(kRegularizeSuffix) != std::string::npos) {
    options.massless_joints = MasslessJoints::kRegularize;
  }
  return options;
}

// Models that ODE can simulate too (every body has mass and a positive definite inertia): the
// hand-written test shapes, the hand with its massless thumb both locked and regularised, and
// the humanoids (authored separately in config/robots/).
inline std::vector<std::string> ode_model_paths() {
  return {test_urdf("pendulum"), test_urdf("double_pendulum"),
          test_urdf("branched"), test_urdf("chain"),
          test_urdf("hand"),     test_urdf("hand") + kRegularizeSuffix,
          robot_urdf("hrp2"),    robot_urdf("hrp2a")};
}

// A user's own robots: MOTH_EXTRA_URDFS="/path/a.urdf:/path/b.urdf|regularize" appends those
// files (each optionally with the "|regularize" suffix above) to the models every rbd oracle
// runs on, so a new robot can be checked without editing the tests. Empty entries are ignored.
constexpr const char* kExtraUrdfsVariable = "MOTH_EXTRA_URDFS";

inline std::vector<std::string> extra_model_paths() {
  std::vector<std::string> paths;
  const char* value = std::getenv(kExtraUrdfsVariable);
  if (value == nullptr) return paths;
  const std::string list(value);
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(':', begin), list.size());
    if (end > begin) paths.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  return paths;
}

inline bool is_extra_model(const std::string& param) {
  for (const std::string& extra : extra_model_paths()) {
    if (extra == param) return true;
  }
  return false;
}

// Every model the rbd oracles run on: the above, models only rbd accepts (a massless link
// between two joints and a body of point masses; ros_extras, whose mesh collision the ODE plant
// refuses), and the files of MOTH_EXTRA_URDFS.
inline std::vector<std::string> all_model_paths() {
  std::vector<std::string> paths = ode_model_paths();
  paths.push_back(test_urdf("point_masses"));
  paths.push_back(test_urdf("ros_extras"));
  for (const std::string& extra : extra_model_paths()) paths.push_back(extra);
  return paths;
}

// gtest names allow [A-Za-z0-9_] only: a user's "ur5-robot.urdf" becomes "extra_ur5_robot", and
// the prefix keeps it apart from a fixture of the same stem. Two extras with the same stem get
// their position appended.
inline std::string model_label(const ::testing::TestParamInfo<std::string>& info) {
  std::string stem = std::filesystem::path(model_file(info.param)).stem().string();
  if (is_extra_model(info.param)) {
    for (char& c : stem) {
      if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
    }
    stem = "extra_" + stem + "_" + std::to_string(info.index);
  }
  return model_options(info.param).massless_joints == MasslessJoints::kRegularize
             ? stem + "_regularize"
             : stem;
}

// Loads the parameter's model, or skips when a humanoid file of config/robots/ is not there. A
// file the user named in MOTH_EXTRA_URDFS must be there: its absence fails the test.
class ModelTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string file = model_file(GetParam());
    if (!std::filesystem::exists(file)) {
      if (is_extra_model(GetParam())) {
        FAIL() << file << " (from " << kExtraUrdfsVariable << ") does not exist";
      }
      GTEST_SKIP() << file << " is absent (config/robots/ is authored separately)";
    }
    model_ = load_urdf_file(file, model_options(GetParam()));
  }
  Model model_;
};

// The frames where the tests weld virtual masses: the soles and hands of the humanoids, else
// the link frame of every leaf body (support = first, target = last, or the root if alone).
inline std::vector<int> end_frames(const Model& model) {
  std::vector<int> frames;
  for (const char* name : {"r_sole", "l_sole", "r_hand", "l_hand"}) {
    if (frame_index(model, name) >= 0) frames.push_back(frame_index(model, name));
  }
  if (!frames.empty()) return frames;
  for (int b = 1; b < model.nbodies; ++b) {
    if (model.subtree_end[static_cast<std::size_t>(b)] == b + 1) {
      frames.push_back(model.body_link_frame[static_cast<std::size_t>(b)]);
    }
  }
  return frames;
}

// Joint positions uniform in their limits (continuous: +-pi); a random base pose.
inline Eigen::VectorXd random_configuration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q(model.nq);
  for (int k = 0; k < 3; ++k) q[k] = unit(rng);
  Eigen::Vector4d quat(unit(rng), unit(rng), unit(rng), unit(rng));
  q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < model.njoints; ++j) {
    const JointLimits& lim = model.limits[static_cast<std::size_t>(j)];
    const double lo = std::isfinite(lim.lower) ? lim.lower : -M_PI;
    const double hi = std::isfinite(lim.upper) ? lim.upper : M_PI;
    q[7 + j] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
  }
  return q;
}

inline Eigen::VectorXd random_vector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x(n);
  for (int k = 0; k < n; ++k) x[k] = scale * unit(rng);
  return x;
}

// The rotation vector of R (log map), for orientation differences.
inline Vector3 log3(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

inline Eigen::VectorXd integrated(const Model& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, double dt) {
  Eigen::VectorXd out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

}  // namespace moth::control::rbd::testing
