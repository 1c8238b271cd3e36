// How large and how fast `cndt view`'s page is for large maps: a synthetic
// street of N occupied cells (road and pavement planes, building walls,
// parked cars as clusters, trees), every cell with a payload like a real
// map's (Gaussian, labels, cluster, counts), written as a page. Prints the
// cells per level of detail, page bytes per cell and the time to write it;
// bench/viewer_frames.py then loads the page in headless Chromium.
//
//   bench_view_page --cells 2000000 -o big.html [--free] [--compression 6]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/view/ViewPage.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Street {
  cndt::ClusteredNdtOcTree tree{0.2};
  std::mt19937 rng{7};
  size_t cells = 0;
  uint32_t next_cluster = 1;

  // The occupied cell of grid index (i, j, k), with a plane-like Gaussian.
  void cell(int i, int j, int k, uint16_t label, uint16_t instance, uint32_t cluster) {
    const double r = tree.getResolution();
    const octomap::point3d p((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r);
    tree.updateNode(p, true);
    cndt::ClusteredNdtOcTreeNode* node = tree.updateNode(p, true);
    if (node->hasPayload()) return;  // a cell two shapes share
    cndt::NdtCell& c = node->ensurePayload();
    std::uniform_real_distribution<float> u(-0.08f, 0.08f);
    c.moments.count = 4.0f + static_cast<float>(rng() % 60);
    c.moments.mean = {p.x() + u(rng), p.y() + u(rng), p.z() + u(rng)};
    const float s = 0.003f + 0.002f * std::abs(u(rng));
    c.moments.scatter = {s * c.moments.count, 1e-4f * u(rng), 1e-4f * u(rng), s * c.moments.count, 1e-4f * u(rng),
                         1e-5f * c.moments.count};
    c.gaussian_valid = c.moments.count >= 3.0f;
    c.labels.add(cndt::makeLabel(label, instance), c.moments.count);
    if (rng() % 7 == 0) c.labels.add(cndt::makeLabel(0, 0), 1.0f);
    c.cluster = cluster;
    c.membership = cluster ? 0.7f + 0.3f * std::abs(u(rng)) / 0.08f : 0.0f;
    c.hits = 1.0f + static_cast<float>(rng() % 4);
    c.passes = static_cast<float>(rng() % 2);
    ++cells;
  }

  // A block of street 40 m long starting at cell x0 (0.2 m cells): road,
  // pavements, two building walls, twelve parked cars, four trees.
  void block(int x0) {
    constexpr int L = 200, half_width = 60, wall = 45;
    for (int i = x0; i < x0 + L; ++i)
      for (int j = -half_width; j < half_width; ++j) cell(i, j, -1, std::abs(j) < 25 ? 40 : 48, 0, 0);
    for (int i = x0; i < x0 + L; ++i)
      for (int k = 0; k < wall; ++k) {
        cell(i, -half_width - 1, k, 50, 0, 0);
        cell(i, half_width, k, 50, 0, 0);
      }
    for (int car = 0; car < 12; ++car) {  // a shell 22 x 9 x 6 cells
      const int cx = x0 + 4 + 16 * (car / 2), cy = car % 2 ? 30 : -39;
      const uint32_t cluster = next_cluster++;
      const auto instance = static_cast<uint16_t>(cluster);
      for (int i = 0; i < 22; ++i)
        for (int j = 0; j < 9; ++j)
          for (int k = 2; k < 8; ++k)
            if (i == 0 || i == 21 || j == 0 || j == 8 || k == 7) cell(cx + i, cy + j, k, 10, instance, cluster);
    }
    for (int t = 0; t < 4; ++t) {  // trees: a trunk and a hollow crown
      const int tx = x0 + 25 + 50 * t, ty = 52;
      for (int k = 0; k < 15; ++k) cell(tx, ty, k, 71, 0, 0);
      for (int i = -8; i <= 8; ++i)
        for (int j = -8; j <= 8; ++j)
          for (int k = -8; k <= 8; ++k) {
            const int d = i * i + j * j + k * k;
            if (d <= 64 && d > 40) cell(tx + i, ty + j, 22 + k, 70, 0, 0);
          }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  size_t target = 2000000;
  std::string output = "bench-view.html";
  cndt::view::ViewPageOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cells" && i + 1 < argc) target = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "-o" && i + 1 < argc) output = argv[++i];
    else if (a == "--free") options.include_free = true;
    else if (a == "--compression" && i + 1 < argc) options.compression_level = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_view_page [--cells N] [-o PAGE.html] [--free] [--compression 0-9]\n");
      return 2;
    }
  }
  Street street;
  const auto t0 = Clock::now();
  for (int b = 0; street.cells < target; ++b) street.block(200 * b - 10000);
  const double build_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto t1 = Clock::now();
  const cndt::view::ViewPageSummary s = cndt::view::writeViewPage(output, {{&street.tree, "synthetic street"}}, options);
  const double write_s = std::chrono::duration<double>(Clock::now() - t1).count();
  const auto& m = s.maps[0];
  std::printf("map:       %zu occupied cells, built in %.1f s\n", m.occupied_cells, build_s);
  std::printf("levels:   ");
  for (const auto& [depth, boxes] : m.lod_levels) std::printf(" depth %u: %zu boxes;", depth, boxes);
  std::printf("\npage:      %s, %.1f MiB, %.1f bytes per cell (cell data %.1f MiB packed, %.1f MiB deflated)\n",
              output.c_str(), s.page_bytes / 1048576.0, static_cast<double>(s.page_bytes) / m.occupied_cells,
              s.cell_bytes / 1048576.0, s.deflated_bytes / 1048576.0);
  std::printf("written in %.2f s (tables, levels of detail, deflate at level %d, base64)\n", write_s,
              options.compression_level);
  return 0;
}
