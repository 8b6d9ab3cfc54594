// Circles, ellipses, arcs and pie slices of the Graph unit's rasteriser (raster.hpp): the
// midpoint algorithm gives one quadrant of pixels, mirrored into the other three; an arc
// keeps the pixels whose parametric angle lies between its angles (docs/graph.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "raster.hpp"

namespace graph::detail {

namespace {

constexpr double kEps = 1e-7;

// One octant of the midpoint circle, from (0, r) to the diagonal.
std::vector<Point> CircleOctant(int r) {
  std::vector<Point> o;
  int x = 0, y = r;
  long long d = 1 - static_cast<long long>(r);
  while (x <= y) {
    o.push_back({x, y});
    if (d < 0) {
      d += 2ll * x + 3;
    } else {
      d += 2ll * (x - y) + 5;
      --y;
    }
    ++x;
  }
  return o;
}

} // namespace

ArcRange ArcRange::Normalize(unsigned st, unsigned en) {
  if (en >= st && en - st >= 360)
    return {0, 360};
  double s = st % 360, e = en % 360;
  if (e < s)
    e += 360;
  if (e == s && en != st)
    return {0, 360};
  return {s, e};
}

bool ArcRange::contains(double a) const {
  if (full())
    return true;
  return (a >= start - kEps && a <= end + kEps) ||
         (a + 360 >= start - kEps && a + 360 <= end + kEps);
}

std::vector<Point> EllipseQuadrant(int rx, int ry) {
  std::vector<Point> q;
  if (rx <= 0 && ry <= 0)
    return {{0, 0}};
  if (ry <= 0) { // a flat ellipse is a line along its other axis
    for (int x = rx; x >= 0; --x)
      q.push_back({x, 0});
    return q;
  }
  if (rx <= 0) {
    for (int y = 0; y <= ry; ++y)
      q.push_back({0, y});
    return q;
  }
  if (rx == ry) {
    const std::vector<Point> o = CircleOctant(rx);
    for (const Point &p : o) // angles 0..45: the octant mirrored about the diagonal
      q.push_back({p.y, p.x});
    std::vector<Point> upper(o.rbegin(), o.rend()); // angles 45..90
    if (!upper.empty() && upper.front() == q.back())
      upper.erase(upper.begin());
    q.insert(q.end(), upper.begin(), upper.end());
    return q;
  }
  // The midpoint ellipse, decisions scaled by 4 to stay in integers; from (0, ry) to (rx, 0).
  const long long a2 = static_cast<long long>(rx) * rx, b2 = static_cast<long long>(ry) * ry;
  long long x = 0, y = ry;
  long long p = 4 * b2 - 4 * a2 * ry + a2;
  while (b2 * x < a2 * y) { // the slope is flatter than -1: x steps
    q.push_back({static_cast<int>(x), static_cast<int>(y)});
    ++x;
    if (p < 0) {
      p += 4 * (2 * b2 * x + b2);
    } else {
      --y;
      p += 4 * (2 * b2 * x - 2 * a2 * y + b2);
    }
  }
  p = b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
  while (y >= 0) { // steeper: y steps
    q.push_back({static_cast<int>(x), static_cast<int>(y)});
    --y;
    if (p > 0) {
      p += 4 * (a2 - 2 * a2 * y);
    } else {
      ++x;
      p += 4 * (2 * b2 * x - 2 * a2 * y + a2);
    }
  }
  // a very flat ellipse leaves region 2 before reaching its end: the axis row goes on to rx
  for (int xe = q.back().x + 1; xe <= rx; ++xe)
    q.push_back({xe, 0});
  std::reverse(q.begin(), q.end());
  return q;
}

double OffsetAngle(Point d, int rx, int ry) {
  if (d.x == 0 && d.y == 0)
    return 0;
  const double a = std::atan2(static_cast<double>(d.y) * std::max(rx, 1),
                              static_cast<double>(d.x) * std::max(ry, 1));
  return a * 180 / std::numbers::pi;
}

void Raster::ellipse(Point c, int rx, int ry, ArcRange range, std::uint8_t color, bool thick) {
  auto one = [&](int ex, int ey) {
    for (const Point &d : EllipseQuadrant(ex, ey)) {
      const double t = OffsetAngle(d, ex, ey);
      // the quadrants: (+,+) at t, (-,+) at 180 - t, (-,-) at 180 + t, (+,-) at 360 - t
      const std::pair<Point, double> mirrors[4] = {{{c.x + d.x, c.y - d.y}, t},
                                                   {{c.x - d.x, c.y - d.y}, 180 - t},
                                                   {{c.x - d.x, c.y + d.y}, 180 + t},
                                                   {{c.x + d.x, c.y + d.y}, 360 - t}};
      for (const auto &[p, angle] : mirrors)
        if (range.contains(angle))
          plot(p.x, p.y, color);
    }
  };
  one(rx, ry);
  if (thick) {
    one(rx + 1, ry + 1);
    if (rx > 0 && ry > 0)
      one(rx - 1, ry - 1);
  }
}

void Raster::filledEllipse(Point c, int rx, int ry, const Brush &brush) {
  std::vector<int> half(static_cast<std::size_t>(std::max(ry, 0)) + 1, -1);
  for (const Point &d : EllipseQuadrant(rx, ry))
    half[static_cast<std::size_t>(d.y)] = std::max(half[static_cast<std::size_t>(d.y)], d.x);
  for (int dy = 0; dy <= std::max(ry, 0); ++dy) {
    const int w = half[static_cast<std::size_t>(dy)];
    if (w < 0)
      continue;
    span(c.x - w, c.x + w, c.y - dy, brush);
    if (dy != 0)
      span(c.x - w, c.x + w, c.y + dy, brush);
  }
}

void Raster::filledSector(Point c, int rx, int ry, ArcRange range, const Brush &brush) {
  if (range.full()) {
    filledEllipse(c, rx, ry, brush);
    return;
  }
  // The polygon of the centre and the arc's own pixels in the order of their angles.
  std::vector<std::pair<double, Point>> arc;
  for (const Point &d : EllipseQuadrant(rx, ry)) {
    const double t = OffsetAngle(d, rx, ry);
    const std::pair<Point, double> mirrors[4] = {{{c.x + d.x, c.y - d.y}, t},
                                                 {{c.x - d.x, c.y - d.y}, 180 - t},
                                                 {{c.x - d.x, c.y + d.y}, 180 + t},
                                                 {{c.x + d.x, c.y + d.y}, 360 - t}};
    for (const auto &[p, angle] : mirrors) {
      if (!range.contains(angle))
        continue;
      double a = angle;
      if (a < range.start - kEps)
        a += 360; // past 360: the arc goes through 0
      arc.push_back({a, p});
    }
  }
  std::stable_sort(arc.begin(), arc.end(),
                   [](const auto &l, const auto &r) { return l.first < r.first; });
  std::vector<Point> poly{c};
  for (const auto &[a, p] : arc)
    poly.push_back(p);
  polygon(poly, brush);
}

} // namespace graph::detail
