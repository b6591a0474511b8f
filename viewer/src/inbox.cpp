#include "inbox.h"

#include <chrono>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace inkshape::viewer {

Inbox::Inbox(ViewerClient& client) : client_(client), net_([this] { run(); }) {}

Inbox::~Inbox() {
  quit_ = true;
  net_.join();
}

std::deque<protocol::Frame> Inbox::take() {
  std::deque<protocol::Frame> frames;
  std::lock_guard lock(mutex_);
  frames.swap(frames_);
  return frames;
}

void Inbox::run() {
  while (!quit_) {
    if (!client_.ensure_connected()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      continue;
    }
    if (!client_.wait_readable(250)) continue;
    auto frames = client_.poll();
    if (client_.take_disconnected()) disconnected_ = true;
    {
      std::lock_guard lock(mutex_);
      for (auto& f : frames) frames_.push_back(std::move(f));
    }
    glfwPostEmptyEvent();
  }
}

}  // namespace inkshape::viewer
