#pragma once

#include <string>
#include <string_view>

#include "inkshape/util/expected.h"

namespace inkshape::util {

/// Reads a whole file into memory; the error names the path and the reason.
Expected<std::string> read_text_file(const std::string& path);

/// Writes a file so that readers see the old content or the new, never a part: the data goes to
/// a temporary file beside it, is flushed to disk (fsync), then renamed over the target. On any
/// failure (full disk, missing folder, a directory in the way) the temporary file is removed,
/// the target is untouched, and the error says what failed and why.
Expected<void> write_file_atomic(const std::string& path, std::string_view data);

}  // namespace inkshape::util
