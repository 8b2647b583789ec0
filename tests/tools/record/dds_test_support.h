#pragma once
// What the tests of moth's DDS tools share: a loopback-only Cyclone config in CYCLONEDDS_URI (so
// the moth child processes use it too), a domain id per test process, waiting with a bound, and
// starting and reaping a moth child process.
#include <dds/dds.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace moth::test {

// Loopback only, no multicast, unicast discovery to this host (participant index auto).
inline constexpr const char* kLoopbackConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

// ctest runs each case as its own process, maybe in parallel: one domain per process. Ids are
// bounded by Cyclone's port mapping (7400 + 250 * id).
inline int test_domain_id() { return 1 + static_cast<int>(getpid() % 200); }

inline void use_loopback_config() { setenv("CYCLONEDDS_URI", kLoopbackConfig, 1); }

// Discovery and delivery take milliseconds on loopback; the bound only catches a real failure.
inline bool wait_until(const std::function<bool()>& done, double seconds = 20.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

inline uint32_t matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t s{};
  dds_get_publication_matched_status(writer, &s);
  return s.current_count;
}

inline uint32_t matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t s{};
  dds_get_subscription_matched_status(reader, &s);
  return s.current_count;
}

// Starts `args` (argv[0] is the program path); returns the pid, or -1.
inline pid_t spawn(std::vector<std::string> args, const std::string& stdout_path = "") {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_path.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The child's exit status, or -1 (killed, or still running after `seconds`: then it is killed).
inline int wait_exit(pid_t pid, double seconds = 60.0) {
  int status = 0;
  const bool exited = wait_until([&] { return waitpid(pid, &status, WNOHANG) == pid; }, seconds);
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace moth::test
