// A child process for the two-process tests: fork + execv with its stdout on a pipe.
// The destructor kills (SIGKILL) and reaps a child still running, so no test leaves one.
#pragma once

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace aw::comms::dds::testing {

inline std::string build_path(const std::string& relative) {
  return std::string(AW_BINARY_DIR) + "/" + relative;
}

class ChildProcess {
 public:
  // env: variables set in the child only, e.g. {"CYCLONEDDS_URI", "file://..."}.
  explicit ChildProcess(std::vector<std::string> argv,
                        const std::vector<std::pair<std::string, std::string>>& env = {}) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
      std::vector<char*> args;
      for (std::string& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    close(fds[1]);
    out_ = fds[0];
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (!exit_code_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
  }

  pid_t pid() const { return pid_; }

  // Reads stdout until a line equal to `line` arrives (true) or the time is up (false).
  bool wait_for_line(const std::string& line, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      for (std::size_t pos; (pos = pending_.find('\n')) != std::string::npos;) {
        const std::string got = pending_.substr(0, pos);
        output_ += pending_.substr(0, pos + 1);
        pending_.erase(0, pos + 1);
        if (got == line) return true;
      }
      if (!read_some(deadline)) return false;
    }
  }

  // Waits for the child to exit and returns its exit code (128 + signal if killed), with
  // everything it printed in output(); nothing if it is still running after `timeout`.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (read_some(deadline)) {
    }
    output_ += pending_;
    pending_.clear();
    while (!exit_code_ && std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    return exit_code_;
  }

  void signal(int sig) const { kill(pid_, sig); }
  const std::string& output() const { return output_; }

 private:
  // Appends what stdout has until the deadline; false at end of file or timeout.
  bool read_some(std::chrono::steady_clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{out_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(out_, buf, sizeof buf);
    if (n <= 0) return false;
    pending_.append(buf, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  std::string pending_;
  std::string output_;
  std::optional<int> exit_code_;
};

}  // namespace aw::comms::dds::testing
