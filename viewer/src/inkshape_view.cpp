// inkshape-view: shows what inkshaped serves (docs/protocol.md): parts, live ink, status. Orbit
// with the left mouse button or the arrow keys, pan with the right button, zoom with the wheel
// or +/-; R resets to the sketching view; U/Y undo/redo; E asks the daemon to export; contour
// mode: M switches mode, C completes, A cycles alternatives, and the left button on a handle
// drags a hidden control point (seed §3.8).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GL_GLEXT_PROTOTYPES
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <CLI/CLI.hpp>
#include <GL/gl.h>

#include "inkshape/util/allocator_policy.h"
#include "inkshape/util/config_lines.h"
#include "inkshape/util/text_file.h"
#include "inkshape/viewer/camera.h"
#include "inkshape/viewer/ink_image.h"
#include "inkshape/viewer/overlay_handles.h"

#include "inbox.h"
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
  std::uint16_t daemon_version = 0;   // from its hello: commands it knows (docs/protocol.md)
  Eigen::Vector2i canvas{1024, 768};  // px, the daemon's (--size)
  protocol::Overlay overlay;          // the last one the daemon sent: its handles can be dragged
  /// A handle being dragged: where its control point was (canvas px), and the press's offset from it.
  std::optional<Eigen::Vector2d> handle_from;
  Eigen::Vector2d handle_offset = Eigen::Vector2d::Zero();
  std::optional<Eigen::Matrix3d> sent_rotation;  // the orbit the daemon was last told of
};

/// Tells a daemon of version 4 or later the orbit when it changed (protocol camera frame), so that
/// pen strokes land in the view shown; it coalesces an orbit's frames. True when it was sent.
bool send_camera(State& s) {
  const Eigen::Matrix3d r = s.camera.rotation();
  if (s.daemon_version < 4 || s.sent_rotation == r) return false;
  protocol::ViewCamera c;
  for (int i = 0; i < 9; ++i) c.rotation[static_cast<std::size_t>(i)] = static_cast<float>(r(i / 3, i % 3));
  s.client->send(c);
  s.sent_rotation = r;
  return true;
}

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

struct ViewerOptions {
  std::string socket = protocol::default_socket_path();
  std::string screenshot;
  std::string size = "1024x768";
  double timeout = 60;
  bool no_grid = false;
  bool fullscreen = false;  // kiosks: the primary monitor, whole
  std::string config;       // the kiosk config (it reads `fullscreen` and `socket`)
  std::vector<double> orbit;
  int width = 0, height = 0;  // from size
};

/// Registers the command line; the size is checked after parsing (parse_size).
void add_options(CLI::App& app, ViewerOptions& o) {
  app.add_option("--socket", o.socket, "the daemon's Unix socket")->capture_default_str();
  app.add_option("--screenshot", o.screenshot,
                 "write the view as PNG once a scene has arrived (the final one of a replay, if it comes), then exit");
  app.add_option("--timeout", o.timeout, "with --screenshot: give up after this many seconds without a scene")
      ->capture_default_str();
  app.add_option("--size", o.size, "window (and canvas) size WxH")->capture_default_str();
  app.add_flag("--no-grid", o.no_grid, "no ground grid, shadows or status line (for silhouette comparisons)");
  app.add_option("--orbit", o.orbit, "start orbited by YAW PITCH degrees (default: the sketching view)")->expected(2);
  app.add_flag("--fullscreen", o.fullscreen, "fill the primary monitor (kiosks)");
  app.add_option("--config", o.config,
                 "kiosk config file (the daemon's; the viewer reads its `fullscreen` and `socket` keys)");
}

/// The viewer's keys of a kiosk config: `fullscreen = true|false` and `socket`. The other keys
/// are the daemon's, which checks them; the command line wins over the file.
Expected<void> apply_config(const std::string& path, ViewerOptions& o, bool socket_given, bool fullscreen_given) {
  auto text = util::read_text_file(path);
  if (!text) return text.error();
  auto lines = util::parse_config_lines(*text, path, {.trailing_comments = true});
  if (!lines) return lines.error();
  for (const util::ConfigLine& line : *lines) {
    if (line.key == "socket" && !socket_given) o.socket = line.value;
    if (line.key != "fullscreen" || fullscreen_given) continue;
    const std::optional<bool> on = util::parse_config_bool(line.value);
    if (!on) return make_error(path + ":" + std::to_string(line.number) + ": fullscreen needs true or false");
    o.fullscreen = *on;
  }
  return Ok{};
}

