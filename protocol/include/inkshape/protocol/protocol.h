#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "inkshape/util/expected.h"

/// The daemon <-> viewer wire protocol (docs/protocol.md): length-prefixed, versioned binary
/// frames over a Unix domain socket. Little-endian throughout.
///   frame = u32 length (of what follows) | u16 type | payload
namespace inkshape::protocol {

inline constexpr std::uint16_t kVersion = 5;  // 2: complete; 3: handle_drag; 4: camera; 5: part (docs/protocol.md)
/// Frames longer than this are refused (a mesh of ~1.5 M triangles fits).
inline constexpr std::uint32_t kDefaultMaxFrame = 64u << 20;

enum class Type : std::uint16_t {
  hello = 1,
  ink = 2,
  mesh = 3,
  remove = 4,
  overlay = 5,
  status = 6,
  scene_end = 7,     // every part of the current scene has been sent
  part = 8,          // daemon -> viewer, version 5
  command = 16,      // viewer -> daemon
  handle_drag = 17,  // viewer -> daemon, version 3
  camera = 18,       // viewer -> daemon, version 4
};

struct Hello {
  std::uint16_t version = kVersion;
  std::string name;  // "inkshaped 0.1", "inkshape-view 0.1"
  friend bool operator==(const Hello&, const Hello&) = default;
};

/// Live points of the stroke being drawn, canvas pixels.
struct Ink {
  enum class State : std::uint8_t { drawing = 0, ended = 1, cancelled = 2 };
  std::uint32_t stroke = 0;
  State state = State::drawing;
  std::vector<std::array<float, 3>> points;  // x, y, pressure
  friend bool operator==(const Ink&, const Ink&) = default;
};

/// One part's mesh in its own frame, with the frame's world transform (column-major 4x4).
struct MeshFrame {
  std::uint32_t part = 0;
  std::uint32_t parent = 0;  // 0 = none
  std::array<float, 16> transform{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::vector<float> positions;        // xyz per vertex
  std::vector<float> normals;          // xyz per vertex
  std::vector<std::uint32_t> indices;  // three per triangle
  friend bool operator==(const MeshFrame&, const MeshFrame&) = default;
};

/// A part's name as the exports write it ("part3_blob3") and the colour viewers show it in
/// (linear RGB, 0-1); sent to viewers of version 5 or later.
struct PartInfo {
  std::uint32_t part = 0;
  std::string name;
  std::array<float, 3> colour{0.8f, 0.7f, 0.6f};
  friend bool operator==(const PartInfo&, const PartInfo&) = default;
};

/// The soft clay colour a viewer shows part `part` in: golden-ratio hues over its id, so
/// neighbouring ids differ (docs/protocol.md, the part frame).
std::array<float, 3> part_colour(std::uint32_t part);

struct Remove {
  std::uint32_t part = 0;
  friend bool operator==(const Remove&, const Remove&) = default;
};

/// 2D curves over the drawing (hidden contours and their labels), canvas pixels.
struct Overlay {
  struct Curve {
    std::uint8_t label = 0;
    std::vector<std::array<float, 2>> points;
    friend bool operator==(const Curve&, const Curve&) = default;
  };
  std::vector<Curve> curves;
  friend bool operator==(const Overlay&, const Overlay&) = default;
};

struct StatusMessage {
  std::string mode;  // blobs, contour, curves
  std::string text;
  friend bool operator==(const StatusMessage&, const StatusMessage&) = default;
};

struct SceneEnd {
  std::uint32_t parts = 0;
  bool input_ended = false;  // the daemon's input is over (a replay ended): this scene is final
  friend bool operator==(const SceneEnd&, const SceneEnd&) = default;
};

struct Command {
  enum class Kind : std::uint8_t {
    mode = 1,
    undo = 2,
    redo = 3,
    choose_alternative = 4,
    export_scene = 5,
    complete = 6
  };
  Kind kind = Kind::undo;
  std::string argument;  // the mode's name, the alternative's index, the export folder
  friend bool operator==(const Command&, const Command&) = default;
};

/// A hidden contour's control point dragged in the viewer (seed §3.8), canvas pixels: the drag
/// began at (x0, y0), over one of the overlay's handles, and the pointer is now at (x, y).
struct HandleDrag {
  enum class State : std::uint8_t { moving = 0, released = 1, cancelled = 2 };
  float x0 = 0, y0 = 0, x = 0, y = 0;
  State state = State::moving;
  friend bool operator==(const HandleDrag&, const HandleDrag&) = default;
};

/// The view the viewer shows (seed §5.1.2 step 1), sent as the user orbits, so that pen strokes land
/// in the view the user sees: `rotation` maps world to view (row-major; rows right, up, toward the
/// eye), orthographic or perspective with the eye `eye_distance` world units from the origin. Pan
/// and zoom are the viewer's own: they move the drawing and the scene alike.
struct ViewCamera {
  enum class Projection : std::uint8_t { orthographic = 0, perspective = 1 };
  std::array<float, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Projection projection = Projection::orthographic;
  float eye_distance = 20;
  friend bool operator==(const ViewCamera&, const ViewCamera&) = default;
};

/// What a viewer asks of the daemon.
using ViewerRequest = std::variant<Command, HandleDrag, ViewCamera>;

/// Where the daemon listens and viewers connect by default: $XDG_RUNTIME_DIR/inkshape.sock, or
/// /tmp/inkshape.sock without a runtime folder.
std::string default_socket_path();

using Frame = std::variant<Hello, Ink, MeshFrame, Remove, Overlay, StatusMessage, SceneEnd, PartInfo, Command,
                           HandleDrag, ViewCamera>;

/// The frame's bytes on the wire, header included.
std::vector<std::uint8_t> encode(const Frame& frame);

/// Decodes one payload of a given type. Errors name the type and what is wrong (truncated,
/// counts that do not fit the length, indices out of range, trailing bytes, unknown type).
Expected<Frame> decode(std::uint16_t type, std::span<const std::uint8_t> payload);

/// Splits a byte stream into frames. Feed what the socket gave; take frames until none is left.
/// A frame longer than the limit, or one that does not decode, is an error after which the
/// stream is unusable (the peer is dropped).
class FrameReader {
 public:
  explicit FrameReader(std::uint32_t max_frame = kDefaultMaxFrame) : max_frame_(max_frame) {}
  void feed(std::span<const std::uint8_t> bytes) { buffer_.insert(buffer_.end(), bytes.begin(), bytes.end()); }
  /// The next complete frame; an empty optional-like Ok(nullopt) means "need more bytes".
  Expected<std::optional<Frame>> next();
  std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  std::uint32_t max_frame_;
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
};

}  // namespace inkshape::protocol
