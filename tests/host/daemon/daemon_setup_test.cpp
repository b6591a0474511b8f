#include "inkshape/host/daemon/daemon_setup.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

TEST(DaemonSetup, TheDefaultsMakeTheSeedsSession) {
  const auto s = daemon_setup({});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->session.canvas.width, 1024);
  EXPECT_EQ(s->normalizer.canvas.height, 768);
  EXPECT_EQ(s->mode, core::Mode::blobs);
  EXPECT_EQ(s->gestures.barrel, ButtonAction::drag);
  EXPECT_EQ(s->gestures.secondary_barrel, ButtonAction::undo);
  EXPECT_FALSE(s->quirks.empty());          // the bundled ones
  EXPECT_EQ(s->tick.count(), 375);          // a quarter of complete_after_s (1.5 s)
}

TEST(DaemonSetup, TheTickFollowsTheShorterOfTheTimers) {
  DaemonOptions o;
  o.complete_after_s = 0;
  EXPECT_EQ(daemon_setup(o)->tick.count(), 60'000);  // nothing to watch: a minute
  o.idle_reset_s = 2;
  EXPECT_EQ(daemon_setup(o)->tick.count(), 500);
  o.complete_after_s = 0.01;
  EXPECT_EQ(daemon_setup(o)->tick.count(), 20);  // never busier than 50 Hz
}

TEST(DaemonSetup, EachWrongOptionIsNamed) {
  auto fails = [](DaemonOptions o, const std::string& why) {
    const auto s = daemon_setup(o);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find(why), std::string::npos) << s.error().message;
  };
  DaemonOptions canvas;
  canvas.canvas = "8x8";
  fails(canvas, "--canvas needs WxH");
  DaemonOptions button;
  button.barrel = "jump";
  fails(button, "button actions are none, drag");
  DaemonOptions mode;
  mode.mode = "sculpt";
  fails(mode, "--mode is blobs, contour or curves");
  DaemonOptions quirks;
  quirks.quirks_dir = "/nonexistent/quirks";
  fails(quirks, "/nonexistent/quirks");
  const auto file = std::filesystem::temp_directory_path() / ("inkshape_setup_" + std::to_string(::getpid()));
  std::ofstream(file) << "a file, not a folder";
  DaemonOptions folder;
  folder.export_dir = (file / "export").string();
  fails(folder, "cannot create export folder");
  std::filesystem::remove(file);
}

TEST(DaemonSetup, TheFirstModeAndThePressureDepthReachTheSession) {
  DaemonOptions o;
  o.mode = "curves";
  o.pressure_depth = true;
  o.canvas = "1600x1000";
  const auto s = daemon_setup(o);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->mode, core::Mode::curves);
  EXPECT_TRUE(s->session.blobs.inflation.pressure_depth);
  EXPECT_EQ(s->session.canvas.width, 1600);
}

}  // namespace
}  // namespace inkshape::host
