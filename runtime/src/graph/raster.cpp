// Lines, spans, bars, polygons and flood fill of the Graph unit's rasteriser (raster.hpp;
// the curves are in curves.cpp). The rules are the BGI's as docs/graph.md gives them.
#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace graph::detail {

void Raster::plot(int x, int y, std::uint8_t color, Op op) {
  if (!clip_.contains(x, y))
    return;
  const std::uint8_t old = page_.get(x, y);
  std::uint8_t v = color;
  switch (op) {
  case Op::Copy:
    break;
  case Op::Xor:
    v = old ^ color;
    break;
  case Op::Or:
    v = old | color;
    break;
  case Op::And:
    v = old & color;
    break;
  case Op::Not:
    v = static_cast<std::uint8_t>(~color);
    break;
  }
  page_.set(x, y, v & mask_);
}

void Raster::line(Point a, Point b, const Pen &pen) {
  const int dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
  const int sx = b.x < a.x ? -1 : 1, sy = b.y < a.y ? -1 : 1;
  const bool flat = dx >= dy; // x is the major axis
  const int major = flat ? dx : dy, minor = flat ? dy : dx;
  int x = a.x, y = a.y;
  long long d = 2ll * minor - major;
  for (int i = 0; i <= major; ++i) {
    if (pen.pattern & (0x8000u >> (i & 15))) {
      plot(x, y, pen.color, pen.op);
      if (pen.thick) {
        if (flat) {
          plot(x, y - 1, pen.color, pen.op);
          plot(x, y + 1, pen.color, pen.op);
        } else {
          plot(x - 1, y, pen.color, pen.op);
          plot(x + 1, y, pen.color, pen.op);
        }
      }
    }
    if (d >= 0) {
      (flat ? y : x) += flat ? sy : sx;
      d -= 2ll * major;
    }
    d += 2ll * minor;
    (flat ? x : y) += flat ? sx : sy;
  }
}

void Raster::span(int x1, int x2, int y, const Brush &brush) {
  if (y < clip_.y1 || y > clip_.y2)
    return;
  if (x1 > x2)
    std::swap(x1, x2);
  x1 = std::max(x1, clip_.x1);
  x2 = std::min(x2, clip_.x2);
  std::uint8_t *row = page_.row(y);
  for (int x = x1; x <= x2; ++x)
    row[x] = brush.at(x, y) & mask_;
}

void Raster::bar(Rect r, const Brush &brush) {
  if (r.x1 > r.x2)
    std::swap(r.x1, r.x2);
  if (r.y1 > r.y2)
    std::swap(r.y1, r.y2);
  const int y1 = std::max(r.y1, clip_.y1), y2 = std::min(r.y2, clip_.y2);
  for (int y = y1; y <= y2; ++y)
    span(r.x1, r.x2, y, brush);
}

void Raster::polygon(const std::vector<Point> &pts, const Brush &brush) {
  const std::size_t n = pts.size();
  if (n < 2)
    return;
  int ymin = pts[0].y, ymax = pts[0].y;
  for (const Point &p : pts) {
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  ymin = std::max(ymin, clip_.y1);
  ymax = std::min(ymax, clip_.y2);
  std::vector<double> xs;
  for (int y = ymin; y <= ymax; ++y) {
    xs.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Point &p = pts[i], &q = pts[(i + 1) % n];
      if (p.y == q.y)
        continue; // a flat edge crosses no row; its pixels are the outline's
      const Point &lo = p.y < q.y ? p : q, &hi = p.y < q.y ? q : p;
      if (y < lo.y || y >= hi.y)
        continue; // half-open: a vertex shared by two edges counts once
      xs.push_back(lo.x + static_cast<double>(y - lo.y) * (hi.x - lo.x) / (hi.y - lo.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const int x1 = static_cast<int>(std::ceil(xs[i] - 1e-9));
      const int x2 = static_cast<int>(std::floor(xs[i + 1] + 1e-9));
      if (x1 <= x2)
        span(x1, x2, y, brush);
    }
  }
}

void Raster::flood(Point seed, std::uint8_t border, const Brush &brush) {
  border &= mask_;
  if (!clip_.contains(seed.x, seed.y) || page_.get(seed.x, seed.y) == border)
    return;
  // First find the region (so the pattern's own pixels cannot stop or leak the fill), then
  // paint it. Spans of the region go on a stack; each looks at the rows above and below.
  const int w = clip_.x2 - clip_.x1 + 1, h = clip_.y2 - clip_.y1 + 1;
  std::vector<std::uint8_t> in(static_cast<std::size_t>(w) * h, 0);
  auto mark = [&](int x, int y) -> std::uint8_t & {
    return in[static_cast<std::size_t>(y - clip_.y1) * w + (x - clip_.x1)];
  };
  auto open = [&](int x, int y) { return page_.get(x, y) != border && !mark(x, y); };
  std::vector<Point> stack{seed};
  while (!stack.empty()) {
    Point p = stack.back();
    stack.pop_back();
    if (!open(p.x, p.y))
      continue;
    int x1 = p.x, x2 = p.x;
    while (x1 > clip_.x1 && open(x1 - 1, p.y))
      --x1;
    while (x2 < clip_.x2 && open(x2 + 1, p.y))
      ++x2;
    for (int x = x1; x <= x2; ++x)
      mark(x, p.y) = 1;
    for (int ny : {p.y - 1, p.y + 1}) {
      if (ny < clip_.y1 || ny > clip_.y2)
        continue;
      bool run = false;
      for (int x = x1; x <= x2; ++x) {
        const bool o = open(x, ny);
        if (o && !run)
          stack.push_back({x, ny});
        run = o;
      }
    }
  }
  for (int y = clip_.y1; y <= clip_.y2; ++y)
    for (int x = clip_.x1; x <= clip_.x2; ++x)
      if (mark(x, y))
        page_.set(x, y, brush.at(x, y) & mask_);
}

} // namespace graph::detail
