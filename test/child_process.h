#ifndef ROAM_TEST_CHILD_PROCESS_H
#define ROAM_TEST_CHILD_PROCESS_H

// A process a test starts and always stops, by its PID: on stop(), on destruction
// (a failed assertion leaves the test function), and when the test process itself
// dies (PR_SET_PDEATHSIG), so no master or node outlives its test.
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace roam {
namespace test {

class ChildProcess {
 public:
  /// Starts `argv` (found on PATH) with `env` ("NAME=value") added to this process's
  /// environment. The child leads a process group of its own, so that stopping it
  /// also reaches the children it starts in that group.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env = {}) {
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
    setpgid(pid_, pid_);  // also here: the parent may signal before the child ran
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  pid_t pid() const { return pid_; }

  /// Waits up to `timeout_s` for the child to exit by itself and returns its exit status
  /// (128 + signal when a signal ended it), or nullopt when it still runs then (it is
  /// left running: stop() or the destructor ends it) or had been stopped before.
  std::optional<int> wait(double timeout_s) {
    if (pid_ <= 0) return std::nullopt;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    killpg(pid_, SIGKILL);  // what it left behind in its group
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  /// Sends `sig` to the process group and waits up to `grace_s` for the child to
  /// exit, then kills the group. Returns at once when it was already stopped.
  void stop(int sig = SIGINT, double grace_s = 10.0) {
    if (pid_ <= 0) return;
    killpg(pid_, sig);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
    while (waitpid(pid_, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        killpg(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    killpg(pid_, SIGKILL);  // grandchildren of a leader that exited first
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace test
}  // namespace roam

#endif
