// moth plot RUN_DIR [--out DIR]: the thesis' figures of a run, drawn by tools/plot/moth_plot.py
// (python3-matplotlib, installed by tools/setup). The script does the work; this command finds
// the interpreter and the script and passes its exit status on (2: bad input).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tools/cli/commands.h"

extern char** environ;

namespace moth::cli {
namespace {

struct PlotArgs {
  std::string run_dir;
  std::string out_dir;
};

std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

int plot(const PlotArgs& args) {
  // Debian's interpreter, where python3-matplotlib is installed, even when another python3
  // (a virtualenv, pyenv) comes first on PATH; MOTH_PYTHON overrides it.
  const std::string python =
      env_or("MOTH_PYTHON", access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3");
  const std::string script = env_or("MOTH_PLOT_SCRIPT", MOTH_PLOT_SCRIPT);
  std::vector<std::string> argv_s = {python, script, args.run_dir};
  if (!args.out_dir.empty()) {
    argv_s.push_back("--out");
    argv_s.push_back(args.out_dir);
  }
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    std::fprintf(stderr,
                 "moth plot: cannot start %s (%s); tools/setup installs python3-matplotlib\n",
                 python.c_str(), std::strerror(rc));
    return 2;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::fprintf(stderr, "moth plot: %s ended by signal %d\n", script.c_str(), WTERMSIG(status));
  return 1;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Draw the thesis' figures (PNG) of a space HIL or humanoid push/pull run from its log.csv");
  cmd->add_option("run_dir", args->run_dir, "A folder moth run wrote (summary.json, log.csv)")
      ->required();
  cmd->add_option("--out", args->out_dir, "Where to write the PNG files (default: RUN_DIR)");
  cmd->callback([args] {
    const int code = plot(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace moth::cli
