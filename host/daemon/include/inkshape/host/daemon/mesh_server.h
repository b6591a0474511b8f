#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "inkshape/protocol/protocol.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

enum class LogLevel { error = 0, warning = 1, info = 2, debug = 3 };
using LogSink = std::function<void(LogLevel, const std::string&)>;

struct MeshServerOptions {
  std::string socket_path;                // created with mode 0600; an old socket file is replaced
  std::uint32_t max_frame_in = 1u << 16;  // viewers send small commands only
  std::size_t max_queued_frames = 4096;   // per client; beyond it the oldest ink frames go
  /// Called on the server's thread when a viewer's request arrives (take it with take_requests).
  std::function<void()> on_command;
};

/// Serves the scene to viewers over a Unix domain socket (docs/protocol.md), on its own thread.
/// Publishing never blocks on a viewer: each client has an outbox in which a part's newer mesh
/// replaces an unsent older one (a slow viewer gets the latest mesh of each part, not a backlog).
/// A client that sends garbage or an oversized frame, or disappears mid-frame, is dropped and
/// logged; the others and the publisher are unaffected. New clients get hello, the whole current
/// scene, scene_end and the last status.
class MeshServer {
 public:
  static Expected<std::unique_ptr<MeshServer>> start(const MeshServerOptions& options, LogSink log);
  ~MeshServer();
  MeshServer(const MeshServer&) = delete;
  MeshServer& operator=(const MeshServer&) = delete;

  void publish_mesh(protocol::MeshFrame mesh);
  /// The part's mesh with its name and colour: viewers of version 5 or later get the `part` frame
  /// before the mesh, and all of a scene's part frames in answer to their hello (docs/protocol.md).
  void publish_mesh(protocol::MeshFrame mesh, protocol::PartInfo info);
  void publish_remove(std::uint32_t part);
  void publish(protocol::Frame frame);  // ink, status, overlay, scene_end
  /// Commands and handle drags viewers sent since the last call, in order. Drag positions
  /// coalesce: a moving drag not taken yet is replaced by the next one of the same drag, so a slow
  /// modeller gets the latest position, not a backlog.
  std::vector<protocol::ViewerRequest> take_requests();
  std::size_t client_count() const;
  /// Waits until every client's outbox is empty (or the timeout); for an orderly exit.
  bool flush(std::chrono::milliseconds timeout);

 private:
  struct Outgoing {
    std::uint32_t mesh_part = 0;  // non-zero: a mesh frame that a newer one of the part replaces
    bool ink = false;
    std::vector<std::uint8_t> bytes;
  };
  struct Client {
    int fd = -1;
    protocol::FrameReader reader;
    std::vector<Outgoing> outbox;
    std::size_t sent = 0;  // bytes of outbox.front() already sent
    std::string name = "viewer";
    std::uint16_t version = 0;  // from the viewer's hello; 0 until it arrives
  };
  MeshServer(int listen_fd, int wake_fd, MeshServerOptions options, LogSink log);
  void run();
  void enqueue(Client& c, Outgoing o);
  void enqueue_all(Outgoing o);
  void welcome(Client& c);
  void greet(Client& c, const protocol::Hello& hello);
  bool service_read(Client& c);
  bool service_write(Client& c);
  void wake();

  int listen_fd_;
  int wake_fd_;
  MeshServerOptions options_;
  LogSink log_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::map<std::uint32_t, protocol::MeshFrame> scene_;
  std::map<std::uint32_t, std::vector<std::uint8_t>> part_frames_;  // encoded, for version-5 viewers
  std::vector<std::uint8_t> last_status_;
  std::vector<std::uint8_t> last_overlay_;  // contour mode's drawing in progress, for late viewers
  bool input_ended_ = false;
  void receive(protocol::ViewerRequest request);
  std::vector<protocol::ViewerRequest> requests_;
  bool got_request_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace inkshape::host
