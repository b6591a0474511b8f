#include "inkshape/host/daemon/mesh_server.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "socket_client.h"

namespace inkshape::host {
namespace {

using namespace protocol;

int connect_to(const std::string& path) { return test::connect_unix(path); }

std::vector<Frame> read_until(int fd, const std::function<bool(const Frame&)>& pred, int timeout_ms = 3000) {
  return test::read_frames_until(fd, pred, timeout_ms);
}

// A mesh of ~100 KB (a few of them fill a socket's buffer), first coordinate x.
MeshFrame mesh(std::uint32_t part, float x, std::size_t vertices = 4000) {
  MeshFrame m;
  m.part = part;
  m.positions.assign(3 * vertices, 0.0f);
  m.normals.assign(3 * vertices, 0.0f);
  m.positions[0] = x;
  m.indices = {0, 1, 2};
  return m;
}

class MeshServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        (std::filesystem::temp_directory_path() / ("inkshape_test_" + std::to_string(::getpid()) + ".sock")).string();
    auto s = MeshServer::start({path_}, [this](LogLevel, const std::string& m) {
      std::lock_guard lock(log_mutex_);
      log_.push_back(m);
    });
    ASSERT_TRUE(s) << s.error().message;
    server_ = std::move(*s);
  }
  bool logged(const std::string& what) {
    std::lock_guard lock(log_mutex_);
    for (const auto& l : log_)
      if (l.find(what) != std::string::npos) return true;
    return false;
  }
  std::string path_;
  std::mutex log_mutex_;
  std::vector<std::string> log_;
  std::unique_ptr<MeshServer> server_;  // last: destroyed first, while its log sink is alive
};

TEST_F(MeshServerTest, SocketIsPrivateAndRemovedOnShutdown) {
  struct stat st {};
  ASSERT_EQ(::stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  server_.reset();
  EXPECT_FALSE(std::filesystem::exists(path_));
}

TEST_F(MeshServerTest, NewClientsGetTheWholeScene) {
  server_->publish_mesh(mesh(1, 0));
  server_->publish_mesh(mesh(2, 0));
  server_->publish_remove(1);
  server_->publish(SceneEnd{1, true});                 // a replay ended: later viewers must know the scene is final
  const Overlay overlay{{{1, {{10, 20}, {30, 40}}}}};  // contour mode's drawing in progress
  server_->publish(overlay);
  const int fd = connect_to(path_);
  ASSERT_GE(fd, 0);
  // The scene, then the last overlay (before the status).
  auto frames = read_until(fd, [](const Frame& f) { return std::holds_alternative<Overlay>(f); });
  ASSERT_GE(frames.size(), 4u);
  EXPECT_TRUE(std::holds_alternative<Hello>(frames[0]));
  EXPECT_EQ(std::get<MeshFrame>(frames[1]).part, 2u);
  EXPECT_EQ(std::get<SceneEnd>(frames[2]).parts, 1u);
  EXPECT_TRUE(std::get<SceneEnd>(frames[2]).input_ended);
  EXPECT_EQ(std::get<Overlay>(frames.back()), overlay);
  ::close(fd);
}

// A client that sends garbage, one that vanishes mid-frame and one that never reads: the good
// client still gets everything, and publishing never blocks.
TEST_F(MeshServerTest, BadAndSlowClientsDoNotAffectOthers) {
  const int good = connect_to(path_);
  const int garbage = connect_to(path_);
  const int half = connect_to(path_);
  const int sleeper = connect_to(path_);
  ASSERT_TRUE(good >= 0 && garbage >= 0 && half >= 0 && sleeper >= 0);
  read_until(good, [](const Frame& f) { return std::holds_alternative<SceneEnd>(f); });
  const std::uint8_t junk[] = {0xff, 0xff, 0xff, 0x7f, 0x01, 0x00};  // a 2 GB frame
  ASSERT_EQ(::send(garbage, junk, sizeof junk, 0), static_cast<ssize_t>(sizeof junk));
  const auto cmd = encode(Command{Command::Kind::undo, ""});
  ASSERT_EQ(::send(half, cmd.data(), 3, 0), 3);  // part of a header, then gone
  ::close(half);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 2000; ++i) server_->publish_mesh(mesh(5, static_cast<float>(i)));  // ~200 MB in all
  server_->publish(SceneEnd{1, false});
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));  // generous: it must just not block
  auto frames = read_until(good, [](const Frame& f) { return std::holds_alternative<SceneEnd>(f); });
  ASSERT_FALSE(frames.empty());
  // The good client may see some intermediate meshes, but the last one before scene_end is the newest.
  const MeshFrame* last = nullptr;
  for (const auto& f : frames)
    if (auto* m = std::get_if<MeshFrame>(&f)) last = m;
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->positions[0], 1999.0f);
  // The sleeper's outbox coalesced: when it finally reads, it gets the latest mesh, not 2000.
  auto slow = read_until(
      sleeper, [](const Frame& f) { return std::holds_alternative<SceneEnd>(f) && std::get<SceneEnd>(f).parts == 1; });
  std::size_t meshes = 0;
  for (const auto& f : slow) meshes += std::holds_alternative<MeshFrame>(f);
  EXPECT_LT(meshes, 50u);
  for (int i = 0; i < 100 && server_->client_count() > 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(logged("refused")) << "garbage client not dropped";
  // The half-frame client: "disconnected mid-frame", or a reset when it left unread data behind.
  EXPECT_TRUE(logged("mid-frame") || logged("reset")) << "vanished client not logged";
  EXPECT_EQ(server_->client_count(), 2u);
  ::close(good);
  ::close(garbage);
  ::close(sleeper);
}

