#include "RunPlots.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <vector>

namespace sph::scenes {

namespace {

#ifndef SPH_TOOLS_DIR
#define SPH_TOOLS_DIR "tools"
#endif

/// Debian's python3 (where python3-matplotlib installs) before the PATH's.
std::string python() {
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

/// Runs `argv` with its stdout discarded; its exit status, or -1.
int runQuietly(const std::vector<std::string>& argv) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, STDOUT_FILENO);
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool writeRunPlots(const std::string& scene, const std::filesystem::path& folder) {
  const std::string script = std::string(SPH_TOOLS_DIR) + "/plot_run.py";
  if (::access(script.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "%s: no plots: %s is missing\n", scene.c_str(), script.c_str());
    return false;
  }
  const int status = runQuietly({python(), script, folder.string()});
  if (status == 0) {
    std::printf("%s: plots against the reference in %s\n", scene.c_str(), (folder / "plots").string().c_str());
    return true;
  }
  // The script said why on stderr (no matplotlib: 3, no reference: 4); 127: no Python.
  if (status == 127 || status < 0) std::fprintf(stderr, "%s: no plots: python3 could not be run\n", scene.c_str());
  return false;
}

}  // namespace sph::scenes
