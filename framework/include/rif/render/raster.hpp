#pragma once
/// @file An offscreen renderer for pictures of parts and designs (PNG files the instructions,
/// stats.md and the README show): triangle meshes seen in parallel projection from a direction
/// above the floor, flat-shaded with two lights, with dark lines on silhouettes and creases, and
/// arrows drawn over them. Rendered on the CPU with a depth buffer and supersampling, so it
/// needs no display and gives the same pixels on every machine.
///
/// ```cpp
/// rif::render::Scene scene;
/// scene.meshes.push_back({&mesh_in_mm, rif::render::Affine::identity(), {0.9, 0.6, 0.1}});
/// scene.arrows.push_back({{0, 0, 500}, {0, 0, 300}, {0.8, 0.1, 0.1}});
/// const rif::render::Image image = rif::render::render(scene, rif::render::View{});
/// ```

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rif/geometry/mesh_query.hpp"

namespace rif::render {

/// A colour, each channel in [0, 1].
using Colour = std::array<double, 3>;

/// An affine map world = linear * p + offset (mm).
struct Affine {
  std::array<std::array<double, 3>, 3> linear{};
  std::array<double, 3> offset{};
  /// The identity.
  static Affine identity();
  /// The point p mapped.
  std::array<double, 3> apply(const std::array<double, 3>& p) const;
};

/// One mesh of a scene.
struct SceneMesh {
  /// The triangles (counter-clockwise seen from outside), in the units `place` expects; not
  /// owned, must outlive the call.
  const TriangleMesh* mesh = nullptr;
  /// Where it goes (to mm).
  Affine place = Affine::identity();
  /// Its colour.
  Colour colour{0.8, 0.8, 0.8};
  /// 1: opaque; less: drawn see-through over the opaque meshes (a ghost of what is not there).
  double opacity = 1.0;
  /// Drawn with a thicker outline.
  bool highlight = false;
};

/// An arrow from `from` to `to` (mm), drawn over everything.
struct SceneArrow {
  std::array<double, 3> from{};
  std::array<double, 3> to{};
  Colour colour{0.85, 0.1, 0.1};
};

/// What to draw.
struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<SceneArrow> arrows;
};

/// How to look at it. The scene is fitted into the picture with `margin` on every side.
struct View {
  /// Width and height of the picture, pixels.
  int width = 960;
  int height = 720;
  /// Where the camera looks from, degrees: azimuth counter-clockwise from +x about +z, and
  /// elevation above the floor (the default sees the front (-y), the right side (+x) and the top).
  double azimuth = -55;
  double elevation = 28;
  /// Samples per pixel along each axis (edges are smoothed over n x n samples).
  int supersample = 3;
  /// Background colour.
  Colour background{1, 1, 1};
  /// Share of the picture left free at each side.
  double margin = 0.05;
  /// Draw dark lines on silhouettes and creases.
  bool outlines = true;
};

/// A picture: `width` x `height` pixels, RGB, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  /// 3 bytes per pixel.
  std::vector<std::uint8_t> rgb;
  /// The pixel at (x, y) as {r, g, b}.
  std::array<std::uint8_t, 3> at(int x, int y) const;
};

/// Renders `scene` as `view` says. An empty scene gives the background alone. Throws
/// std::invalid_argument for a picture size or supersampling out of [1, 8192] and [1, 8].
Image render(const Scene& scene, const View& view);

}  // namespace rif::render
