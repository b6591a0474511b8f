#include "inkshape/host/daemon/mesh_server.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

namespace inkshape::host {

Expected<std::unique_ptr<MeshServer>> MeshServer::start(const MeshServerOptions& options, LogSink log) {
  sockaddr_un addr{};
  if (options.socket_path.empty() || options.socket_path.size() >= sizeof(addr.sun_path))
    return make_error("socket path \"" + options.socket_path + "\" is empty or too long");
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(std::string("socket: ") + std::strerror(errno));
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, options.socket_path.c_str(), sizeof(addr.sun_path) - 1);
  // A socket file left by a daemon that died: replace it (only if it is a socket).
  struct stat st {};
  if (::lstat(options.socket_path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) {
      ::close(fd);
      return make_error(options.socket_path + " exists and is not a socket");
    }
    ::unlink(options.socket_path.c_str());
  }
  const mode_t old = ::umask(0177);  // the socket is created 0600
  const int rc = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  ::umask(old);
  if (rc != 0 || ::listen(fd, 16) != 0) {
    const int e = errno;
    ::close(fd);
    return make_error("cannot listen on " + options.socket_path + ": " + std::strerror(e));
  }
  ::chmod(options.socket_path.c_str(), 0600);
  const int wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake < 0) {
    ::close(fd);
    return make_error(std::string("eventfd: ") + std::strerror(errno));
  }
  return std::unique_ptr<MeshServer>(new MeshServer(fd, wake, options, std::move(log)));
}

MeshServer::MeshServer(int listen_fd, int wake_fd, MeshServerOptions options, LogSink log)
    : listen_fd_(listen_fd), wake_fd_(wake_fd), options_(std::move(options)), log_(std::move(log)) {
  if (!log_) log_ = [](LogLevel, const std::string&) {};
  thread_ = std::thread([this] { run(); });
}

MeshServer::~MeshServer() {
  stop_ = true;
  wake();
  if (thread_.joinable()) thread_.join();
  for (auto& c : clients_) ::close(c->fd);
  ::close(listen_fd_);
  ::close(wake_fd_);
  ::unlink(options_.socket_path.c_str());
}

void MeshServer::wake() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto n = ::write(wake_fd_, &one, sizeof one);
}

void MeshServer::enqueue(Client& c, Outgoing o) {
  if (o.mesh_part != 0) {
    // Replace an unsent mesh of the same part (not the one being sent).
    for (std::size_t i = c.sent > 0 ? 1 : 0; i < c.outbox.size(); ++i)
      if (c.outbox[i].mesh_part == o.mesh_part) {
        c.outbox[i] = std::move(o);
        return;
      }
  }
  if (c.outbox.size() >= options_.max_queued_frames) {
    // A viewer this far behind loses live ink first (it is transient); meshes are kept.
    auto it =
        std::find_if(c.outbox.begin() + (c.sent > 0 ? 1 : 0), c.outbox.end(), [](const Outgoing& x) { return x.ink; });
    if (it != c.outbox.end()) c.outbox.erase(it);
  }
  c.outbox.push_back(std::move(o));
}

void MeshServer::enqueue_all(Outgoing o) {
  for (auto& c : clients_) enqueue(*c, o);
}

void MeshServer::publish_mesh(protocol::MeshFrame mesh) {
  Outgoing o{mesh.part, false, protocol::encode(mesh)};
  {
    std::lock_guard lock(mutex_);
    scene_[mesh.part] = std::move(mesh);
    enqueue_all(std::move(o));
  }
  wake();
}

void MeshServer::publish_mesh(protocol::MeshFrame mesh, protocol::PartInfo info) {
  {
    std::lock_guard lock(mutex_);
    std::vector<std::uint8_t>& bytes = part_frames_[info.part];
    bytes = protocol::encode(info);
    for (auto& c : clients_)
      if (c->version >= 5) enqueue(*c, {0, false, bytes});
  }
  publish_mesh(std::move(mesh));
}

void MeshServer::publish_remove(std::uint32_t part) {
  {
    std::lock_guard lock(mutex_);
    scene_.erase(part);
    part_frames_.erase(part);
    for (auto& c : clients_) {
      // An unsent mesh of a removed part need not be sent at all.
      for (std::size_t i = c->sent > 0 ? 1 : 0; i < c->outbox.size();)
        if (c->outbox[i].mesh_part == part)
          c->outbox.erase(c->outbox.begin() + static_cast<std::ptrdiff_t>(i));
        else
          ++i;
    }
    enqueue_all({0, false, protocol::encode(protocol::Remove{part})});
  }
  wake();
}

void MeshServer::publish(protocol::Frame frame) {
  const bool ink = std::holds_alternative<protocol::Ink>(frame);
  Outgoing o{0, ink, protocol::encode(frame)};
  {
    std::lock_guard lock(mutex_);
    if (std::holds_alternative<protocol::StatusMessage>(frame)) last_status_ = o.bytes;
    if (std::holds_alternative<protocol::Overlay>(frame)) last_overlay_ = o.bytes;
    if (auto* e = std::get_if<protocol::SceneEnd>(&frame)) input_ended_ = e->input_ended;
    enqueue_all(std::move(o));
  }
  wake();
}

std::vector<protocol::ViewerRequest> MeshServer::take_requests() {
  std::lock_guard lock(mutex_);
  return std::exchange(requests_, {});
}

void MeshServer::receive(protocol::ViewerRequest request) {
  using D = protocol::HandleDrag;
  using C = protocol::ViewCamera;
  const D* now = std::get_if<D>(&request);
  const D* pending = requests_.empty() ? nullptr : std::get_if<D>(&requests_.back());
  const bool cameras =
      std::holds_alternative<C>(request) && !requests_.empty() && std::holds_alternative<C>(requests_.back());
  if (cameras || (now && pending && now->state == D::State::moving && pending->state == D::State::moving &&
                  now->x0 == pending->x0 && now->y0 == pending->y0))
    requests_.back() = std::move(request);
  else
    requests_.push_back(std::move(request));
  got_request_ = true;
}

