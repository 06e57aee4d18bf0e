#include "worker_pool.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace dmsnav::eval {
namespace {

constexpr int kThrewStatus = 3;

struct Child {
  pid_t pid{-1};
  int fd{-1};
  std::size_t item{0};
  std::string buffer{};
};

void writeAll(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(4);
    written += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void childMain(int fd, std::size_t item,
                            const std::function<std::string(std::size_t)>& work,
                            unsigned wall_limit_s) {
  std::signal(SIGPIPE, SIG_DFL);
  if (wall_limit_s > 0) alarm(wall_limit_s);
  int status = 0;
  std::string line;
  try {
    line = work(item);
  } catch (const std::exception& e) {
    line = e.what();
    status = kThrewStatus;
  } catch (...) {
    line = "unknown exception";
    status = kThrewStatus;
  }
  writeAll(fd, line + "\n");
  ::close(fd);
  // _exit: the child must not run the parent's atexit handlers or flush its stdio buffers.
  _exit(status);
}

Child spawn(std::size_t item, const std::function<std::string(std::size_t)>& work,
            unsigned wall_limit_s) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], item, work, wall_limit_s);
  }
  ::close(fds[1]);
  return Child{pid, fds[0], item, {}};
}

std::string describeStatus(int status, unsigned wall_limit_s) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string text = "episode crashed: killed by signal " + std::to_string(sig) + " (" +
                       std::string(strsignal(sig)) + ")";
    if (sig == SIGALRM) {
      text += ", over the per-episode wall-clock limit of " + std::to_string(wall_limit_s) + " s";
    }
    return text;
  }
  if (WIFEXITED(status)) {
    return "episode process exited with status " + std::to_string(WEXITSTATUS(status));
  }
  return "episode process ended abnormally";
}

WorkerReport finish(Child& child, unsigned wall_limit_s) {
  ::close(child.fd);
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  WorkerReport report;
  report.item = child.item;
  const bool has_line = !child.buffer.empty() && child.buffer.back() == '\n';
  std::string line = has_line ? child.buffer.substr(0, child.buffer.size() - 1) : std::string();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && has_line) {
    report.ok = true;
    report.line = std::move(line);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kThrewStatus && has_line) {
    report.failure = "episode threw: " + line;
  } else {
    report.failure = describeStatus(status, wall_limit_s);
  }
  return report;
}

/// Reads what is available; true when the child closed its end.
bool drain(Child& child) {
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(child.fd, chunk, sizeof chunk);
    if (n > 0) {
      child.buffer.append(chunk, static_cast<std::size_t>(n));
      if (static_cast<std::size_t>(n) < sizeof chunk) return false;
      continue;
    }
    if (n == 0) return true;
    if (errno == EINTR) continue;
    return true;  // a read error ends this child like EOF; finish() reports its status
  }
}

}  // namespace

int onlineCores() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

void runForked(const std::vector<std::size_t>& items,
               const std::function<std::string(std::size_t)>& work,
               const std::function<void(const WorkerReport&)>& done,
               const WorkerPoolOptions& options) {
  const std::size_t jobs = static_cast<std::size_t>(options.jobs > 0 ? options.jobs : 1);
  std::vector<Child> running;
  std::size_t next = 0;
  auto last_tick = std::chrono::steady_clock::now();
  while (next < items.size() || !running.empty()) {
    while (running.size() < jobs && next < items.size()) {
      running.push_back(spawn(items[next++], work, options.wall_limit_s));
    }
    std::vector<pollfd> fds;
    for (const Child& child : running) fds.push_back(pollfd{child.fd, POLLIN, 0});
    const int timeout_ms = static_cast<int>(options.tick_s * 1000.0);
    const int ready = ::poll(fds.data(), fds.size(), timeout_ms > 0 ? timeout_ms : 250);
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll failed");
    for (std::size_t i = running.size(); i-- > 0;) {
      if (ready <= 0 || fds[i].revents == 0) continue;
      if (!drain(running[i])) continue;
      const WorkerReport report = finish(running[i], options.wall_limit_s);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      done(report);
    }
    const auto now = std::chrono::steady_clock::now();
    if (options.tick && std::chrono::duration<double>(now - last_tick).count() >= options.tick_s) {
      options.tick();
      last_tick = now;
    }
  }
}

}  // namespace dmsnav::eval
