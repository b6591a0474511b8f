// libFuzzer target: sketch/1 documents through figural completion. Whatever the input, the outcome
// is a completion or an InvalidInput naming what is wrong (UncompletableDrawing among them), never
// another exception or a crash; a completion's best configuration is labeled and checkable.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const inkshape::core::HiddenCuspTable table = inkshape::core::HiddenCuspTable::bundled();
  try {
    const inkshape::core::Sketch sketch = inkshape::core::parse_sketch_json(text);
    if (sketch.strokes.size() > 16) return 0;  // keep each run short; the search is not what is fuzzed
    inkshape::core::FiguralCompletionOptions o;
    o.table = &table;
    const inkshape::core::FiguralCompletion f = inkshape::core::complete_figure(sketch, o);
    if (f.configurations.empty()) __builtin_trap();  // success means at least one configuration
    (void)inkshape::core::huffman_violations(f.configurations.front().drawing);
  } catch (const inkshape::core::InvalidInput&) {}
  return 0;
}
