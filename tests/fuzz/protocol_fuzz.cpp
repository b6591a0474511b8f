// libFuzzer target: the viewer protocol's frame reader and decoder on arbitrary streams; every
// frame that decodes must survive encode -> decode -> encode unchanged (bytes compared, so NaNs
// in mesh data count as equal).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "inkshape/protocol/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkshape::protocol;
  FrameReader reader(1 << 20);
  reader.feed(std::span(data, size));
  for (int i = 0; i < 64; ++i) {
    auto f = reader.next();
    if (!f || !f->has_value()) break;
    const auto bytes = encode(**f);
    std::uint16_t type;
    std::memcpy(&type, bytes.data() + 4, 2);
    auto again = decode(type, std::span(bytes.data() + 6, bytes.size() - 6));
    if (!again || encode(*again) != bytes) __builtin_trap();
  }
  return 0;
}
