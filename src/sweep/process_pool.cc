#include "sweep/process_pool.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <fmt/format.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace wiresim::sweep {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t index = 0;
  Clock::time_point start;
};

// Writes the whole buffer, as far as the descriptor takes it (async-signal-safe).
void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

// Starts the task; the pid, or -1 with outcome.error set. The child reports a failed chdir,
// open or exec through a close-on-exec pipe, so a task that did not start is told apart from a
// program that exited with 127.
pid_t start(const ProcessTask& task, ProcessOutcome& outcome) {
  if (task.argv.empty()) {
    outcome.error = "no program to run";
    return -1;
  }
  std::vector<char*> argv;
  for (const std::string& a : task.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string cwd = task.cwd.string();
  const std::string log = task.log.string();
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    outcome.error = fmt::format("cannot create a pipe: {}", std::strerror(errno));
    return -1;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    outcome.error = fmt::format("cannot start a process: {}", std::strerror(errno));
    ::close(report[0]);
    ::close(report[1]);
    return -1;
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    ::close(report[0]);
    // A pool that is killed takes its children with it instead of leaving them running.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // it died before prctl
    int step = 0;
    const auto fail = [&](int which) {
      const int err = errno;
      const int message[2] = {which, err};
      write_all(report[1], reinterpret_cast<const char*>(message), sizeof message);
      ::_exit(127);
    };
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) fail(step);
    step = 1;
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out < 0) fail(step);
    const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (in < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0) fail(step);
    step = 2;
    ::execv(argv[0], argv.data());
    fail(step);
  }
  ::close(report[1]);
  int message[2] = {0, 0};
  std::size_t got = 0;
  while (got < sizeof message) {
    const ssize_t n =
        ::read(report[0], reinterpret_cast<char*>(message) + got, sizeof message - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(report[0]);
  if (got == sizeof message) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    static const char* const kWhat[] = {"cannot enter the folder", "cannot open the log",
                                        "cannot execute"};
    const int which = message[0] >= 0 && message[0] <= 2 ? message[0] : 2;
    const std::string& subject = which == 0 ? cwd : which == 1 ? log : task.argv[0];
    outcome.error = fmt::format("{} '{}': {}", kWhat[which], subject, std::strerror(message[1]));
    return -1;
  }
  outcome.started = true;
  return pid;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

std::vector<ProcessOutcome> run_processes(
    const std::vector<ProcessTask>& tasks, int parallel,
    const std::function<void(std::size_t, const ProcessOutcome&)>& on_done) {
  std::vector<ProcessOutcome> outcomes(tasks.size());
  const std::size_t limit = parallel < 1 ? 1 : static_cast<std::size_t>(parallel);
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const auto finish = [&](std::size_t index) {
    if (on_done) on_done(index, outcomes[index]);
  };
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && running.size() < limit) {
      const std::size_t index = next++;
      const Clock::time_point t0 = Clock::now();
      const pid_t pid = start(tasks[index], outcomes[index]);
      if (pid < 0) {
        outcomes[index].seconds = seconds_since(t0);
        finish(index);
        continue;
      }
      running.emplace(pid, Running{index, t0});
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      // ECHILD: our children are gone (someone else reaped them); nothing more to wait for.
      for (const auto& [p, r] : running) {
        outcomes[r.index].error = "its exit status was lost";
        outcomes[r.index].seconds = seconds_since(r.start);
        finish(r.index);
      }
      running.clear();
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    ProcessOutcome& outcome = outcomes[it->second.index];
    outcome.seconds = seconds_since(it->second.start);
    if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
    const std::size_t index = it->second.index;
    running.erase(it);
    finish(index);
  }
  return outcomes;
}

}  // namespace wiresim::sweep
