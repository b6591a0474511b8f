#include "inkshape/host/pen/multi_pen_source.h"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

// A device that yields its scripted results, then times out forever.
class FakeSource final : public PenSource {
 public:
  FakeSource(std::string name, std::vector<ReadResult> script) : script_(std::move(script)) {
    DeviceInfo d;
    d.name = std::move(name);
    devices_.push_back(d);
  }
  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override {
    if (next_ < script_.size()) return script_[next_++];
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 20)));
    return {};
  }

 private:
  std::vector<DeviceInfo> devices_;
  std::vector<ReadResult> script_;
  std::size_t next_ = 0;
};

ReadResult report(std::uint8_t tag) {
  ReadResult r;
  r.status = ReadResult::Kind::report;
  r.report.bytes = {tag};
  return r;
}

TEST(MultiPenSource, SeveralTabletsAndHotPlug) {
  std::mutex m;
  std::vector<PenBackend::Found> present = {{"256c:006d:0", "/dev/hidraw1"}, {"056a:0061:0", "/dev/hidraw2"}};
  std::atomic<int> opens{0};
  PenBackend b;
  b.enumerate = [&] {
    std::lock_guard lock(m);
    return present;
  };
  b.open = [&](const std::string& path) -> Expected<std::unique_ptr<PenSource>> {
    ++opens;
    if (path == "/dev/hidraw9") return make_error("permission denied");
    std::vector<ReadResult> script = {report(path.back() == '1' ? 1 : path.back() == '2' ? 2 : 3)};
    if (path == "/dev/hidraw2") {
      ReadResult lost;
      lost.status = ReadResult::Kind::device_lost;
      script.push_back(lost);
    }
    return std::unique_ptr<PenSource>(new FakeSource(path, script));
  };
  MultiPenSource src(b, 20);
  std::map<std::string, std::size_t> index_of;  // device name -> index
  std::map<std::size_t, std::uint8_t> reported;
  bool lost_2 = false;
  auto drain = [&](int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < until) {
      const ReadResult r = src.read(20);
      if (r.status == ReadResult::Kind::device_added) index_of[src.devices()[r.device].name] = r.device;
      if (r.status == ReadResult::Kind::report) reported[r.report.device] = r.report.bytes[0];
      if (r.status == ReadResult::Kind::device_lost) lost_2 = src.devices()[r.device].name == "/dev/hidraw2";
    }
  };
  drain(300);
  ASSERT_EQ(index_of.size(), 2u);
  EXPECT_EQ(reported[index_of["/dev/hidraw1"]], 1);
  EXPECT_EQ(reported[index_of["/dev/hidraw2"]], 2);
  EXPECT_TRUE(lost_2);
  // A third tablet is plugged in, and one we may not open.
  {
    std::lock_guard lock(m);
    present.push_back({"28bd:0905:2", "/dev/hidraw3"});
    present.push_back({"1234:5678:0", "/dev/hidraw9"});
  }
  drain(300);
  ASSERT_EQ(index_of.size(), 3u);
  EXPECT_EQ(index_of["/dev/hidraw3"], 2u);
  EXPECT_EQ(reported[2], 3);
  EXPECT_EQ(src.devices().size(), 3u);
  // Devices already open are not opened again on rescans; the refused one is retried.
  EXPECT_GT(opens.load(), 4);
  const int before = opens.load();
  drain(100);
  EXPECT_GE(opens.load() - before, 1);  // only hidraw9 again
}

}  // namespace
}  // namespace inkshape::host