Expected<void> parse_size(ViewerOptions& o) {
  if (std::sscanf(o.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16)
    return make_error("--size needs WxH");
  return Ok{};
}

/// An OpenGL 3.3 core window of the options' size (fixed for screenshots).
Expected<GLFWwindow*> open_window(const ViewerOptions& o) {
  if (!glfwInit()) return make_error("cannot initialize GLFW (no display? run under Xvfb: xvfb-run inkshape-view ...)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, o.screenshot.empty() ? GLFW_TRUE : GLFW_FALSE);
  GLFWmonitor* monitor = o.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (o.fullscreen && !mode) {
    glfwTerminate();
    return make_error("--fullscreen: no monitor to fill");
  }
  GLFWwindow* window = mode ? glfwCreateWindow(mode->width, mode->height, "inkshape", monitor, nullptr)
                            : glfwCreateWindow(o.width, o.height, "inkshape", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return make_error("cannot open an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return window;
}

State& state_of(GLFWwindow* w) { return *static_cast<State*>(glfwGetWindowUserPointer(w)); }

/// The canvas point under the cursor position (x, y).
Eigen::Vector2d canvas_at(GLFWwindow* w, const State& s, double x, double y) {
  int ww, wh;
  glfwGetWindowSize(w, &ww, &wh);
  return s.camera.canvas_point({x, y}, {ww, wh}, s.canvas);
}

/// Tells the daemon where the dragged handle is now (protocol version 3).
void send_handle_drag(GLFWwindow* w, const State& s, double x, double y, protocol::HandleDrag::State phase) {
  const Eigen::Vector2d at = canvas_at(w, s, x, y) + s.handle_offset;
  s.client->send(protocol::HandleDrag{static_cast<float>(s.handle_from->x()), static_cast<float>(s.handle_from->y()),
                                      static_cast<float>(at.x()), static_cast<float>(at.y()), phase});
}

/// The left button on a handle of the overlay drags its control point; elsewhere it orbits.
void on_left_button(GLFWwindow* w, State& s, bool pressed) {
  using P = protocol::HandleDrag::State;
  if (!pressed) {
    if (s.handle_from) send_handle_drag(w, s, s.last_x, s.last_y, P::released);
    s.handle_from.reset();
    s.dragging = false;
    return;
  }
  if (s.daemon_version >= 3) {  // an older daemon would drop us for a handle_drag
    int ww, wh;
    glfwGetWindowSize(w, &ww, &wh);
    const Eigen::Vector2d at = canvas_at(w, s, s.last_x, s.last_y);
    // A handle's square, or 8 window px around it when zoomed out.
    const double radius = std::max(6.0, 8.0 / s.camera.window_px_per_canvas_px({ww, wh}, s.canvas));
    s.handle_from = viewer::handle_at(s.overlay, at, radius);
    if (s.handle_from) s.handle_offset = *s.handle_from - at;
  }
  s.dragging = !s.handle_from;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  State& s = state_of(w);
  const double dx = x - s.last_x, dy = y - s.last_y;
  if (s.dragging || s.panning) s.dirty = true;
  s.last_x = x;
  s.last_y = y;
  if (s.handle_from) {
    send_handle_drag(w, s, x, y, protocol::HandleDrag::State::moving);
  } else if (s.dragging) {
    s.camera.yaw += dx * 0.4;
    s.camera.pitch = std::clamp(s.camera.pitch + dy * 0.4, -89.0, 89.0);
  } else if (s.panning) {
    int ww, wh;
    glfwGetWindowSize(w, &ww, &wh);
    const double unit = 6.0 / s.camera.zoom / std::max(ww, 1);
    s.camera.pan += Eigen::Vector2d(-dx * unit, dy * unit);
  }
}

void on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  State& s = state_of(w);
  s.dirty = true;
  using K = protocol::Command::Kind;
  switch (key) {
    case GLFW_KEY_LEFT: s.camera.yaw -= 5; break;
    case GLFW_KEY_RIGHT: s.camera.yaw += 5; break;
    case GLFW_KEY_UP: s.camera.pitch = std::max(-89.0, s.camera.pitch - 5); break;
    case GLFW_KEY_DOWN: s.camera.pitch = std::min(89.0, s.camera.pitch + 5); break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: s.camera.zoom *= 1.1; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: s.camera.zoom /= 1.1; break;
    case GLFW_KEY_R: s.camera = {}; break;
    case GLFW_KEY_U: s.client->send(protocol::Command{K::undo, ""}); break;
    case GLFW_KEY_Y: s.client->send(protocol::Command{K::redo, ""}); break;
    case GLFW_KEY_E: s.client->send(protocol::Command{K::export_scene, ""}); break;
    case GLFW_KEY_M: s.client->send(protocol::Command{K::mode, "next"}); break;
    case GLFW_KEY_A: s.client->send(protocol::Command{K::choose_alternative, "next"}); break;
    case GLFW_KEY_C:  // complete needs a version-2 daemon; an older one would drop us for it
      if (s.daemon_version >= 2) s.client->send(protocol::Command{K::complete, ""});
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    default: break;
  }
}

/// Mouse, wheel and keys move the camera or send commands; any change asks for a redraw.
void install_input(GLFWwindow* window, State& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    State& s = state_of(w);
    glfwGetCursorPos(w, &s.last_x, &s.last_y);
    if (button == GLFW_MOUSE_BUTTON_LEFT) on_left_button(w, s, action == GLFW_PRESS);
    if (button == GLFW_MOUSE_BUTTON_RIGHT) s.panning = action == GLFW_PRESS;
  });
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    State& s = state_of(w);
    s.camera.zoom = std::clamp(s.camera.zoom * std::pow(1.1, dy), 0.1, 20.0);
    s.dirty = true;
  });
  glfwSetKeyCallback(window, on_key);
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { state_of(w).dirty = true; });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { state_of(w).dirty = true; });
}

