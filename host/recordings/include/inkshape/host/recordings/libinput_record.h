#pragma once

#include <string_view>

#include "inkshape/host/recordings/evdev_recording.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// Reads libinput's `libinput record` YAML, file version 1 (docs/trace_formats.md §2.3): the
/// pen's node among the `devices` (its `evdev` name, id, codes, absinfo and properties) and its
/// `evdev` event frames; `libinput` event entries and keys the format does not define are
/// skipped, as the format asks of parsers. A file of several devices (`--all`, `--multiple`)
/// plays its first pen tablet and says so in `notes`. Errors name the line.
Expected<EvdevRecording> parse_libinput_record(std::string_view text);

}  // namespace inkshape::host
