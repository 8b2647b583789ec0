#pragma once
// Shared by the DDS tests that run the executive: a domain id per test process, the shipped
// loopback configuration, hils2 variants, child processes.
#include <dds/dds.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace moth::hil::dds::test {

inline const std::string kSource = MOTH_SOURCE_DIR;

// Each gtest case runs as its own ctest process, possibly in parallel with others: a domain id
// per process keeps their discovery apart (ids 1..200; Cyclone's port mapping allows <= 232).
inline dds_domainid_t test_domain_id() { return 1 + static_cast<dds_domainid_t>(getpid() % 200); }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

// The shipped loopback configuration, as a stock Cyclone DDS peer would be given it.
inline std::string loopback_xml() { return read_text(kSource + "/config/dds/loopback.xml"); }

inline std::string temp_dir(const std::string& name) {
  const std::string dir = std::filesystem::temp_directory_path().string() + "/moth-dds-" +
                          std::to_string(getpid()) + "-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// hils2 with relative paths made absolute, `operator_yaml` for its operator section, the given
// duration, and an RT set-up that needs no privileges.
inline std::string hils2_variant(const std::string& path, const std::string& operator_yaml,
                                 double duration_s, const std::string& extra_edits_from = "",
                                 const std::string& extra_edits_to = "") {
  std::string text = read_text(kSource + "/config/scenarios/hils2.yaml");
  replace_all(text, "../", kSource + "/config/");
  text = text.substr(0, text.find("\noperator:\n") + 1) + operator_yaml + "\n";
  replace_all(text, "duration_s: 40", "duration_s: " + std::to_string(duration_s));
  replace_all(text, "  clock: stepped\n",
              "  clock: stepped\n  rt: {lock_memory: false, priority: 0, heap_reserve_MB: 0}\n");
  if (!extra_edits_from.empty()) replace_all(text, extra_edits_from, extra_edits_to);
  return write_file(path, text);
}

// Bounded polling for what Cyclone's threads or a child process deliver; the bound is far above
// what they take, so only a real failure runs into it.
inline bool wait_until(const std::function<bool()>& done, double timeout_s = 20.0) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

// A child process with stdout and stderr in files. Under ThreadSanitizer the child (a TSan
// build of moth) gets the libddsc suppressions through TSAN_OPTIONS.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& out_path,
        const std::string& err_path)
      : out_path_(out_path), err_path_(err_path) {
#if defined(__SANITIZE_THREAD__)
    setenv("TSAN_OPTIONS", ("suppressions=" + kSource + "/tests/tsan.supp").c_str(), 1);
#endif
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      (void)wait(0.0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] bool started() const noexcept { return pid_ > 0; }
  [[nodiscard]] bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return !exited_;
  }
  // Exit code, or -1 when the child is still running after timeout_s.
  int wait(double timeout_s) {
    wait_until([&] { return !running(); }, timeout_s);
    return exited_ ? code_ : -1;
  }
  [[nodiscard]] std::string out() const { return read_text(out_path_); }
  [[nodiscard]] std::string err() const { return read_text(err_path_); }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int code_ = -1;
  std::string out_path_, err_path_;
};

}  // namespace moth::hil::dds::test