/// What the daemon has said so far: the status line, and whether a (final) scene has arrived.
struct SceneProgress {
  std::string status;
  bool have_scene = false, final_scene = false;

  void apply(const protocol::Frame& f, viewer::Renderer& renderer) {
    if (auto* m = std::get_if<protocol::MeshFrame>(&f))
      renderer.set_mesh(*m);
    else if (auto* r = std::get_if<protocol::Remove>(&f))
      renderer.remove(r->part);
    else if (auto* i = std::get_if<protocol::Ink>(&f))
      renderer.ink(*i);
    else if (auto* ov = std::get_if<protocol::Overlay>(&f))
      renderer.overlay(*ov);
    else if (auto* st = std::get_if<protocol::StatusMessage>(&f))
      status = st->mode + ": " + st->text;
    else if (std::holds_alternative<protocol::Hello>(f))
      status = "connected";
    else if (auto* e = std::get_if<protocol::SceneEnd>(&f)) {
      have_scene = true;
      final_scene = final_scene || e->input_ended;
    }
  }
};

/// Shows frames as they come until the window closes, or, with --screenshot, until the final
/// scene is drawn (then writes it) or the timeout passes. Returns the exit code.
int render_loop(GLFWwindow* window, const ViewerOptions& o, State& state, viewer::ViewerClient& client) {
  viewer::Renderer renderer;
  viewer::StatusText status_line;
  viewer::Inbox inbox(client);
  SceneProgress progress{"connecting to " + o.socket};
  const bool shooting = !o.screenshot.empty();
  const auto start = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window)) {
    if (shooting)
      glfwWaitEventsTimeout(0.25);  // also watch the timeout
    else
      glfwWaitEvents();
    const std::deque<protocol::Frame> frames = inbox.take();
    if (!frames.empty()) state.dirty = true;
    for (const auto& f : frames) {
      progress.apply(f, renderer);
      if (auto* h = std::get_if<protocol::Hello>(&f)) {
        state.daemon_version = h->version;
        state.sent_rotation.reset();  // a daemon (re)connected: it knows no orbit yet
      }
      if (auto* ov = std::get_if<protocol::Overlay>(&f)) state.overlay = *ov;
    }
    // A screenshot shows the scene the daemon sent after it learnt the orbit (its overlay follows it).
    if (send_camera(state)) progress.final_scene = false;
    if (inbox.take_disconnected()) {
      state.dirty = true;
      if (!progress.final_scene) progress.status = "daemon gone (" + client.last_error() + "); reconnecting";
      if (shooting && progress.have_scene)
        progress.final_scene = true;  // the last scene it sent
      else
        renderer.clear();
    }
    if (state.dirty || (shooting && progress.final_scene)) {
      state.dirty = false;
      glfwSetWindowTitle(window, ("inkshape - " + progress.status).c_str());
      int fw, fh;
      glfwGetFramebufferSize(window, &fw, &fh);
      renderer.draw(state.camera, fw, fh, o.width, o.height, !o.no_grid);
      // The status line: left out of silhouette screenshots (--no-grid), which compare pixels.
      if (!o.no_grid) status_line.draw(progress.status, fw, fh);
      if (shooting && progress.final_scene) return write_screenshot(fw, fh, o.screenshot);
      glfwSwapBuffers(window);
    }
    if (shooting && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > o.timeout) {
      std::fprintf(stderr, "inkshape-view: no scene within %.0f s (%s)\n", o.timeout, progress.status.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  static_cast<void>(inkshape::util::keep_freed_memory());  // speed only: each mesh frame reuses the last one's memory
  CLI::App app{"inkshape-view: shows the parts, live ink and status that inkshaped serves"};
  ViewerOptions o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);
  if (!o.config.empty()) {
    if (auto r = apply_config(o.config, o, app.count("--socket") > 0, app.count("--fullscreen") > 0); !r) {
      std::fprintf(stderr, "inkshape-view: %s\n", r.error().message.c_str());
      return 2;
    }
  }
  if (auto r = parse_size(o); !r) {
    std::fprintf(stderr, "inkshape-view: %s\n", r.error().message.c_str());
    return 2;
  }
  auto window = open_window(o);
  if (!window) {
    std::fprintf(stderr, "inkshape-view: %s\n", window.error().message.c_str());
    return 1;
  }
  int code = 0;
  {
    viewer::ViewerClient client(o.socket);
    State state;
    state.client = &client;
    state.canvas = {o.width, o.height};
    if (o.orbit.size() == 2) {
      state.camera.yaw = o.orbit[0];
      state.camera.pitch = o.orbit[1];
    }
    install_input(*window, state);
    code = render_loop(*window, o, state, client);
  }
  glfwDestroyWindow(*window);
  glfwTerminate();
  return code;
}
