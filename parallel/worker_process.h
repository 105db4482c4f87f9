#pragma once
/// \file Work in forked child processes: clm's only form of parallelism.
/// CGAL's polygon operations on circle segments are not safe to run from two
/// threads even on const operands (CGAL issue 6141; clm crashed that way, see
/// issue 7), and region.cpp is built with CGAL_HAS_NO_THREADS (the lazy
/// kernel's per-value std::call_once cost a futex syscall each, a third of
/// the run time), so parallel work goes to processes: after the fork a child
/// shares nothing with its parent and talks to it only in lines of text.

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace clm {

/// A child process that answers requests: for each line the parent sends,
/// it replies with one line, serve(request). It starts with a copy of the
/// parent's memory, so serve may use anything the parent had built.
class WorkerProcess {
 public:
  using Serve = std::function<std::string(const std::string& request)>;
  explicit WorkerProcess(const Serve& serve);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// False when the child could not be started or has died.
  bool alive() const { return pid_ > 0; }
  /// Sends a request (one line, no newline in it); false if the child is gone.
  bool send(const std::string& request);
  /// The reply to the oldest unanswered request, or nothing if the child died
  /// (it is then reaped and `alive()` turns false).
  std::optional<std::string> receive();
  /// The index of a worker in `workers` (null entries are skipped) whose
  /// reply is ready, or that has died so that receive() returns at once,
  /// waiting until there is one. Nothing when none of them is alive.
  static std::optional<std::size_t> wait_for_any(const std::vector<WorkerProcess*>& workers);

 private:
  void stop();

  pid_t pid_ = -1;
  int channel_ = -1;  ///< our end of a socket pair
  std::string pending_;  ///< bytes read past the last reply
};

}  // namespace clm
