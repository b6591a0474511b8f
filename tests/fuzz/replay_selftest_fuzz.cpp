// A target for testing the corpus-replay driver itself (fuzz_replay_main.cpp): it aborts on an
// input that starts with "crash" and runs for ten seconds on one that starts with "hang", so that
// the ctests fuzz.replay_fails_on_a_crash and fuzz.replay_fails_on_a_hang show the driver fails
// a crash and a hang rather than passing them.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <thread>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (input.starts_with("crash")) std::abort();
  if (input.starts_with("hang")) std::this_thread::sleep_for(std::chrono::seconds(10));
  return 0;
}
