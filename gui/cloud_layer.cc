// CloudLayer: the cloud is drawn by projecting its points in software into
// the frame VTK has just rendered, depth-tested against VTK's z-buffer.
// Measured on this machine (Mesa llvmpipe under Xvfb, 2 cores; see
// docs/benchmarks.md), VTK's own point rendering (vtkPolyDataMapper, verts)
// costs about 0.45 us a point — 300 000 points take 150 ms a frame, a
// million 440 ms — while a projection on the CPU is about 20 ns a point.
// Each point is a square as wide as its voxel on screen (1 to 4 pixels),
// nearest first by the depth test: a point-splatting renderer, as point-
// cloud viewers draw dense clouds.
// The projection is kept, as a nearest-point-per-pixel image, until the
// camera, the view's size or the cloud changes; a frame that only moves the
// robot (most frames while mapping) composites that image, a pass over the
// pixels instead of the points.

#include "gui/cloud_layer.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

namespace classmate::gui {

namespace {
// A point covers the pixels its voxel covers on screen: from 1 x 1 (the
// room seen whole: more points than pixels) to kMaxSplat x kMaxSplat (seen
// close up), so the surfaces stay closed without smearing the far ones.
constexpr int kMaxSplat = 4;
constexpr float kVoxel = 0.02f;  // m, engine/cloud's default voxel
}  // namespace

namespace {

// The nearest point's depth and colour per pixel, and the pixels they cover.
struct Splats {
  std::vector<float> depth;
  std::vector<std::uint32_t> colour;
  int min_x, min_y, max_x = -1, max_y = -1;
  void Reset(int w, int h) {
    depth.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 2.0f);
    colour.resize(depth.size());
    min_x = w, min_y = h, max_x = -1, max_y = -1;
  }
};

// The cloud as the projection reads it: one array per coordinate (the
// transform of a block of points then compiles to vector instructions), the
// colour packed as the frame's RGBA.
struct Columns {
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> rgba;
};

void ProjectRange(const Columns& c, std::size_t begin, std::size_t end,
                  const std::array<float, 16>& f, int w, int h, Splats* out) {
  const float half_w = 0.5f * static_cast<float>(w), half_h = 0.5f * static_cast<float>(h);
  // A voxel's width in pixels at clip w = 1 (perspective: it shrinks as 1/w).
  const float voxel_px = kVoxel * std::abs(f[0]) * half_w;
  constexpr std::size_t kBlock = 256;
  float px_f[kBlock], py_f[kBlock], depth[kBlock], size[kBlock];
  for (std::size_t base = begin; base < end; base += kBlock) {
    const std::size_t n = std::min(kBlock, end - base);
    const float* xs = c.x.data() + base;
    const float* ys = c.y.data() + base;
    const float* zs = c.z.data() + base;
    // 1. Transform (no branch: a point out of view gets depth 3, past the far plane's 1).
    for (std::size_t i = 0; i < n; ++i) {
      const float x = xs[i], y = ys[i], zz = zs[i];
      const float cw = f[12] * x + f[13] * y + f[14] * zz + f[15];
      const float inv = 1.0f / (cw > 1e-6f ? cw : 1e-6f);
      const float nx = (f[0] * x + f[1] * y + f[2] * zz + f[3]) * inv;
      const float ny = (f[4] * x + f[5] * y + f[6] * zz + f[7]) * inv;
      const float nz = (f[8] * x + f[9] * y + f[10] * zz + f[11]) * inv;
      const bool in = cw > 1e-6f && nx >= -1.0f && nx < 1.0f && ny >= -1.0f && ny < 1.0f &&
                      nz >= -1.0f && nz <= 1.0f;
      px_f[i] = (nx + 1.0f) * half_w;
      py_f[i] = (ny + 1.0f) * half_h;
      depth[i] = in ? 0.5f * (nz + 1.0f) : 3.0f;
      size[i] = voxel_px * inv + 0.5f;
    }
    // 2. Splat, nearest first by the depth test.
    for (std::size_t i = 0; i < n; ++i) {
      const float d = depth[i];
      if (d > 1.0f) continue;
      const int px = static_cast<int>(px_f[i]), py = static_cast<int>(py_f[i]);
      const int splat = std::clamp(static_cast<int>(size[i]), 1, kMaxSplat);
      const std::uint32_t pixel = c.rgba[base + i];
      for (int dy = 0; dy < splat && py + dy < h; ++dy) {
        const std::size_t row = static_cast<std::size_t>(py + dy) * static_cast<std::size_t>(w);
        float* z_row = out->depth.data() + row;
        std::uint32_t* c_row = out->colour.data() + row;
        for (int dx = 0; dx < splat && px + dx < w; ++dx) {
          if (d >= z_row[px + dx]) continue;
          z_row[px + dx] = d;
          c_row[px + dx] = pixel;
        }
      }
      out->min_x = std::min(out->min_x, px), out->min_y = std::min(out->min_y, py);
      out->max_x = std::max(out->max_x, std::min(w - 1, px + splat - 1));
      out->max_y = std::max(out->max_y, std::min(h - 1, py + splat - 1));
    }
  }
}

}  // namespace

