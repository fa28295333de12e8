#include "stop_request.hpp"

#include <csignal>

namespace ladderflow::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signal_number) {
  g_signal = signal_number;
  std::signal(signal_number, SIG_DFL);
}

}  // namespace

StopRequest::StopRequest() {
  g_signal = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

StopRequest::~StopRequest() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool StopRequest::requested() const { return g_signal != 0; }

}  // namespace ladderflow::cli
