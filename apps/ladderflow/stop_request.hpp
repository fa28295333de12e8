// Ctrl-C and SIGTERM (what Slurm and Kubernetes send before they stop a
// job) during a long command: the command finishes the scan at hand,
// writes what it has done and exits 130. A second signal ends it at once.
#pragma once

namespace ladderflow::cli {

// Installs the handlers for the lifetime of the object.
class StopRequest {
 public:
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  bool requested() const;
};

// The exit status of a command stopped that way.
constexpr int kInterruptedStatus = 130;

}  // namespace ladderflow::cli