std::size_t MeshServer::client_count() const {
  std::lock_guard lock(mutex_);
  return clients_.size();
}

bool MeshServer::flush(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard lock(mutex_);
      bool empty = true;
      for (auto& c : clients_) empty = empty && c->outbox.empty();
      if (empty) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

void MeshServer::welcome(Client& c) {
  enqueue(c, {0, false, protocol::encode(protocol::Hello{protocol::kVersion, "inkshaped 0.1"})});
  for (const auto& [part, mesh] : scene_) enqueue(c, {part, false, protocol::encode(mesh)});
  // Said as last published: a viewer that connects after a replay ended knows the scene is final.
  enqueue(c, {0, false, protocol::encode(protocol::SceneEnd{static_cast<std::uint32_t>(scene_.size()), input_ended_})});
  if (!last_overlay_.empty()) enqueue(c, {0, false, last_overlay_});
  if (!last_status_.empty()) enqueue(c, {0, false, last_status_});
}

// A viewer's hello: its name, and for version 5 or later every part's name and colour, then a
// scene_end, so that it knows when it has them all.
void MeshServer::greet(Client& c, const protocol::Hello& hello) {
  c.name = hello.name.empty() ? c.name : hello.name;
  const bool first = c.version == 0;
  c.version = hello.version;
  if (!first || c.version < 5) return;
  for (const auto& [part, bytes] : part_frames_) enqueue(c, {0, false, bytes});
  enqueue(c, {0, false, protocol::encode(protocol::SceneEnd{static_cast<std::uint32_t>(scene_.size()), input_ended_})});
}

// Reads what the client sent; false drops it.
bool MeshServer::service_read(Client& c) {
  std::uint8_t buf[4096];
  while (true) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) {
      log_(LogLevel::info, c.name + " disconnected" + (c.reader.buffered() ? " mid-frame" : ""));
      return false;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      if (errno == EINTR) continue;
      log_(LogLevel::info, c.name + " dropped: " + std::strerror(errno));
      return false;
    }
    c.reader.feed(std::span(buf, static_cast<std::size_t>(n)));
  }
  while (true) {
    auto f = c.reader.next();
    if (!f) {
      log_(LogLevel::warning, c.name + " dropped: " + f.error().message);
      return false;
    }
    if (!f->has_value()) break;
    if (auto* cmd = std::get_if<protocol::Command>(&**f)) {
      receive(*cmd);
    } else if (auto* drag = std::get_if<protocol::HandleDrag>(&**f)) {
      receive(*drag);
    } else if (auto* camera = std::get_if<protocol::ViewCamera>(&**f)) {
      receive(*camera);
    } else if (auto* h = std::get_if<protocol::Hello>(&**f))
      greet(c, *h);
    else {
      log_(LogLevel::warning, c.name + " dropped: it sent a frame only the daemon sends");
      return false;
    }
  }
  return true;
}

bool MeshServer::service_write(Client& c) {
  while (!c.outbox.empty()) {
    const auto& b = c.outbox.front().bytes;
    const ssize_t n = ::send(c.fd, b.data() + c.sent, b.size() - c.sent, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
      if (errno == EINTR) continue;
      log_(LogLevel::info, c.name + " dropped: " + std::strerror(errno));
      return false;
    }
    c.sent += static_cast<std::size_t>(n);
    if (c.sent == b.size()) {
      c.outbox.erase(c.outbox.begin());
      c.sent = 0;
    }
  }
  return true;
}

void MeshServer::run() {
  while (!stop_) {
    std::vector<pollfd> fds;
    {
      std::lock_guard lock(mutex_);
      fds.push_back({listen_fd_, POLLIN, 0});
      fds.push_back({wake_fd_, POLLIN, 0});
      for (auto& c : clients_)
        fds.push_back({c->fd, static_cast<short>(POLLIN | (c->outbox.empty() ? 0 : POLLOUT)), 0});
    }
    // No timeout: the eventfd wakes us for new frames and for stop (idle costs no CPU).
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      log_(LogLevel::error, std::string("poll: ") + std::strerror(errno));
      return;
    }
    if (fds[1].revents & POLLIN) {
      std::uint64_t v;
      [[maybe_unused]] const auto n = ::read(wake_fd_, &v, sizeof v);
    }
    std::lock_guard lock(mutex_);
    // Clients first (the indices match fds from 2 on), then new connections.
    std::vector<std::unique_ptr<Client>> kept;
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client& c = *clients_[i];
      const short re = i + 2 < fds.size() && fds[i + 2].fd == c.fd ? fds[i + 2].revents : 0;
      bool ok = true;
      if (re & (POLLIN | POLLHUP | POLLERR)) ok = service_read(c);
      if (ok && !c.outbox.empty()) ok = service_write(c);
      if (ok)
        kept.push_back(std::move(clients_[i]));
      else
        ::close(c.fd);
    }
    clients_ = std::move(kept);
    if (got_request_ && options_.on_command) {
      got_request_ = false;
      options_.on_command();  // must not call back into the server's locked functions
    }
    if (fds[0].revents & POLLIN) {
      while (true) {
        const int cfd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (cfd < 0) break;
        auto c = std::make_unique<Client>();
        c->fd = cfd;
        c->reader = protocol::FrameReader(options_.max_frame_in);
        welcome(*c);
        log_(LogLevel::info, "viewer connected");
        service_write(*c);
        clients_.push_back(std::move(c));
      }
    }
  }
}

}  // namespace inkshape::host
