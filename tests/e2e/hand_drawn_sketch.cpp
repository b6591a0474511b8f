// hand_drawn_sketch IN.json SEED OUT.json: a hand-drawn variant of a sketch (tests/core/hand_drawn.h:
// wobble, jitter, uneven spacing, tee ends short or past, loops that miss or overlap, contours in
// pieces), written as sketch/1 for the end-to-end tests to synthesize into a trace.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/util/text_file.h"

#include "../core/hand_drawn.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: hand_drawn_sketch IN.json SEED OUT.json\n");
    return 2;
  }
  try {
    auto text = inkshape::util::read_text_file(argv[1]);
    if (!text) throw std::runtime_error(text.error().message);
    const inkshape::core::Sketch exact = inkshape::core::parse_sketch_json(*text);
    const auto seed = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
    const inkshape::core::Sketch hand = inkshape::core::test_hand::hand_drawn(exact, seed);
    if (auto w = inkshape::util::write_file_atomic(argv[3], inkshape::core::to_sketch_json(hand)); !w)
      throw std::runtime_error(w.error().message);
    std::fprintf(stderr, "%s: %zu strokes drawn by hand (seed %s) from %zu\n", argv[3], hand.strokes.size(), argv[2],
                 exact.strokes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hand_drawn_sketch: %s\n", e.what());
    return 1;
  }
  return 0;
}
