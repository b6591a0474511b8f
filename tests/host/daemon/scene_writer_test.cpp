#include "inkshape/host/daemon/scene_writer.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

/// A disk that blocks every write until the test opens it, and remembers what was written.
struct SlowDisk {
  std::mutex m;
  std::condition_variable cv;
  bool open = false;
  int in_flight = 0, max_in_flight = 0;
  std::map<std::string, std::vector<std::string>> files;  // path -> every content written

  Expected<void> write(const std::string& path, std::string_view data) {
    std::unique_lock lock(m);
    ++in_flight;
    max_in_flight = std::max(max_in_flight, in_flight);
    cv.notify_all();
    cv.wait(lock, [&] { return open; });
    files[path].emplace_back(data);
    --in_flight;
    return Ok{};
  }
  void wait_for_a_writer() {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return in_flight > 0; });
  }
  void let_through() {
    std::lock_guard lock(m);
    open = true;
    cv.notify_all();
  }
};

SceneSnapshot snapshot(int n) {
  SceneSnapshot s;
  s.dir = "/export";
  for (int i = 0; i < n; ++i) s.log.push_back(core::op::Select{static_cast<core::PartId>(i + 1)});
  return s;  // an empty scene: only session.json is written
}

// A burst of 10 snapshots while the disk is stuck on the first: one in flight, one pending, the
// other 8 replaced; the pending one is the newest.
TEST(SceneWriter, ABurstOnASlowDiskIsCoalesced) {
  SlowDisk disk;
  SceneWriter w({[&](const std::string& p, std::string_view d) { return disk.write(p, d); }, {}});
  w.submit(snapshot(1));
  disk.wait_for_a_writer();
  for (int n = 2; n <= 10; ++n) w.submit(snapshot(n));
  EXPECT_EQ(w.replaced(), 8u);
  disk.let_through();
  w.flush();
  EXPECT_EQ(w.written(), 2u);
  EXPECT_EQ(disk.max_in_flight, 1);
  const auto& writes = disk.files["/export/session.json"];
  ASSERT_EQ(writes.size(), 2u);
  // The second write is the newest snapshot: its 10 operations.
  std::size_t ops = 0;
  for (std::size_t at = writes[1].find("\"select\""); at != std::string::npos;
       at = writes[1].find("\"select\"", at + 1))
    ++ops;
  EXPECT_EQ(ops, 10u) << writes[1];
}

// An archive (idle-reset) is never replaced by the live snapshot that follows it.
TEST(SceneWriter, ArchivesAreNeverReplaced) {
  SlowDisk disk;
  SceneWriter w({[&](const std::string& p, std::string_view d) { return disk.write(p, d); }, {}});
  w.submit(snapshot(1));
  disk.wait_for_a_writer();
  SceneSnapshot archive = snapshot(2);
  archive.session_name = "session-20261216-120000.000.json";
  archive.replaceable = false;
  w.submit(std::move(archive));
  w.submit(snapshot(3));
  w.submit(snapshot(4));  // replaces 3, not the archive
  disk.let_through();
  w.flush();
  EXPECT_EQ(disk.files["/export/session-20261216-120000.000.json"].size(), 1u);
  EXPECT_EQ(disk.files["/export/session.json"].size(), 2u);
  EXPECT_EQ(w.replaced(), 1u);
}

TEST(SceneWriter, ErrorsAreReportedAndTheWriterGoesOn) {
  std::vector<std::string> errors;
  std::mutex m;
  std::atomic<int> calls{0};
  SceneWriter w({[&](const std::string& p, std::string_view) -> Expected<void> {
                   if (++calls == 1) return make_error("cannot write " + p + ": No space left on device");
                   return Ok{};
                 },
                 [&](const std::string& e) {
                   std::lock_guard lock(m);
                   errors.push_back(e);
                 }});
  w.submit(snapshot(1));
  w.flush();
  w.submit(snapshot(2));
  w.flush();
  EXPECT_EQ(w.written(), 2u);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("No space left"), std::string::npos);
}

TEST(SceneWriter, DestructionWritesWhatIsPending) {
  SlowDisk disk;
  disk.let_through();
  {
    SceneWriter w({[&](const std::string& p, std::string_view d) { return disk.write(p, d); }, {}});
    w.submit(snapshot(3));
  }
  EXPECT_EQ(disk.files["/export/session.json"].size(), 1u);
}

}  // namespace
}  // namespace inkshape::host
