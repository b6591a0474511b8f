#include "inkshape/host/daemon/kiosk_reset.h"

#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(KioskReset, DueOnlyAfterTheIdleTimeWithSomethingDrawn) {
  const KioskReset k({2.0, 20, "/tmp"});
  EXPECT_FALSE(k.due(0, 10s));
  EXPECT_FALSE(k.due(3, 1s));
  EXPECT_TRUE(k.due(3, 2s));
  EXPECT_FALSE(KioskReset({0, 20, "/tmp"}).due(3, 1000s));  // 0: never
}

class KioskArchives : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("inkshape_kiosk_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* stamp : {"20261201-100000.000", "20261202-100000.000", "20261203-100000.000"}) {
      std::ofstream(dir_ / (std::string("session-") + stamp + ".json")) << "{}";
      std::ofstream(dir_ / (std::string("scene-") + stamp + ".glb")) << "x";
    }
    std::ofstream(dir_ / "session.json") << "{}";  // the live export is never an archive
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t count(const std::string& prefix) const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename().string().rfind(prefix, 0) == 0;
    return n;
  }
  fs::path dir_;
};

TEST_F(KioskArchives, MakingRoomKeepsTheNewestAndNamesTheNextArchive) {
  KioskReset k({1, 2, dir_.string()});
  const std::optional<KioskArchive> a = k.make_room();
  ASSERT_TRUE(a);
  EXPECT_EQ(count("session-"), 1u);  // one old + the one about to be written = 2
  EXPECT_TRUE(fs::exists(dir_ / "session-20261203-100000.000.json"));
  EXPECT_TRUE(fs::exists(dir_ / "scene-20261203-100000.000.glb"));
  EXPECT_TRUE(fs::exists(dir_ / "session.json"));
  EXPECT_TRUE(std::regex_match(a->session, std::regex(R"(session-\d{8}-\d{6}\.\d{3}\.json)"))) << a->session;
  EXPECT_EQ(a->scene, "scene-" + a->session.substr(8, a->session.size() - 13) + ".glb");
  EXPECT_EQ(KioskReset::status_line(a), "idle: session archived as " + a->session);
  EXPECT_EQ(k.log_line(a), "idle for 1 s: scene cleared, session archived as " + a->session);
}

TEST_F(KioskArchives, KeepingNoneArchivesNothingAndSaysSo) {
  KioskReset k({0.5, 0, dir_.string()});
  EXPECT_FALSE(k.make_room());
  EXPECT_EQ(count("session-"), 0u);
  EXPECT_EQ(count("scene-"), 0u);
  EXPECT_EQ(KioskReset::status_line(std::nullopt), "idle: scene cleared");
  EXPECT_EQ(k.log_line(std::nullopt), "idle for 0.5 s: scene cleared");
  EXPECT_FALSE(KioskReset({1, 5, ""}).make_room());  // no export folder
}

}  // namespace
}  // namespace inkshape::host
