#include "launch/child_processes.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

namespace legged::launch {

ChildProcesses::~ChildProcesses() { stop_all(); }

Status ChildProcesses::spawn(const std::string& name, const std::vector<std::string>& argv,
                             const std::string& log_path, bool append) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string cannot_run = "error: launcher: cannot run " + argv.at(0) + "\n";
  const int log_flags = O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) return Status::Error("launcher: cannot fork for " + name + ": " + std::strerror(errno));
  if (pid == 0) {
    // Child: die with the launcher, whatever kills it.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the launcher died before prctl
    if (!log_path.empty()) {
      const int fd = open(log_path.c_str(), log_flags, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    execv(args[0], args.data());
    // Only async-signal-safe calls here: the parent has other threads.
    ssize_t ignored = write(STDERR_FILENO, cannot_run.data(), cannot_run.size());
    (void)ignored;
    _exit(127);
  }
  children_.push_back(ChildProcess{name, pid, true, -1, 0, log_path});
  return Status::Ok();
}

std::vector<ChildProcess> ChildProcesses::poll() {
  std::vector<ChildProcess> exited;
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.running = false;
      c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      c.term_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      exited.push_back(c);
    }
  }
  return exited;
}

bool ChildProcesses::signal(const std::string& name, int sig) {
  for (const auto& c : children_) {
    if (c.running && c.name == name) return kill(c.pid, sig) == 0;
  }
  return false;
}

bool ChildProcesses::running(const std::string& name) const {
  for (const auto& c : children_) {
    if (c.running && c.name == name) return true;
  }
  return false;
}

bool ChildProcesses::any_running() const {
  for (const auto& c : children_) {
    if (c.running) return true;
  }
  return false;
}

bool ChildProcesses::wait_all(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    poll();
    if (!any_running()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ChildProcesses::stop_all(std::chrono::milliseconds grace) {
  poll();
  for (const auto& c : children_) {
    if (c.running) {
      kill(c.pid, SIGTERM);
      kill(c.pid, SIGCONT);  // a stopped child (--freeze) acts on SIGTERM only once it runs
    }
  }
  if (!wait_all(grace)) {
    for (const auto& c : children_) {
      if (c.running) kill(c.pid, SIGKILL);
    }
    wait_all(std::chrono::milliseconds(2000));
  }
}

std::string executable_dir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

}  // namespace legged::launch
