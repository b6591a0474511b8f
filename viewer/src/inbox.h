#pragma once

#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

#include "viewer_client.h"

namespace inkshape::viewer {

/// The network thread: it blocks on the socket and wakes the UI when frames arrive, so an idle
/// viewer sleeps in glfwWaitEvents (no busy loop, no redraw without a change). It reconnects to a
/// daemon that went away, as the client does.
class Inbox {
 public:
  /// Starts the thread on `client`, which must outlive the inbox.
  explicit Inbox(ViewerClient& client);
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  /// The frames that arrived since the last call, oldest first.
  std::deque<protocol::Frame> take();
  /// Whether the daemon went away since the last call.
  bool take_disconnected() { return disconnected_.exchange(false); }

 private:
  void run();

  ViewerClient& client_;
  std::mutex mutex_;
  std::deque<protocol::Frame> frames_;
  std::atomic<bool> quit_{false}, disconnected_{false};
  std::thread net_;  // last: starts once the rest is ready
};

}  // namespace inkshape::viewer