// A version-5 viewer learns every part's name and colour: those of the scene in answer to its hello
// (then a scene_end), a new part's before its mesh. A version-4 viewer never sees a part frame.
TEST_F(MeshServerTest, VersionFiveViewersGetPartNamesAndOthersDoNot) {
  server_->publish_mesh(mesh(1, 0, 3), PartInfo{1, "part1_blob1", part_colour(1)});
  const int v5 = connect_to(path_);
  const int v4 = connect_to(path_);
  ASSERT_TRUE(v5 >= 0 && v4 >= 0);
  for (auto [fd, version] : {std::pair{v5, std::uint16_t{5}}, std::pair{v4, std::uint16_t{4}}}) {
    const auto hello = encode(Hello{version, "test viewer"});
    ASSERT_EQ(::send(fd, hello.data(), hello.size(), 0), static_cast<ssize_t>(hello.size()));
  }
  auto parts = [](const std::vector<Frame>& frames) {
    std::vector<PartInfo> out;
    for (const Frame& f : frames)
      if (auto* p = std::get_if<PartInfo>(&f)) out.push_back(*p);
    return out;
  };
  auto is_part = [](const Frame& f) { return std::holds_alternative<PartInfo>(f); };
  // The scene's names, then a scene_end after them.
  auto first = read_until(v5, [&, seen = false](const Frame& f) mutable {
    seen = seen || is_part(f);
    return seen && std::holds_alternative<SceneEnd>(f);
  });
  ASSERT_EQ(parts(first).size(), 1u);
  EXPECT_EQ(parts(first)[0], (PartInfo{1, "part1_blob1", part_colour(1)}));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // both hellos are in
  server_->publish_mesh(mesh(2, 0, 3), PartInfo{2, "part2_blob2", part_colour(2)});
  server_->publish(SceneEnd{2, false});
  auto is_second_end = [](const Frame& f) { return std::holds_alternative<SceneEnd>(f) && std::get<SceneEnd>(f).parts == 2; };
  auto second = read_until(v5, is_second_end);
  ASSERT_GE(second.size(), 3u);
  EXPECT_EQ(std::get<PartInfo>(second[0]).name, "part2_blob2");
  EXPECT_EQ(std::get<MeshFrame>(second[1]).part, 2u);
  auto old = read_until(v4, is_second_end);
  ASSERT_FALSE(old.empty());
  EXPECT_TRUE(std::holds_alternative<SceneEnd>(old.back()));
  EXPECT_TRUE(parts(old).empty());
  ::close(v5);
  ::close(v4);
}

