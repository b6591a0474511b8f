#include "inkshape/host/serial/serial_pen_source.h"

#include <algorithm>
#include <thread>
#include <utility>

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::host {
namespace {

using device_proto::Frame;
using device_proto::FrameKind;

constexpr std::uint16_t kBusRs232 = 0x13;  // linux/input.h BUS_RS232
constexpr std::size_t kMaxDescriptor = 4096;

std::uint16_t le16(const Frame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}

const char* request_name(FrameKind kind) {
  switch (kind) {
    case FrameKind::get_descriptor: return "get_descriptor";
    case FrameKind::get_feature: return "get_feature";
    case FrameKind::set_feature: return "set_feature";
    case FrameKind::start: return "start";
    case FrameKind::stop: return "stop";
    case FrameKind::get_stats: return "get_stats";
    case FrameKind::get_identity: return "get_identity";
    default: return "request";
  }
}

}  // namespace

Expected<std::unique_ptr<SerialPenSource>> SerialPenSource::open(const SerialOpenOptions& options) {
  auto port = SerialPort::open(options.path, options.baud);
  if (!port) return port.error();
  std::unique_ptr<SerialPenSource> source(new SerialPenSource(std::move(*port), options));
  if (auto r = source->handshake(); !r) return r.error();
  return source;
}

SerialPenSource::SerialPenSource(SerialPort port, SerialOpenOptions options)
    : port_(std::move(port)),
      identity_(tty_identity(options.path, options.tty_roots)),
      options_(std::move(options)),
      start_(std::chrono::steady_clock::now()) {}

double SerialPenSource::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

Expected<void> SerialPenSource::handshake() {
  auto id = request(FrameKind::get_identity);
  if (!id) return id.error();
  if (id->size < 6) return make_error(options_.path + ": the tablet's identity is too short");
  DeviceInfo info;
  info.vendor_id = le16(*id, 0);
  info.product_id = le16(*id, 2);
  info.name.assign(reinterpret_cast<const char*>(id->data + 6), id->size - 6u);
  info.path = options_.path;
  info.bus = kBusRs232;
  auto descriptor = read_descriptor();
  if (!descriptor) return descriptor.error();
  info.report_descriptor = std::move(*descriptor);
  if (options_.report_rate_hz) {
    if (auto r = set_report_rate(*options_.report_rate_hz); !r) return r;
  }
  if (auto r = request(FrameKind::start); !r) return r.error();
  devices_ = {std::move(info)};
  return Ok{};
}

Expected<std::vector<std::uint8_t>> SerialPenSource::read_descriptor() {
  std::vector<std::uint8_t> d;
  for (;;) {
    const std::uint8_t at[2] = {static_cast<std::uint8_t>(d.size() & 0xFF), static_cast<std::uint8_t>(d.size() >> 8)};
    auto chunk = request(FrameKind::get_descriptor, at);
    if (!chunk) return chunk.error();
    if (chunk->size < 4) return make_error(options_.path + ": a descriptor chunk too short");
    const std::size_t total = le16(*chunk, 0);
    if (total > kMaxDescriptor)
      return make_error(options_.path + ": the tablet announces a " + std::to_string(total) + "-byte descriptor");
    d.insert(d.end(), chunk->data + 4, chunk->data + chunk->size);
    if (d.size() >= total) {
      d.resize(total);
      return d;
    }
    if (chunk->size == 4) return make_error(options_.path + ": the tablet's descriptor ends early");
  }
}

Expected<void> SerialPenSource::set_report_rate(std::uint16_t hz) {
  const std::uint8_t id[1] = {device_proto::kCapabilitiesReportId};
  auto feature = request(FrameKind::get_feature, id);
  if (!feature) return feature.error();
  device_proto::Capabilities caps;
  if (device_proto::decode_capabilities(feature->bytes(), caps) != device_proto::Status::ok)
    return make_error(options_.path + ": the tablet's capabilities report is malformed");
  caps.report_rate_hz = hz;
  std::uint8_t report[device_proto::kCapabilitiesReportSize];
  (void)device_proto::encode_capabilities(caps, report);
  if (auto r = request(FrameKind::set_feature, report); !r)
    return make_error(r.error().message + " (rates " + std::to_string(device_proto::kMinReportRateHz) + "-" +
                      std::to_string(device_proto::kMaxReportRateHz) + " Hz)");
  return Ok{};
}

/// Sends a request and waits for its answer, sending it again after each timeout
/// (docs/serial_link.md §3). A descriptor chunk's answer must carry the offset asked for, so a
/// late answer to an earlier attempt is not taken for the current one.
Expected<Frame> SerialPenSource::request(FrameKind kind, std::span<const std::uint8_t> data) {
  std::uint8_t frame[device_proto::kMaxFrameSize];
  std::size_t n = 0;
  (void)device_proto::encode_frame(static_cast<std::uint8_t>(kind), data, frame, &n);
  for (int attempt = 0; attempt < options_.request_attempts; ++attempt) {
    if (attempt > 0) ++retries_;
    if (!port_ || !port_->write({frame, n})) return make_error(options_.path + ": the link closed");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.request_timeout_ms);
    for (;;) {
      Frame answer;
      while (take_answer(kind, answer)) {
        if (answer.kind == static_cast<std::uint8_t>(FrameKind::error))
          return make_error(options_.path + ": the tablet refused " + request_name(kind) + ": " +
                            device_proto::to_string(static_cast<device_proto::Status>(answer.data[1])));
        if (kind != FrameKind::get_descriptor ||
            (answer.size >= 4 && answer.data[2] == data[0] && answer.data[3] == data[1]))
          return answer;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      std::string bytes;
      if (port_->read(static_cast<int>(left.count()), bytes) == SerialPort::Status::closed)
        return make_error(options_.path + ": the link closed");
      take_bytes(bytes);
    }
  }
  return make_error(options_.path + ": no answer to " + request_name(kind) + " after " +
                    std::to_string(options_.request_attempts) + " attempts: is the tablet's firmware running, at " +
                    std::to_string(options_.baud) + " baud?");
}

bool SerialPenSource::take_answer(FrameKind kind, Frame& answer) {
  while (!answers_.empty()) {
    answer = answers_.front();
    answers_.pop_front();
    const bool error_for_it = answer.kind == static_cast<std::uint8_t>(FrameKind::error) && answer.size == 2 &&
                              answer.data[0] == static_cast<std::uint8_t>(kind);
    if (error_for_it || answer.kind == device_proto::answer_kind(kind)) return true;
  }
  return false;
}

void SerialPenSource::take_frame(const Frame& f, double t) {
  if (f.kind == static_cast<std::uint8_t>(FrameKind::input_report))
    pending_.push_back({0, t, {f.data, f.data + f.size}, 0});
  else
    answers_.push_back(f);
}

void SerialPenSource::take_bytes(const std::string& bytes) {
  if (bytes.empty()) return;
  last_byte_ = std::chrono::steady_clock::now();
  const double t = now_s();
  Frame f;
  for (const char c : bytes) {
    decoder_.push(static_cast<std::uint8_t>(c));
    while (decoder_.next(f)) take_frame(f, t);
  }
}

/// One wait on the link. When it has been quiet for a while (5 ms: thirty frames' time at the
/// link's rate), a frame candidate still incomplete is noise and the frames behind it are taken.
void SerialPenSource::poll_port(int timeout_ms) {
  std::string bytes;
  const SerialPort::Status status = port_->read(timeout_ms, bytes);
  take_bytes(bytes);
  const bool quiet = std::chrono::steady_clock::now() - last_byte_ >= std::chrono::milliseconds(5);
  if (status != SerialPort::Status::ok && (quiet || status == SerialPort::Status::closed)) {
    Frame f;
    while (decoder_.buffered() > 0) {
      if (decoder_.next_when_idle(f)) take_frame(f, now_s());
    }
  }
  if (status == SerialPort::Status::closed) link_closed_ = true;
}

Expected<device_proto::LinkStats> SerialPenSource::tablet_stats() {
  auto answer = request(FrameKind::get_stats);
  if (!answer) return answer.error();
  device_proto::LinkStats stats;
  if (device_proto::decode_link_stats(answer->bytes(), stats) != device_proto::Status::ok)
    return make_error(options_.path + ": the tablet's stats are malformed");
  return stats;
}

std::optional<std::string> SerialPenSource::reopen_path() const {
  if (!identity_) return options_.path;
  if (auto now = find_tty(*identity_, options_.tty_roots)) return now;
  // The old node may have gone to another tablet meanwhile: only one that is no other USB tty.
  const auto there = tty_identity(options_.path, options_.tty_roots);
  if (!there || there->same_device(*identity_)) return options_.path;
  return std::nullopt;
}

std::optional<std::string> SerialPenSource::reconnect() {
  const auto path = reopen_path();
  if (!path) return std::nullopt;
  auto port = SerialPort::open(*path, options_.baud);
  if (!port) return std::nullopt;
  port_ = std::move(*port);
  decoder_ = {};
  answers_.clear();
  link_closed_ = false;
  const std::string old_path = std::exchange(options_.path, *path);
  if (handshake()) return *path == old_path ? *path : *path + " (was " + old_path + ")";
  options_.path = old_path;
  port_.reset();
  return std::nullopt;
}

ReadResult SerialPenSource::try_reopen(int timeout_ms) {
  ReadResult r;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ >= std::chrono::milliseconds(options_.reopen_poll_ms)) {
    last_poll_ = now;
    if (auto where = reconnect()) {
      r.status = ReadResult::Kind::device_added;
      r.message = std::move(*where);
      return r;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(
      timeout_ms < 0 ? options_.reopen_poll_ms : std::min(timeout_ms, options_.reopen_poll_ms)));
  return r;
}

ReadResult SerialPenSource::read(int timeout_ms) {
  ReadResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  while (pending_.empty() && port_ && !link_closed_) {  // bytes may come that complete no report yet
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    poll_port(timeout_ms < 0 ? -1 : static_cast<int>(std::max<std::int64_t>(left.count(), 0)));
    if (timeout_ms >= 0 && std::chrono::steady_clock::now() >= deadline) break;
  }
  if (!pending_.empty()) {
    r.status = ReadResult::Kind::report;
    r.report = std::move(pending_.front());
    pending_.pop_front();
    return r;
  }
  if (link_closed_) {  // after the reports that arrived before it closed
    link_closed_ = false;
    port_.reset();
    last_poll_ = std::chrono::steady_clock::now();
    r.status = ReadResult::Kind::device_lost;
    r.message = options_.path + ": the link closed";
    return r;
  }
  return port_ ? r : try_reopen(timeout_ms);
}

}  // namespace inkshape::host