struct CloudLayer::Impl {
  vtkRenderer* renderer = nullptr;
  vtkNew<vtkCallbackCommand> on_end;
  unsigned long tag = 0;
  Columns columns;  // the points shown, as the projection reads them
  bool visible = true;
  std::uint64_t version = 0;
  // The projection kept: for each pixel of the renderer's viewport the
  // nearest point's depth (window z in [0, 1]; 2 = none) and colour.
  std::uint64_t projected_version = std::numeric_limits<std::uint64_t>::max();
  std::array<double, 16> projected_matrix{};
  int width = 0, height = 0;
  std::vector<float> depth;
  std::vector<std::uint32_t> colour;                 // R, G, B, 255 in memory order
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;  // the pixels a point fell on
  vtkNew<vtkFloatArray> z;
  vtkNew<vtkUnsignedCharArray> rgba;

  void Project(const std::array<double, 16>& m, int w, int h);
  void Composite();
};

// On the GUI thread: it waits for the frame anyway. (Two threads, each
// projecting half into its own buffers, measured no faster here: llvmpipe's
// and Xvfb's threads share the same two cores.)
void CloudLayer::Impl::Project(const std::array<double, 16>& m, int w, int h) {
  width = w, height = h;
  Splats splats;
  splats.depth = std::move(depth);
  splats.colour = std::move(colour);
  splats.Reset(w, h);
  if (!columns.x.empty()) {
    std::array<float, 16> f;
    for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
    ProjectRange(columns, 0, columns.x.size(), f, w, h, &splats);
  }
  depth = std::move(splats.depth);
  colour = std::move(splats.colour);
  min_x = splats.min_x, min_y = splats.min_y, max_x = splats.max_x, max_y = splats.max_y;
}

// Into the frame just rendered: where a point is nearer than what VTK drew.
void CloudLayer::Impl::Composite() {
  vtkRenderWindow* window = renderer->GetRenderWindow();
  int* origin = renderer->GetOrigin();
  int* size = renderer->GetSize();
  const int w = size[0], h = size[1];
  if (w <= 0 || h <= 0) return;
  vtkMatrix4x4* camera = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer->GetTiledAspectRatio(), -1, 1);
  std::array<double, 16> m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[static_cast<std::size_t>(4 * i + j)] = camera->GetElement(i, j);
  if (version != projected_version || m != projected_matrix || w != width || h != height) {
    Project(m, w, h);
    projected_version = version;
    projected_matrix = m;
  }
  if (max_x < min_x || max_y < min_y) return;  // no point in view
  // Only the pixels the points fell on are read and written back.
  const int x0 = origin[0] + min_x, y0 = origin[1] + min_y, x1 = origin[0] + max_x,
            y1 = origin[1] + max_y;
  const int bw = max_x - min_x + 1;
  window->GetZbufferData(x0, y0, x1, y1, z);
  window->GetRGBACharPixelData(x0, y0, x1, y1, /*front=*/0, rgba);
  const float* scene = z->GetPointer(0);
  unsigned char* out = rgba->GetPointer(0);
  for (int y = min_y; y <= max_y; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    const std::size_t box_row = static_cast<std::size_t>(y - min_y) * static_cast<std::size_t>(bw);
    for (int x = min_x; x <= max_x; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const std::size_t b = box_row + static_cast<std::size_t>(x - min_x);
      if (depth[i] >= scene[b]) continue;
      std::memcpy(out + 4 * b, &colour[i], 4);
    }
  }
  window->SetRGBACharPixelData(x0, y0, x1, y1, rgba, /*front=*/0);
}

CloudLayer::CloudLayer(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.renderer = renderer;
  d.on_end->SetClientData(impl_.get());
  d.on_end->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* impl = static_cast<Impl*>(client);
    if (impl->visible && !impl->columns.x.empty()) impl->Composite();
  });
  d.tag = renderer->AddObserver(vtkCommand::EndEvent, d.on_end);
}

CloudLayer::~CloudLayer() { impl_->renderer->RemoveObserver(impl_->tag); }

std::size_t CloudLayer::size() const { return impl_->columns.x.size(); }

void CloudLayer::SetVisible(bool visible) { impl_->visible = visible; }

void CloudLayer::Show(const std::shared_ptr<const std::vector<ColouredPoint>>& points) {
  Impl& d = *impl_;
  const std::size_t n = points ? points->size() : 0;
  Columns& c = d.columns;
  c.x.resize(n), c.y.resize(n), c.z.resize(n), c.rgba.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ColouredPoint& p = (*points)[i];
    c.x[i] = p.xyz.x(), c.y[i] = p.xyz.y(), c.z[i] = p.xyz.z();
    const std::uint8_t bytes[4] = {p.r, p.g, p.b, 255};
    std::memcpy(&c.rgba[i], bytes, 4);
  }
  ++d.version;
}

}  // namespace classmate::gui
