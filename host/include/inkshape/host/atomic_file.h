#pragma once

#include <string>
#include <string_view>

#include "inkshape/host/expected.h"

namespace inkshape::host {

/// Writes a file so that readers see the old content or the new, never a part: the data goes to
/// a temporary file beside it, is flushed to disk (fsync), then renamed over the target. On any
/// failure (full disk, missing folder, a directory in the way) the temporary file is removed,
/// the target is untouched, and the error says what failed and why.
Status write_file_atomic(const std::string& path, std::string_view data);

}  // namespace inkshape::host
