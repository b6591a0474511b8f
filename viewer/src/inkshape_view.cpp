// inkshape-view: shows what inkshaped serves (docs/protocol.md): parts, live ink, status. Orbit
// with the left mouse button or the arrow keys, pan with the right button, zoom with the wheel
// or +/-; R resets to the sketching view; U/Y undo/redo; E asks the daemon to export.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

#include "inkshape/viewer/ink_image.h"
#include "renderer.h"
#include "status_text.h"
#include "viewer_client.h"

namespace {

using namespace inkshape;

struct State {
  viewer::Camera camera;
  bool dirty = true;  // redraw on the next turn of the loop
  bool dragging = false, panning = false;
  double last_x = 0, last_y = 0;
  viewer::ViewerClient* client = nullptr;
};

int write_screenshot(int w, int h, const std::string& path) {
  viewer::Image img;
  img.width = w;
  img.height = h;
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(w) * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  img.rgb.resize(raw.size());
  for (int y = 0; y < h; ++y)  // GL's first row is the bottom one
    std::copy_n(raw.data() + static_cast<std::size_t>(h - 1 - y) * w * 3, static_cast<std::size_t>(w) * 3,
                img.rgb.data() + static_cast<std::size_t>(y) * w * 3);
  if (auto r = viewer::write_png(img, path); !r) {
    std::fprintf(stderr, "inkshape-view: %s\n", r.error().message.c_str());
    return 1;
  }
  std::fprintf(stderr, "inkshape-view: wrote %s\n", path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshape-view: shows the parts, live ink and status that inkshaped serves"};
  std::string socket = protocol::default_socket_path(), screenshot, size = "1024x768";
  double timeout = 60;
  bool no_grid = false;
  std::vector<double> orbit;
  app.add_option("--socket", socket, "the daemon's Unix socket")->capture_default_str();
  app.add_option("--screenshot", screenshot, "write the view as PNG once a scene has arrived (the final one of a replay, if it comes), then exit");
  app.add_option("--timeout", timeout, "with --screenshot: give up after this many seconds without a scene")->capture_default_str();
  app.add_option("--size", size, "window (and canvas) size WxH")->capture_default_str();
  app.add_flag("--no-grid", no_grid, "no ground grid, shadows or status line (for silhouette comparisons)");
  app.add_option("--orbit", orbit, "start orbited by YAW PITCH degrees (default: the sketching view)")->expected(2);
  CLI11_PARSE(app, argc, argv);
  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16) {
    std::fprintf(stderr, "inkshape-view: --size needs WxH\n");
    return 2;
  }
  if (!glfwInit()) {
    std::fprintf(stderr, "inkshape-view: cannot initialize GLFW (no display? run under Xvfb: xvfb-run inkshape-view ...)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, screenshot.empty() ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, "inkshape", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "inkshape-view: cannot open an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  int code = 0;
  {
    viewer::Renderer renderer;
    viewer::StatusText status_line;
    viewer::ViewerClient client(socket);
    State state;
    state.client = &client;
    if (orbit.size() == 2) {
      state.camera.yaw = orbit[0];
      state.camera.pitch = orbit[1];
    }
    glfwSetWindowUserPointer(window, &state);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
      auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
      glfwGetCursorPos(w, &s->last_x, &s->last_y);
      if (button == GLFW_MOUSE_BUTTON_LEFT) s->dragging = action == GLFW_PRESS;
      if (button == GLFW_MOUSE_BUTTON_RIGHT) s->panning = action == GLFW_PRESS;
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
      auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
      const double dx = x - s->last_x, dy = y - s->last_y;
      if (s->dragging || s->panning) s->dirty = true;
      s->last_x = x;
      s->last_y = y;
      if (s->dragging) {
        s->camera.yaw += dx * 0.4;
        s->camera.pitch = std::clamp(s->camera.pitch + dy * 0.4, -89.0, 89.0);
      } else if (s->panning) {
        int ww, wh;
        glfwGetWindowSize(w, &ww, &wh);
        const double unit = 6.0 / s->camera.zoom / std::max(ww, 1);
        s->camera.pan += Eigen::Vector2d(-dx * unit, dy * unit);
      }
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
      auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
      s->camera.zoom = std::clamp(s->camera.zoom * std::pow(1.1, dy), 0.1, 20.0);
      s->dirty = true;
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_RELEASE) return;
      auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
      s->dirty = true;
      using K = protocol::Command::Kind;
      switch (key) {
        case GLFW_KEY_LEFT: s->camera.yaw -= 5; break;
        case GLFW_KEY_RIGHT: s->camera.yaw += 5; break;
        case GLFW_KEY_UP: s->camera.pitch = std::max(-89.0, s->camera.pitch - 5); break;
        case GLFW_KEY_DOWN: s->camera.pitch = std::min(89.0, s->camera.pitch + 5); break;
        case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: s->camera.zoom *= 1.1; break;
        case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: s->camera.zoom /= 1.1; break;
        case GLFW_KEY_R: s->camera = {}; break;
        case GLFW_KEY_U: s->client->send(protocol::Command{K::undo, ""}); break;
        case GLFW_KEY_Y: s->client->send(protocol::Command{K::redo, ""}); break;
        case GLFW_KEY_E: s->client->send(protocol::Command{K::export_scene, ""}); break;
        case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
        default: break;
      }
    });

    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { static_cast<State*>(glfwGetWindowUserPointer(w))->dirty = true; });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { static_cast<State*>(glfwGetWindowUserPointer(w))->dirty = true; });

    // The network thread blocks on the socket and wakes the UI when frames arrive, so an idle
    // viewer sleeps in glfwWaitEvents (no busy loop, no redraw without a change).
    std::mutex inbox_mutex;
    std::deque<protocol::Frame> inbox;
    std::atomic<bool> quit{false}, disconnected{false};
    std::thread net([&] {
      while (!quit) {
        if (!client.ensure_connected()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(250));
          continue;
        }
        if (!client.wait_readable(250)) continue;
        auto frames = client.poll();
        if (client.take_disconnected()) disconnected = true;
        {
          std::lock_guard lock(inbox_mutex);
          for (auto& f : frames) inbox.push_back(std::move(f));
        }
        glfwPostEmptyEvent();
      }
    });

    std::string status = "connecting to " + socket;
    bool have_scene = false, final_scene = false;
    const auto start = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window)) {
      if (screenshot.empty()) glfwWaitEvents();
      else glfwWaitEventsTimeout(0.25);  // also watch the timeout
      std::deque<protocol::Frame> frames;
      {
        std::lock_guard lock(inbox_mutex);
        frames.swap(inbox);
      }
      if (!frames.empty()) state.dirty = true;
      for (const auto& f : frames) {
        if (auto* m = std::get_if<protocol::MeshFrame>(&f)) renderer.set_mesh(*m);
        else if (auto* r = std::get_if<protocol::Remove>(&f)) renderer.remove(r->part);
        else if (auto* i = std::get_if<protocol::Ink>(&f)) renderer.ink(*i);
        else if (auto* ov = std::get_if<protocol::Overlay>(&f)) renderer.overlay(*ov);
        else if (auto* st = std::get_if<protocol::StatusMessage>(&f)) status = st->mode + ": " + st->text;
        else if (std::holds_alternative<protocol::Hello>(f)) status = "connected";
        else if (auto* e = std::get_if<protocol::SceneEnd>(&f)) {
          have_scene = true;
          final_scene = final_scene || e->input_ended;
        }
      }
      if (disconnected.exchange(false)) {
        state.dirty = true;
        if (!final_scene) status = "daemon gone (" + client.last_error() + "); reconnecting";
        if (!screenshot.empty() && have_scene) final_scene = true;  // the last scene it sent
        else renderer.clear();
      }
      if (state.dirty || (!screenshot.empty() && final_scene)) {
        state.dirty = false;
        glfwSetWindowTitle(window, ("inkshape - " + status).c_str());
        int fw, fh;
        glfwGetFramebufferSize(window, &fw, &fh);
        renderer.draw(state.camera, fw, fh, width, height, !no_grid);
        // The status line: left out of silhouette screenshots (--no-grid), which compare pixels.
        if (!no_grid) status_line.draw(status, fw, fh);
        if (!screenshot.empty() && final_scene) {
          code = write_screenshot(fw, fh, screenshot);
          break;
        }
        glfwSwapBuffers(window);
      }
      if (!screenshot.empty() &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout) {
        std::fprintf(stderr, "inkshape-view: no scene within %.0f s (%s)\n", timeout, status.c_str());
        code = 1;
        break;
      }
    }
    quit = true;
    net.join();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}
