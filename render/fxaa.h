// Fast approximate anti-aliasing of a finished RGBA8 frame: FXAA 3.11 in its "quality" form
// (T. Lottes, NVIDIA 2011), on the CPU.
//  1. A pixel is on an edge where the luma range of it and its four direct neighbours is at
//     least max(1/32, 1/8 of their maximum) (luma = 0.299 R + 0.587 G + 0.114 B, 0..1).
//  2. The edge is horizontal or vertical by the larger second difference of luma over the 3x3
//     neighbourhood; its other side is the neighbour across it with the steeper gradient.
//  3. The edge is followed both ways along the line between the two rows (or columns), where
//     the luma is their mean, until that mean leaves the local average by a quarter of the
//     gradient: the span's ends, searched in steps of 1, 1, 1, 1, 1, 1.5, 2, 2, 2, 2, 4, 8
//     pixels.
//  4. The pixel is blended toward the other side by 1/2 - (distance to the nearer end) /
//     (span length) when the luma there varies the way the pixel's does, so a stair step
//     becomes a ramp; at least by 3/4 s^2 of a sub-pixel term s = smoothstep(|mean of the 3x3
//     neighbourhood - centre| / range), which softens single-pixel features.
// Every pixel not on an edge is unchanged.
//
// Chosen over OpenGL 4x multisampling because llvmpipe rasterises each sample: at 1280x720 the
// multisampled draw and its resolve took 14 ms of a 22 ms frame; this pass takes a few ms on
// the CPU, where a GLSL version cost llvmpipe 2 ms per texture fetch over the frame.
#pragma once

#include <cstdint>
#include <vector>

namespace occsim::render {

// Returns the frame (RGBA8, width x height) anti-aliased, top row first; alpha is kept. The rows
// of `rgba` run top-down, or bottom-up (as OpenGL reads them back) if `bottom_up`: the result is
// the same as for the flipped frame, without flipping it first.
std::vector<std::uint8_t> fxaa(const std::vector<std::uint8_t>& rgba, int width, int height,
                               bool bottom_up = false);

}  // namespace occsim::render
