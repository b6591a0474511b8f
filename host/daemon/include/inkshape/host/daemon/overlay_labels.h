#pragma once

#include <cstdint>

/// The overlay's curve labels (docs/protocol.md, overlay): what each 2D curve over the drawing is.
namespace inkshape::host::overlay_label {
inline constexpr std::uint8_t drawn = 0;          // contour mode: a visible contour drawn
inline constexpr std::uint8_t hidden_plus = 1;    // ... a hidden contour of Huffman label 1
inline constexpr std::uint8_t hidden_minus = 2;   // ... and of label 2
inline constexpr std::uint8_t hidden_cusp = 3;    // ... a diamond around a hidden cusp
inline constexpr std::uint8_t handle = 4;         // ... a square around a movable control point
inline constexpr std::uint8_t curve = 5;          // curves mode: the selected curve as this view sees it
inline constexpr std::uint8_t epipolar_line = 6;  // ... one of its epipolar lines, across the canvas
inline constexpr std::uint8_t section_plane = 7;  // ... the square of the plane a section is drawn on
}  // namespace inkshape::host::overlay_label
