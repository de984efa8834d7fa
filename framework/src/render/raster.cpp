#include "rif/render/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rif::render {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 normalized(const V3& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? V3{v[0] / l, v[1] / l, v[2] / l} : V3{0, 0, 0};
}

// The camera: screen x along `right`, screen y along `up`, depth along `forward`.
struct Camera {
  V3 right{}, up{}, forward{};
  double scale = 1, cx = 0, cy = 0;  // screen = (p . right - cx) * scale + width / 2, y flipped
  int width = 0, height = 0;
  V3 project(const V3& p) const {
    return {(dot(p, right) - cx) * scale + width * 0.5, height * 0.5 - (dot(p, up) - cy) * scale, dot(p, forward)};
  }
};

Camera make_camera(const View& v) {
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const double az = v.azimuth * kDeg, el = v.elevation * kDeg;
  const V3 towards_camera{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  Camera c;
  c.forward = {-towards_camera[0], -towards_camera[1], -towards_camera[2]};
  c.right = normalized(cross(c.forward, {0, 0, 1}));
  c.up = cross(c.right, c.forward);
  return c;
}

using Rgb8 = std::array<std::uint8_t, 3>;

Rgb8 bytes(const Colour& c) {
  const auto b = [](double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255), 0L, 255L)); };
  return {b(c[0]), b(c[1]), b(c[2])};
}

// The supersampled buffers, kept small (14 bytes a sample) and kept per thread from one picture
// to the next: filling fresh memory (page faults) costs more than drawing.
struct Buffers {
  int w = 0, h = 0;
  std::vector<float> depth;
  std::vector<Rgb8> colour;
  std::vector<std::int32_t> id;     // mesh index, -1: background
  std::vector<std::int16_t> facet;  // the face's orientation, to find creases
  std::vector<std::uint8_t> edge;   // outlines: 0 none, 1 line, 2 highlighted line
  void reset(int width, int height, const Colour& background) {
    w = width;
    h = height;
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    depth.assign(n, std::numeric_limits<float>::infinity());
    colour.assign(n, bytes(background));
    id.assign(n, -1);
    facet.assign(n, 0);
    edge.assign(n, 0);
  }
};

std::int16_t facet_key(const V3& n) {
  const auto q = [](double x) { return static_cast<int>(std::lround(x * 4)) + 4; };
  return static_cast<std::int16_t>(q(n[0]) * 81 + q(n[1]) * 9 + q(n[2]));
}

Colour shade(const Colour& base, const V3& n, const Camera& cam) {
  // A key light from the upper left of the camera, a weaker fill from the right, and ambient.
  const V3 key = normalized({-0.45 * cam.right[0] + 0.8 * cam.up[0] - 0.5 * cam.forward[0],
                             -0.45 * cam.right[1] + 0.8 * cam.up[1] - 0.5 * cam.forward[1],
                             -0.45 * cam.right[2] + 0.8 * cam.up[2] - 0.5 * cam.forward[2]});
  const V3 fill = normalized({0.7 * cam.right[0] - 0.7 * cam.forward[0], 0.7 * cam.right[1] - 0.7 * cam.forward[1],
                              0.7 * cam.right[2] - 0.7 * cam.forward[2]});
  const double light = 0.42 + 0.5 * std::max(0.0, dot(n, key)) + 0.18 * std::max(0.0, dot(n, fill));
  return {std::min(1.0, base[0] * light), std::min(1.0, base[1] * light), std::min(1.0, base[2] * light)};
}

// Rasterizes one screen triangle; `write(index, depth)` decides per covered sample.
template <class F>
void raster_triangle(const V3& a, const V3& b, const V3& c, int w, int h, F&& write) {
  const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a[0], b[0], c[0]}))));
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a[0], b[0], c[0]}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a[1], b[1], c[1]}))));
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a[1], b[1], c[1]}))));
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      double w0 = (b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px);
      double w1 = (c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px);
      double w2 = (a[0] - px) * (b[1] - py) - (a[1] - py) * (b[0] - px);
      if (area < 0) {
        w0 = -w0;
        w1 = -w1;
        w2 = -w2;
      }
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const double s = std::abs(area);
      const double z = (w0 * a[2] + w1 * b[2] + w2 * c[2]) / s;
      write(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x), z);
    }
  }
}

