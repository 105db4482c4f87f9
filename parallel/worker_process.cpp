#include "parallel/worker_process.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace clm {

namespace {

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    // MSG_NOSIGNAL: writing to a dead peer fails instead of raising SIGPIPE.
    const ssize_t n = ::send(fd, text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// One line from fd (without its newline), using and refilling `pending`;
/// nothing at end of file or on error.
std::optional<std::string> read_line(int fd, std::string& pending) {
  for (;;) {
    const auto end = pending.find('\n');
    if (end != std::string::npos) {
      std::string line = pending.substr(0, end);
      pending.erase(0, end + 1);
      return line;
    }
    char buffer[1 << 16];
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    pending.append(buffer, static_cast<std::size_t>(n));
  }
}

/// The child's side: answer until the parent hangs up. It leaves with
/// _exit, so it neither flushes stdio buffers copied from the parent nor
/// runs the parent's atexit handlers.
[[noreturn]] void serve_forever(int channel, const WorkerProcess::Serve& serve) {
  int status = 0;
  try {
    std::string pending;
    while (const auto request = read_line(channel, pending)) {
      if (!write_all(channel, serve(*request) + "\n")) {
        status = 1;
        break;
      }
    }
  } catch (...) {
    status = 1;
  }
  ::_exit(status);
}

}  // namespace

WorkerProcess::WorkerProcess(const Serve& serve) {
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, ends) != 0) return;
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ends[0]);
    serve_forever(ends[1], serve);
  }
  ::close(ends[1]);
  if (pid < 0) {
    ::close(ends[0]);
    return;
  }
  pid_ = pid;
  channel_ = ends[0];
}

WorkerProcess::~WorkerProcess() { stop(); }

bool WorkerProcess::send(const std::string& request) {
  if (!alive()) return false;
  if (write_all(channel_, request + "\n")) return true;
  stop();
  return false;
}

std::optional<std::string> WorkerProcess::receive() {
  if (!alive()) return std::nullopt;
  auto line = read_line(channel_, pending_);
  if (!line) stop();
  return line;
}

std::optional<std::size_t> WorkerProcess::wait_for_any(const std::vector<WorkerProcess*>& workers) {
  std::vector<pollfd> fds;
  std::vector<std::size_t> index;
  for (std::size_t k = 0; k < workers.size(); ++k) {
    if (workers[k] == nullptr || !workers[k]->alive()) continue;
    if (workers[k]->pending_.find('\n') != std::string::npos) return k;
    fds.push_back({workers[k]->channel_, POLLIN, 0});
    index.push_back(k);
  }
  if (fds.empty()) return std::nullopt;
  for (;;) {
    const int n = ::poll(fds.data(), fds.size(), -1);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return index.front();  // let receive() find out
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents != 0) return index[i];
    }
  }
}

void WorkerProcess::stop() {
  if (!alive()) return;
  // shutdown, not only close: children forked later hold copies of this
  // end, and the child must see end of file all the same.
  ::shutdown(channel_, SHUT_RDWR);
  ::close(channel_);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

}  // namespace clm