TEST_F(MeshServerTest, CommandsReachTheDaemon) {
  const int fd = connect_to(path_);
  const auto b = encode(Command{Command::Kind::export_scene, "/tmp/x"});
  ASSERT_EQ(::send(fd, b.data(), b.size(), 0), static_cast<ssize_t>(b.size()));
  std::vector<ViewerRequest> got;
  for (int i = 0; i < 200 && got.empty(); ++i) {
    got = server_->take_requests();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(got.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<Command>(got[0]));
  EXPECT_EQ(std::get<Command>(got[0]).argument, "/tmp/x");
  ::close(fd);
}

// A drag's positions coalesce while the modeller is busy: it gets the latest one and the release,
// in order after what came before them.
TEST_F(MeshServerTest, HandleDragPositionsCoalesceToTheLatest) {
  const int fd = connect_to(path_);
  std::vector<std::uint8_t> stream = encode(Command{Command::Kind::undo, ""});
  using S = HandleDrag::State;
  for (int k = 1; k <= 20; ++k) {
    const auto d = encode(HandleDrag{100, 50, 100.0f + static_cast<float>(k), 50, S::moving});
    stream.insert(stream.end(), d.begin(), d.end());
  }
  const auto released = encode(HandleDrag{100, 50, 120, 50, S::released});
  stream.insert(stream.end(), released.begin(), released.end());
  ASSERT_EQ(::send(fd, stream.data(), stream.size(), 0), static_cast<ssize_t>(stream.size()));
  std::vector<ViewerRequest> got;
  for (int i = 0; i < 200; ++i) {
    for (auto& r : server_->take_requests()) got.push_back(std::move(r));
    if (!got.empty() && std::holds_alternative<HandleDrag>(got.back()) &&
        std::get<HandleDrag>(got.back()).state == S::released)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<Command>(got[0]));
  EXPECT_EQ(std::get<HandleDrag>(got[1]), (HandleDrag{100, 50, 120, 50, S::moving}));
  EXPECT_EQ(std::get<HandleDrag>(got[2]).state, S::released);
  ::close(fd);
}

// An orbit's cameras coalesce too: the modeller gets the view the viewer shows now, after the
// command sent before the orbit began.
TEST_F(MeshServerTest, OrbitCamerasCoalesceToTheLatest) {
  const int fd = connect_to(path_);
  std::vector<std::uint8_t> stream = encode(Command{Command::Kind::undo, ""});
  for (int k = 1; k <= 30; ++k) {
    ViewCamera c;
    c.rotation[0] = c.rotation[8] = std::cos(static_cast<float>(k) * 0.05f);
    c.rotation[2] = std::sin(static_cast<float>(k) * 0.05f);
    c.rotation[6] = -c.rotation[2];
    const auto b = encode(c);
    stream.insert(stream.end(), b.begin(), b.end());
  }
  ASSERT_EQ(::send(fd, stream.data(), stream.size(), 0), static_cast<ssize_t>(stream.size()));
  std::vector<ViewerRequest> got;
  for (int i = 0; i < 200; ++i) {
    for (auto& r : server_->take_requests()) got.push_back(std::move(r));
    if (!got.empty() && std::holds_alternative<ViewCamera>(got.back()) &&
        std::get<ViewCamera>(got.back()).rotation[2] == std::sin(30 * 0.05f))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GE(got.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Command>(got[0]));
  EXPECT_LT(got.size(), 31u);  // fewer than were sent: they coalesced
  EXPECT_EQ(std::get<ViewCamera>(got.back()).rotation[2], std::sin(30 * 0.05f));
  ::close(fd);
}

TEST(MeshServer, RefusesAPathThatIsNotASocket) {
  const auto p = std::filesystem::temp_directory_path() / ("inkshape_not_socket_" + std::to_string(::getpid()));
  { std::ofstream(p) << "x"; }
  auto s = MeshServer::start({p.string()}, {});
  EXPECT_FALSE(s);
  EXPECT_TRUE(std::filesystem::exists(p));  // not deleted
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace inkshape::host
