// Counts a screenshot's pixels of given colours (within a tolerance per channel): how an e2e test
// sees that the viewer drew an overlay's curves of a label. Exits 0 when each colour has at least
// its count.
//   screenshot_colours SHOT.png R,G,B:MIN [R,G,B:MIN ...]
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "png_read.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: screenshot_colours SHOT.png R,G,B:MIN [R,G,B:MIN ...]\n");
    return 2;
  }
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  if (!inkshape::test::read_png(argv[1], w, h, rgb)) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 2;
  }
  int failed = 0;
  for (int a = 2; a < argc; ++a) {
    int c[3], min = 0;
    if (std::sscanf(argv[a], "%d,%d,%d:%d", &c[0], &c[1], &c[2], &min) != 4) {
      std::fprintf(stderr, "bad colour %s (R,G,B:MIN)\n", argv[a]);
      return 2;
    }
    long n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      n += std::abs(rgb[i] - c[0]) <= 12 && std::abs(rgb[i + 1] - c[1]) <= 12 && std::abs(rgb[i + 2] - c[2]) <= 12;
    std::printf("%d,%d,%d: %ld pixels (at least %d)\n", c[0], c[1], c[2], n, min);
    failed += n < min;
  }
  return failed ? 1 : 0;
}
