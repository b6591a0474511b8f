#pragma once

namespace inkshape::device_proto {

/// Outcome of every device-proto call: the firmware side has no exceptions.
enum class Status {
  ok,
  buffer_too_small,
  wrong_report_id,
  wrong_length,
  value_out_of_range,
  unknown_request,
};

/// A short constant name for a status, for logs and test messages.
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::buffer_too_small: return "buffer too small";
    case Status::wrong_report_id: return "wrong report id";
    case Status::wrong_length: return "wrong length";
    case Status::value_out_of_range: return "value out of range";
    case Status::unknown_request: return "unknown request";
  }
  return "unknown";
}

}  // namespace inkshape::device_proto
