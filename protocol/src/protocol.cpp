#include "inkshape/protocol/protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace inkshape::protocol {

namespace {

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { raw(&v, 2); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void f32(float v) { raw(&v, 4); }
  void str(const std::string& s) {
    const auto n = static_cast<std::uint16_t>(std::min<std::size_t>(s.size(), 0xFFFF));
    u16(n);
    out_.insert(out_.end(), s.begin(), s.begin() + n);
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    if (!v.empty()) raw(v.data(), v.size() * sizeof(T));
  }
  std::vector<std::uint8_t>& bytes() { return out_; }

 private:
  // The wire is little-endian, as is every machine we build for (static_assert below).
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  std::vector<std::uint8_t> out_;
};
static_assert(std::endian::native == std::endian::little, "the protocol codec assumes a little-endian host");

class Reader {
 public:
  Reader(std::span<const std::uint8_t> b, const char* what) : b_(b), what_(what) {}
  bool u8(std::uint8_t& v) { return raw(&v, 1); }
  bool u16(std::uint16_t& v) { return raw(&v, 2); }
  bool u32(std::uint32_t& v) { return raw(&v, 4); }
  bool f32(float& v) { return raw(&v, 4); }
  bool str(std::string& s) {
    std::uint16_t n;
    if (!u16(n) || remaining() < n) return false;
    s.assign(reinterpret_cast<const char*>(b_.data() + at_), n);
    at_ += n;
    return true;
  }
  // `count` elements of T, checked against what is left before anything is allocated.
  template <typename T>
  bool array(std::vector<T>& v, std::uint64_t count) {
    if (count > remaining() / sizeof(T)) return false;
    v.resize(static_cast<std::size_t>(count));
    return count == 0 || raw(v.data(), static_cast<std::size_t>(count) * sizeof(T));
  }
  std::size_t remaining() const { return b_.size() - at_; }
  Error error(const std::string& why) const { return make_error(std::string(what_) + " frame: " + why); }

 private:
  bool raw(void* p, std::size_t n) {
    if (remaining() < n) return false;
    std::memcpy(p, b_.data() + at_, n);
    at_ += n;
    return true;
  }
  std::span<const std::uint8_t> b_;
  std::size_t at_ = 0;
  const char* what_;
};

}  // namespace

