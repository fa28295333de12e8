// PCL prints some failures on stderr itself ("Not enough correspondences
// found", when an ICP step finds fewer than three pairs), under --quiet
// too; the nodes here report them in their notes and outputs instead. A
// QuietPcl raises PCL's verbosity threshold while it lives and puts the
// caller's back when the last one ends (nodes may run at once on several
// workers), so a program that embeds ladderflow keeps its own setting.
#pragma once

#include <pcl/console/print.h>

#include <mutex>

namespace ladderflow {

class QuietPcl {
 public:
  QuietPcl() {
    const std::lock_guard<std::mutex> lock(state().mutex);
    if (state().count++ == 0) {
      state().saved = pcl::console::getVerbosityLevel();
      pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    }
  }
  ~QuietPcl() {
    const std::lock_guard<std::mutex> lock(state().mutex);
    if (--state().count == 0) pcl::console::setVerbosityLevel(state().saved);
  }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  struct State {
    std::mutex mutex;
    int count = 0;
    pcl::console::VERBOSITY_LEVEL saved = pcl::console::L_INFO;
  };
  static State& state() {
    static State s;
    return s;
  }
};

}  // namespace ladderflow
