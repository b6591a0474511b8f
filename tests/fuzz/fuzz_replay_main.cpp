// The corpus-replay driver of a fuzz target, for builds without libFuzzer (docs/fuzzing.md): feeds
// LLVMFuzzerTestOneInput every file of the folders and files it is given (the seed corpus and the
// saved crash, timeout and leak inputs of tests/fuzz/regressions), so that a target that no
// longer compiles, or an old crash that comes back, fails ctest. An input that runs longer than
// --timeout seconds fails too, naming the input: a hang is a failure.
//   NAME_replay [--timeout S] PATH...
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

/// Every regular file under `paths`, sorted so that a run is repeatable.
std::vector<fs::path> inputs_of(const std::vector<std::string>& paths) {
  std::vector<fs::path> out;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().filename() != "README.md" && !e.path().filename().string().starts_with("."))
          out.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      out.emplace_back(p);
    } else {
      std::fprintf(stderr, "fuzz replay: %s: no such file or folder\n", p.c_str());
      std::exit(2);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Ends the process, naming the input, when one input runs past the limit.
class Watchdog {
 public:
  explicit Watchdog(double limit_s) : limit_(std::chrono::duration<double>(limit_s)), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void start(const std::string& input) {
    {
      std::lock_guard lock(mutex_);
      input_ = input;
      started_ = std::chrono::steady_clock::now();
      ++generation_;
    }
    wake_.notify_all();
  }

 private:
  void watch() {
    std::unique_lock lock(mutex_);
    while (!done_) {
      const auto seen = generation_;
      if (seen == 0) {  // no input yet
        wake_.wait(lock, [&] { return done_ || generation_ != seen; });
        continue;
      }
      const auto deadline = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit_);
      if (wake_.wait_until(lock, deadline, [&] { return done_ || generation_ != seen; })) continue;
      std::fprintf(stderr, "fuzz replay: TIMEOUT: %s ran longer than %.0f s\n", input_.c_str(), limit_.count());
      std::fflush(stderr);
      std::_Exit(1);
    }
  }

  std::chrono::duration<double> limit_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string input_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::uint64_t generation_ = 0;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  double timeout_s = 60;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf("usage: %s [--timeout S] PATH...\nfeeds every file under PATH to the fuzz target\n", argv[0]);
      return 0;
    }
    if (a == "--timeout" && i + 1 < argc) {
      timeout_s = std::atof(argv[++i]);
    } else {
      paths.push_back(a);
    }
  }
  const auto inputs = inputs_of(paths);
  if (inputs.empty()) {
    std::fprintf(stderr, "fuzz replay: no inputs under the paths given\n");
    return 2;
  }
  Watchdog watchdog(timeout_s);
  for (const fs::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    watchdog.start(input.string());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz replay: %zu inputs, no crash, no timeout\n", inputs.size());
  return 0;
}