std::string default_socket_path() {
  const char* dir = std::getenv("XDG_RUNTIME_DIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/inkshape.sock";
}

std::array<float, 3> part_colour(std::uint32_t part) {
  const double g = part * 0.61803398875;
  const auto h = static_cast<float>(g - std::floor(g));
  constexpr float tau = 6.2831853f;
  return {0.78f + 0.12f * std::cos(tau * h), 0.66f + 0.1f * std::cos(tau * (h + 0.33f)),
          0.56f + 0.12f * std::cos(tau * (h + 0.66f))};
}

namespace {

// Each frame's type and payload (docs/protocol.md, Frames).
void write_payload(Writer& w, const Hello& h) {
  w.u16(static_cast<std::uint16_t>(Type::hello));
  w.u16(h.version);
  w.str(h.name);
}

void write_payload(Writer& w, const Ink& i) {
  w.u16(static_cast<std::uint16_t>(Type::ink));
  w.u32(i.stroke);
  w.u8(static_cast<std::uint8_t>(i.state));
  w.u32(static_cast<std::uint32_t>(i.points.size()));
  w.array(i.points);
}

void write_payload(Writer& w, const MeshFrame& m) {
  w.u16(static_cast<std::uint16_t>(Type::mesh));
  w.u32(m.part);
  w.u32(m.parent);
  for (float v : m.transform) w.f32(v);
  w.u32(static_cast<std::uint32_t>(m.positions.size() / 3));
  w.array(m.positions);
  w.array(m.normals);
  w.u32(static_cast<std::uint32_t>(m.indices.size() / 3));
  w.array(m.indices);
}

void write_payload(Writer& w, const Remove& r) {
  w.u16(static_cast<std::uint16_t>(Type::remove));
  w.u32(r.part);
}

void write_payload(Writer& w, const Overlay& o) {
  w.u16(static_cast<std::uint16_t>(Type::overlay));
  w.u32(static_cast<std::uint32_t>(o.curves.size()));
  for (const auto& c : o.curves) {
    w.u8(c.label);
    w.u32(static_cast<std::uint32_t>(c.points.size()));
    w.array(c.points);
  }
}

void write_payload(Writer& w, const StatusMessage& s) {
  w.u16(static_cast<std::uint16_t>(Type::status));
  w.str(s.mode);
  w.str(s.text);
}

void write_payload(Writer& w, const SceneEnd& e) {
  w.u16(static_cast<std::uint16_t>(Type::scene_end));
  w.u32(e.parts);
  w.u8(e.input_ended ? 1 : 0);
}

void write_payload(Writer& w, const PartInfo& p) {
  w.u16(static_cast<std::uint16_t>(Type::part));
  w.u32(p.part);
  w.str(p.name);
  for (float v : p.colour) w.f32(v);
}

void write_payload(Writer& w, const Command& c) {
  w.u16(static_cast<std::uint16_t>(Type::command));
  w.u8(static_cast<std::uint8_t>(c.kind));
  w.str(c.argument);
}

void write_payload(Writer& w, const HandleDrag& d) {
  w.u16(static_cast<std::uint16_t>(Type::handle_drag));
  for (float v : {d.x0, d.y0, d.x, d.y}) w.f32(v);
  w.u8(static_cast<std::uint8_t>(d.state));
}

void write_payload(Writer& w, const ViewCamera& c) {
  w.u16(static_cast<std::uint16_t>(Type::camera));
  for (float v : c.rotation) w.f32(v);
  w.u8(static_cast<std::uint8_t>(c.projection));
  w.f32(c.eye_distance);
}

}  // namespace

std::vector<std::uint8_t> encode(const Frame& frame) {
  Writer w;
  w.u32(0);  // length, patched below
  std::visit([&](const auto& f) { write_payload(w, f); }, frame);
  std::vector<std::uint8_t>& b = w.bytes();
  const auto length = static_cast<std::uint32_t>(b.size() - 4);
  std::memcpy(b.data(), &length, 4);
  return std::move(b);
}

namespace {

Expected<Frame> read_hello(Reader& r) {
  Hello h;
  if (!r.u16(h.version) || !r.str(h.name)) return r.error("truncated");
  return Frame{std::move(h)};
}

Expected<Frame> read_ink(Reader& r) {
  Ink i;
  std::uint8_t state;
  std::uint32_t n;
  if (!r.u32(i.stroke) || !r.u8(state) || !r.u32(n)) return r.error("truncated");
  if (state > 2) return r.error("unknown stroke state " + std::to_string(state));
  i.state = static_cast<Ink::State>(state);
  if (!r.array(i.points, n)) return r.error("point count " + std::to_string(n) + " exceeds the frame");
  return Frame{std::move(i)};
}

Expected<Frame> read_mesh(Reader& r) {
  MeshFrame m;
  if (!r.u32(m.part) || !r.u32(m.parent)) return r.error("truncated");
  for (float& v : m.transform)
    if (!r.f32(v)) return r.error("truncated transform");
  std::uint32_t nv, nt;
  if (!r.u32(nv)) return r.error("truncated");
  if (!r.array(m.positions, 3ull * nv) || !r.array(m.normals, 3ull * nv))
    return r.error("vertex count " + std::to_string(nv) + " exceeds the frame");
  if (!r.u32(nt) || !r.array(m.indices, 3ull * nt)) return r.error("triangle count exceeds the frame");
  for (std::uint32_t idx : m.indices)
    if (idx >= nv)
      return r.error("index " + std::to_string(idx) + " out of range (" + std::to_string(nv) + " vertices)");
  return Frame{std::move(m)};
}

Expected<Frame> read_remove(Reader& r) {
  Remove x;
  if (!r.u32(x.part)) return r.error("truncated");
  return Frame{std::move(x)};
}

Expected<Frame> read_overlay(Reader& r) {
  Overlay o;
  std::uint32_t nc;
  if (!r.u32(nc)) return r.error("truncated");
  if (nc > r.remaining() / 5) return r.error("curve count exceeds the frame");
  o.curves.resize(nc);
  for (auto& c : o.curves) {
    std::uint32_t n;
    if (!r.u8(c.label) || !r.u32(n) || !r.array(c.points, n)) return r.error("truncated curve");
  }
  return Frame{std::move(o)};
}

Expected<Frame> read_status(Reader& r) {
  StatusMessage s;
  if (!r.str(s.mode) || !r.str(s.text)) return r.error("truncated");
  return Frame{std::move(s)};
}

Expected<Frame> read_scene_end(Reader& r) {
  SceneEnd e;
  std::uint8_t ended;
  if (!r.u32(e.parts) || !r.u8(ended)) return r.error("truncated");
  if (ended > 1) return r.error("input_ended must be 0 or 1");
  e.input_ended = ended == 1;
  return Frame{std::move(e)};
}

Expected<Frame> read_part(Reader& r) {
  PartInfo p;
  if (!r.u32(p.part) || !r.str(p.name)) return r.error("truncated");
  for (float& v : p.colour)
    if (!r.f32(v)) return r.error("truncated colour");
  for (float v : p.colour)
    if (!(v >= 0 && v <= 1)) return r.error("a colour component is outside 0-1");
  return Frame{std::move(p)};
}

Expected<Frame> read_command(Reader& r) {
  Command c;
  std::uint8_t kind;
  if (!r.u8(kind) || !r.str(c.argument)) return r.error("truncated");
  if (kind < 1 || kind > 6) return r.error("unknown command " + std::to_string(kind));
  c.kind = static_cast<Command::Kind>(kind);
  return Frame{std::move(c)};
}

Expected<Frame> read_handle_drag(Reader& r) {
  HandleDrag d;
  std::uint8_t state;
  if (!r.f32(d.x0) || !r.f32(d.y0) || !r.f32(d.x) || !r.f32(d.y) || !r.u8(state)) return r.error("truncated");
  if (state > 2) return r.error("unknown drag state " + std::to_string(state));
  for (float v : {d.x0, d.y0, d.x, d.y})
    if (!std::isfinite(v)) return r.error("a position is not finite");
  d.state = static_cast<HandleDrag::State>(state);
  return Frame{d};
}

Expected<Frame> read_camera(Reader& r) {
  ViewCamera c;
  for (float& v : c.rotation)
    if (!r.f32(v)) return r.error("truncated rotation");
  std::uint8_t projection;
  if (!r.u8(projection) || !r.f32(c.eye_distance)) return r.error("truncated");
  if (projection > 1) return r.error("unknown projection " + std::to_string(projection));
  for (float v : c.rotation)
    if (!std::isfinite(v)) return r.error("the rotation is not finite");
  if (!std::isfinite(c.eye_distance)) return r.error("the eye distance is not finite");
  c.projection = static_cast<ViewCamera::Projection>(projection);
  return Frame{c};
}

/// Each frame type's name (for errors) and payload reader (docs/protocol.md).
struct FrameType {
  Type type;
  const char* name;
  Expected<Frame> (*read)(Reader&);
};
constexpr FrameType kFrameTypes[] = {
    {Type::hello, "hello", read_hello},
    {Type::ink, "ink", read_ink},
    {Type::mesh, "mesh", read_mesh},
    {Type::remove, "remove", read_remove},
    {Type::overlay, "overlay", read_overlay},
    {Type::status, "status", read_status},
    {Type::scene_end, "scene_end", read_scene_end},
    {Type::part, "part", read_part},
    {Type::command, "command", read_command},
    {Type::handle_drag, "handle_drag", read_handle_drag},
    {Type::camera, "camera", read_camera},
};

}  // namespace

Expected<Frame> decode(std::uint16_t type, std::span<const std::uint8_t> payload) {
  for (const FrameType& t : kFrameTypes) {
    if (static_cast<std::uint16_t>(t.type) != type) continue;
    Reader r(payload, t.name);
    auto frame = t.read(r);
    if (frame && r.remaining() != 0) return r.error(std::to_string(r.remaining()) + " trailing bytes");
    return frame;
  }
  return make_error("unknown frame type " + std::to_string(type));
}

Expected<std::optional<Frame>> FrameReader::next() {
  if (buffered() < 4) return std::optional<Frame>{};
  std::uint32_t length;
  std::memcpy(&length, buffer_.data() + start_, 4);
  if (length < 2) return make_error("frame length " + std::to_string(length) + " is too short");
  if (length > max_frame_)
    return make_error("frame of " + std::to_string(length) + " bytes refused (limit " + std::to_string(max_frame_) +
                      ")");
  if (buffered() < 4u + length) return std::optional<Frame>{};
  std::uint16_t type;
  std::memcpy(&type, buffer_.data() + start_ + 4, 2);
  auto frame = decode(type, std::span(buffer_.data() + start_ + 6, length - 2));
  start_ += 4u + length;
  // Compact now and then so the buffer does not grow with the stream.
  if (start_ > (1u << 20) || start_ == buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  if (!frame) return frame.error();
  return std::optional<Frame>(std::move(*frame));
}

}  // namespace inkshape::protocol
