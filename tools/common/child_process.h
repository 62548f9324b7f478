// A program run as a child process, its stdout and stderr in a log file: the
// one way radbias-throughput starts radbias-service and the end-to-end tests
// (tests/service/) start the service, the replay, the gateway and the echo.
#pragma once

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace radbias::tools {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // Runs args[0] (a path, not searched in PATH) with args[1..], output to
  // log_path (truncated). The child dies with the thread that started it
  // (PR_SET_PDEATHSIG), so that no run leaves one behind. When the program
  // cannot be started, started() is false and the log says why.
  ChildProcess(std::string name, std::vector<std::string> args, std::string log_path)
      : name_(std::move(name)), log_path_(std::move(log_path)) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    // Everything the child needs is made before fork: between fork and exec
    // a child of a threaded process may only make async-signal-safe calls.
    const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int exec_error[2] = {-1, -1};  // the child's errno if exec fails; closed by a good exec
    if (log < 0 || argv[0] == nullptr || ::pipe2(exec_error, O_CLOEXEC) != 0) {
      if (log >= 0) ::close(log);
      return;
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
      ::dup2(log, 1);
      ::dup2(log, 2);
      ::execv(argv[0], argv.data());
      const int error = errno;
      [[maybe_unused]] const ssize_t written = ::write(exec_error[1], &error, sizeof error);
      ::_exit(127);
    }
    ::close(log);
    ::close(exec_error[1]);
    if (pid < 0) {
      ::close(exec_error[0]);
      return;
    }
    int error = 0;
    ssize_t got = 0;
    do {
      got = ::read(exec_error[0], &error, sizeof error);
    } while (got < 0 && errno == EINTR);
    ::close(exec_error[0]);
    if (got == static_cast<ssize_t>(sizeof error)) {  // exec failed: nothing runs
      ::waitpid(pid, nullptr, 0);
      std::ofstream(log_path_, std::ios::app)
          << name_ << ": cannot run " << args[0] << ": " << std::strerror(error) << "\n";
      return;
    }
    pid_ = pid;
  }
  // Stops it if it is still running: SIGTERM, and SIGKILL after the grace
  // of set_stop_grace (by default at once, as when the host loses power).
  ~ChildProcess() { stop(stop_grace_); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void set_stop_grace(std::chrono::milliseconds grace) { stop_grace_ = grace; }

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  bool running() {
    if (pid_ <= 0 || status_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      status_ = status;
      return false;
    }
    return true;
  }
  // The exit code, or nothing if it did not exit (or died by a signal)
  // within the timeout.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const Clock::time_point deadline = Clock::now() + timeout;
    while (running() && Clock::now() < deadline) std::this_thread::sleep_for(kPoll);
    if (running() || !status_ || !WIFEXITED(*status_)) return std::nullopt;
    return WEXITSTATUS(*status_);
  }
  // SIGKILL: no clean shutdown, as when the host loses power. True once it is reaped.
  bool kill_now(std::chrono::milliseconds timeout) {
    if (running()) ::kill(pid_, SIGKILL);
    const Clock::time_point deadline = Clock::now() + timeout;
    while (running() && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return !running();
  }
  // SIGTERM, and the exit code if it then exits within the timeout.
  std::optional<int> terminate(std::chrono::milliseconds timeout) {
    if (running()) ::kill(pid_, SIGTERM);
    return wait_exit(timeout);
  }
  // SIGTERM, then SIGKILL after the timeout. True if it was not running or
  // exited on SIGTERM.
  bool stop(std::chrono::milliseconds timeout) {
    if (!running()) return true;
    ::kill(pid_, SIGTERM);
    const Clock::time_point deadline = Clock::now() + timeout;
    while (running() && Clock::now() < deadline) std::this_thread::sleep_for(kPoll);
    if (!running()) return true;
    kill_now(std::chrono::seconds(10));
    return false;
  }

  // How it ended, for a message: "exited with status 1", "killed by signal 9".
  std::string describe_exit() {
    if (running()) return "still running";
    if (!status_) return "not started";
    if (WIFEXITED(*status_)) return "exited with status " + std::to_string(WEXITSTATUS(*status_));
    if (WIFSIGNALED(*status_)) return "killed by signal " + std::to_string(WTERMSIG(*status_));
    return "ended";
  }
  std::string output() const {
    std::ifstream in(log_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string describe() const { return name_ + " said:\n" + output(); }

 private:
  static constexpr std::chrono::milliseconds kPoll{20};  // between two looks at the child

  std::string name_;
  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::chrono::milliseconds stop_grace_{0};
};

}  // namespace radbias::tools
