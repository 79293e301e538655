// How far llvmpipe's rasterisation may stray from GL's exact one: the uncertainties the
// reference allows for at edges, in depth and in interpolated varyings.
#pragma once

namespace shadecheck::reference {

/// Distance in pixels within which a pixel centre's coverage by an edge is uncertain: llvmpipe
/// snaps vertices to 1/256 pixel, and float vertex transforms move them by about 1e-4 pixel.
inline constexpr double kEdgeUncertaintyPixels = 1.0 / 128.0;

/// One step of the GL_DEPTH_COMPONENT24 depth buffer, in window depth.
inline constexpr double kDepthStep = 1.0 / 16777215.0;  // 1 / (2^24 - 1)

/// How far llvmpipe's float window depth of one fragment may lie from the reference's, on a
/// triangle of constant depth: 5·2^-24. Interpolation: docs/numerics.md measures affine varyings
/// within 1.9·2^-24 of the largest vertex value, and window depth is in [0, 1], so 2·2^-24.
/// Vertex transform: a float gl_Position from one matrix-vector product and its divide by w leave
/// z_ndc in [-1, 1] within about 4 ulp (4·2^-24), halved by the viewport's z/2 + 1/2, whose two
/// roundings add up to 2^-24 more: 3·2^-24.
inline constexpr double kFragmentDepthError = 5.0 / 16777216.0;

/// Window depths closer than this to a cleared depth are undecidable for GL_LESS: one 24-bit step
/// (depths less than a step apart may quantise to one value, and GL_LESS then fails) plus one
/// fragment's kFragmentDepthError, about 6·2^-24. Between two fragments the band is kDepthStep
/// plus the error of each (11·2^-24 for constant depths).
inline constexpr double kDepthUncertainty = kDepthStep + kFragmentDepthError;

/// A sloped triangle's fragments err by its depth slope (|dz/dx| + |dz/dy|, per pixel) times
/// this many pixels more: llvmpipe evaluates the depth plane from the framebuffer origin in
/// float, a few roundings of terms up to slope·(x + y), about 4·2^-24·(x + y) px (4.9e-4 px for
/// images up to 1024 x 1024), at vertices that float transforms move by about 1e-4 px.
inline constexpr double kDepthSlopeErrorPixels = 1.0 / 1024.0;

/// Relative error of a varying llvmpipe interpolates, as a multiple of 2^-24 of the largest
/// magnitude among the triangle's vertex values: above the largest error llvmpipe showed
/// (docs/numerics.md gives it; GLSL sets no bound).
inline constexpr double kAffineInterpolationError = 2.0;
inline constexpr double kPerspectiveInterpolationError = 4.0;

}  // namespace shadecheck::reference