// The screen bounds of everything, to fit the picture.
void fit(const Scene& scene, const View& view, Camera& cam) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  const auto add = [&](const V3& p) {
    const double s[2] = {dot(p, cam.right), dot(p, cam.up)};
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], s[k]);
      hi[k] = std::max(hi[k], s[k]);
    }
  };
  for (const SceneMesh& m : scene.meshes)
    if (m.mesh)
      for (const auto& v : m.mesh->vertices) add(m.place.apply(v));
  for (const SceneArrow& a : scene.arrows) {
    add(a.from);
    add(a.to);
  }
  if (lo[0] > hi[0]) return;
  const double bw = std::max(hi[0] - lo[0], 1e-9), bh = std::max(hi[1] - lo[1], 1e-9);
  const double free = std::max(0.0, 1 - 2 * view.margin);
  cam.scale = std::min(cam.width * free / bw, cam.height * free / bh);
  cam.cx = (lo[0] + hi[0]) / 2;
  cam.cy = (lo[1] + hi[1]) / 2;
}

void draw_mesh(const SceneMesh& m, int id, const Camera& cam, Buffers& buf) {
  const bool ghost = m.opacity < 1.0;
  for (const auto& t : m.mesh->triangles) {
    const V3 a = m.place.apply(m.mesh->vertices[t[0]]), b = m.place.apply(m.mesh->vertices[t[1]]),
             c = m.place.apply(m.mesh->vertices[t[2]]);
    const V3 n = normalized(cross(sub(b, a), sub(c, a)));
    if (dot(n, cam.forward) >= 0) continue;  // facing away: hidden behind the front of a closed mesh
    const Colour col = shade(m.colour, n, cam);
    const Rgb8 rgb = bytes(col);
    const std::int16_t key = facet_key(n);
    raster_triangle(cam.project(a), cam.project(b), cam.project(c), buf.w, buf.h, [&](std::size_t i, double z) {
      if (z >= buf.depth[i]) return;
      if (ghost) {
        for (std::size_t k = 0; k < 3; ++k)
          buf.colour[i][k] = static_cast<std::uint8_t>(std::lround(buf.colour[i][k] * (1 - m.opacity) + rgb[k] * m.opacity));
        return;
      }
      buf.depth[i] = static_cast<float>(z);
      buf.id[i] = id;
      buf.facet[i] = key;
      buf.colour[i] = rgb;
    });
  }
}

// Dark lines where the mesh or the face orientation changes between neighbouring samples, or
// the depth jumps (a part in front of itself); `width` samples wide, wider for highlights.
void draw_outlines(const Scene& scene, int width, Buffers& buf) {
  std::vector<std::uint8_t>& edge = buf.edge;
  for (int y = 0; y < buf.h; ++y)
    for (int x = 0; x < buf.w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * buf.w + x;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (x + dx >= buf.w || y + dy >= buf.h) continue;
        const std::size_t j = static_cast<std::size_t>(y + dy) * buf.w + (x + dx);
        if (buf.id[i] == buf.id[j] && (buf.id[i] < 0 || buf.facet[i] == buf.facet[j])) continue;
        const auto high = [&](int id) {
          return id >= 0 && scene.meshes[static_cast<std::size_t>(id)].highlight ? 2 : 1;
        };
        const std::uint8_t level = static_cast<std::uint8_t>(std::max(high(buf.id[i]), high(buf.id[j])));
        edge[i] = std::max(edge[i], level);
        edge[j] = std::max(edge[j], level);
      }
    }
  // Thicken: a sample within `width` / 2 samples of an edge sample (`width` for highlighted
  // edges) is dark. The facet buffer, no longer needed, holds the darkness.
  std::vector<std::int16_t>& dark = buf.facet;
  std::fill(dark.begin(), dark.end(), std::int16_t{0});
  for (int y = 0; y < buf.h; ++y)
    for (int x = 0; x < buf.w; ++x) {
      const std::uint8_t e = edge[static_cast<std::size_t>(y) * buf.w + x];
      if (!e) continue;
      const int r = e == 2 ? width : width / 2;
      for (int yy = std::max(0, y - r); yy <= std::min(buf.h - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(buf.w - 1, x + r); ++xx) {
          std::int16_t& d = dark[static_cast<std::size_t>(yy) * buf.w + xx];
          d = std::max<std::int16_t>(d, e);
        }
    }
  for (std::size_t i = 0; i < dark.size(); ++i) {
    if (!dark[i]) continue;
    const int keep = dark[i] == 2 ? 13 : 64;  // of 256
    for (std::size_t k = 0; k < 3; ++k) buf.colour[i][k] = static_cast<std::uint8_t>((buf.colour[i][k] * keep + 20 * (256 - keep)) >> 8);
  }
}

void fill_triangle_2d(const V3& a, const V3& b, const V3& c, const Colour& col, Buffers& buf) {
  const Rgb8 rgb = bytes(col);
  raster_triangle(a, b, c, buf.w, buf.h, [&](std::size_t i, double) { buf.colour[i] = rgb; });
}

void draw_arrow(const SceneArrow& arrow, const Camera& cam, double thickness, Buffers& buf) {
  const V3 p = cam.project(arrow.from), q = cam.project(arrow.to);
  const double dx = q[0] - p[0], dy = q[1] - p[1], len = std::hypot(dx, dy);
  if (len < 1e-6) return;
  const double ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
  const double head = std::min(len * 0.45, thickness * 4.5), half = thickness / 2;
  const V3 base{q[0] - ux * head, q[1] - uy * head, 0};
  // A white rim first, so the arrow reads over any colour.
  for (const auto& [grow, col] : {std::pair{thickness * 0.6, Colour{1, 1, 1}}, std::pair{0.0, arrow.colour}}) {
    const double h = half + grow, hw = head * 0.55 + grow;
    const V3 a{p[0] + nx * h - ux * grow, p[1] + ny * h - uy * grow, 0}, b{p[0] - nx * h - ux * grow, p[1] - ny * h - uy * grow, 0};
    const V3 c{base[0] + nx * h, base[1] + ny * h, 0}, d{base[0] - nx * h, base[1] - ny * h, 0};
    fill_triangle_2d(a, b, c, col, buf);
    fill_triangle_2d(b, d, c, col, buf);
    const V3 tip{q[0] + ux * grow * 1.5, q[1] + uy * grow * 1.5, 0};
    fill_triangle_2d({base[0] + nx * hw, base[1] + ny * hw, 0}, {base[0] - nx * hw, base[1] - ny * hw, 0}, tip, col, buf);
  }
}

}  // namespace

Affine Affine::identity() {
  Affine a;
  for (int i = 0; i < 3; ++i) a.linear[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = 1;
  return a;
}

std::array<double, 3> Affine::apply(const std::array<double, 3>& p) const {
  std::array<double, 3> out{};
  for (std::size_t r = 0; r < 3; ++r) out[r] = linear[r][0] * p[0] + linear[r][1] * p[1] + linear[r][2] * p[2] + offset[r];
  return out;
}

std::array<std::uint8_t, 3> Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Image render(const Scene& scene, const View& view) {
  if (view.width < 1 || view.width > 8192 || view.height < 1 || view.height > 8192)
    throw std::invalid_argument("render: the picture must be 1 to 8192 pixels wide and high");
  if (view.supersample < 1 || view.supersample > 8) throw std::invalid_argument("render: supersample must be 1 to 8");
  const int ss = view.supersample;
  Camera cam = make_camera(view);
  cam.width = view.width * ss;
  cam.height = view.height * ss;
  fit(scene, view, cam);
  thread_local Buffers buf;
  buf.reset(cam.width, cam.height, view.background);
  for (std::size_t i = 0; i < scene.meshes.size(); ++i)
    if (scene.meshes[i].mesh && scene.meshes[i].opacity >= 1.0) draw_mesh(scene.meshes[i], static_cast<int>(i), cam, buf);
  if (view.outlines) draw_outlines(scene, std::max(1, ss * 2 / 3 + 1), buf);
  for (std::size_t i = 0; i < scene.meshes.size(); ++i)
    if (scene.meshes[i].mesh && scene.meshes[i].opacity < 1.0) draw_mesh(scene.meshes[i], static_cast<int>(i), cam, buf);
  const double thickness = std::max(2.0, 0.007 * std::min(cam.width, cam.height));
  for (const SceneArrow& a : scene.arrows) draw_arrow(a, cam, thickness, buf);

  Image out;
  out.width = view.width;
  out.height = view.height;
  out.rgb.resize(static_cast<std::size_t>(view.width) * view.height * 3);
  const int samples = ss * ss;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x)
      for (std::size_t k = 0; k < 3; ++k) {
        int sum = 0;
        for (int sy = 0; sy < ss; ++sy)
          for (int sx = 0; sx < ss; ++sx)
            sum += buf.colour[static_cast<std::size_t>(y * ss + sy) * static_cast<std::size_t>(buf.w) + static_cast<std::size_t>(x * ss + sx)][k];
        out.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) + static_cast<std::size_t>(x)) * 3 + k] =
            static_cast<std::uint8_t>((sum + samples / 2) / samples);
      }
  return out;
}

}  // namespace rif::render
