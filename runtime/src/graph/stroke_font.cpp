// The stroked fonts of the Graph unit: one single-stroke design of printable ASCII, drawn for
// this project on a grid with the baseline at 0, capitals 24 units high, small letters 16,
// descenders down to -8; and the four BGI fonts made from it (docs/graph.md, "Stroked
// fonts"). A glyph is polylines separated by ';' of points "x,y"; "(cx,cy,rx,ry,a0,a1)" in a
// polyline stands for the points of an elliptical arc from angle a0 to a1 (degrees,
// counter-clockwise; clockwise when a1 < a0). The advance is the glyph's right edge plus 3.
// Triplex adds serifs to the design (SerifStrokeFont).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <utility>

#include "fonts.hpp"

namespace graph::detail {

namespace {

struct Design {
  char code;
  const char *path;
};

// clang-format off
constexpr Design kDesign[] = {
  {' ', ""},
  {'!', "3,24 3,7; 2,0 4,0 4,2 2,2 2,0"},
  {'"', "3,24 3,17; 7,24 7,17"},
  {'#', "8,25 5,-1; 14,25 11,-1; 3,16 17,16; 2,8 16,8"},
  {'$', "(9,18,7,6,30,270) (9,6,7,6,90,-150); 9,27 9,-3"},
  {'%', "17,24 3,0; (6,20,3,4,0,360); (14,4,3,4,0,360)"},
  {'&', "19,0 6,16 (8,20,4,4,210,-30) 10,16 3,8 (7,5,5,5,150,330) 18,11"},
  {'\'', "3,24 3,18"},
  {'(', "(12,12,7,14,130,230)"},
  {')', "(-2,12,7,14,50,-50)"},
  {'*', "7,20 7,8; 2,17 12,11; 2,11 12,17"},
  {'+', "9,20 9,4; 2,12 16,12"},
  {',', "3,2 4,2 4,0 2,-4"},
  {'-', "2,12 14,12"},
  {'.', "2,0 4,0 4,2 2,2 2,0"},
  {'/', "12,24 2,0"},
  {'0', "(9,12,7,12,0,360)"},
  {'1', "5,20 9,24 9,0"},
  {'2', "(9,17,7,7,160,-30) 2,0 16,0"},
  {'3', "(9,18,6,6,150,-90) (9,6,7,6,90,-150)"},
  {'4', "12,0 12,24 2,7 17,7"},
  {'5', "15,24 4,24 3,13 (9,8,7,8,140,-150)"},
  {'6', "(9,12,7,12,70,180) (9,7,7,7,180,540)"},
  {'7', "2,24 16,24 6,0"},
  {'8', "(9,18,6,6,270,630); (9,6,7,6,90,450)"},
  {'9', "(9,17,7,7,0,360); 16,17 (9,12,7,12,0,-110)"},
  {':', "2,0 4,0 4,2 2,2 2,0; 2,14 4,14 4,16 2,16 2,14"},
  {';', "2,14 4,14 4,16 2,16 2,14; 3,2 4,2 4,0 2,-4"},
  {'<', "14,21 2,12 14,3"},
  {'=', "2,15 16,15; 2,9 16,9"},
  {'>', "2,21 14,12 2,3"},
  {'?', "(8,18,6,6,160,-60) 8,10 8,7; 7,0 9,0 9,2 7,2 7,0"},
  {'@', "16,16 16,8 (19,8,3,3,180,360) (12,12,10,12,0,320); (12,12,4,4,0,360)"},
  {'A', "1,0 9,24 17,0; 4,8 14,8"},
  {'B', "3,0 3,24 11,24 (11,18,5,6,90,-90) 3,12; 11,12 (11,6,6,6,90,-90) 3,0"},
  {'C', "(10,12,8,12,40,320)"},
  {'D', "3,0 3,24 8,24 (8,12,8,12,90,-90) 3,0"},
  {'E', "14,24 3,24 3,0 14,0; 3,12 11,12"},
  {'F', "14,24 3,24 3,0; 3,12 11,12"},
  {'G', "(10,12,8,12,40,360) 11,12"},
  {'H', "3,0 3,24; 15,0 15,24; 3,12 15,12"},
  {'I', "4,0 4,24"},
  {'J', "11,24 11,6 (6,6,5,6,0,-180)"},
  {'K', "3,0 3,24; 16,24 3,8; 8,13 16,0"},
  {'L', "3,24 3,0 14,0"},
  {'M', "3,0 3,24 11,0 19,24 19,0"},
  {'N', "3,0 3,24 15,0 15,24"},
  {'O', "(10,12,8,12,0,360)"},
  {'P', "3,0 3,24 11,24 (11,18,5,6,90,-90) 3,12"},
  {'Q', "(10,12,8,12,0,360); 12,6 18,-2"},
  {'R', "3,0 3,24 11,24 (11,18,5,6,90,-90) 3,12; 10,12 16,0"},
  {'S', "(9,18,7,6,30,270) (9,6,7,6,90,-150)"},
  {'T', "1,24 15,24; 8,24 8,0"},
  {'U', "3,24 3,7 (9,7,6,7,180,360) 15,24"},
  {'V', "1,24 9,0 17,24"},
  {'W', "1,24 6,0 12,20 18,0 23,24"},
  {'X', "2,24 16,0; 16,24 2,0"},
  {'Y', "1,24 9,12 17,24; 9,12 9,0"},
  {'Z', "2,24 16,24 2,0 16,0"},
  {'[', "7,27 3,27 3,-3 7,-3"},
  {'\\', "2,24 12,0"},
  {']', "2,27 6,27 6,-3 2,-3"},
  {'^', "3,16 8,24 13,16"},
  {'_', "0,-4 18,-4"},
  {'`', "2,24 4,19"},
  {'a', "(8,8,6,8,0,360); 14,16 14,0"},
  {'b', "3,24 3,0; (9,8,6,8,0,360)"},
  {'c', "(9,8,6,8,45,315)"},
  {'d', "13,24 13,0; (7,8,6,8,0,360)"},
  {'e', "2,8 14,8 (8,8,6,8,0,315)"},
  {'f', "(9,19,4,5,30,180) 5,0; 2,16 9,16"},
  {'g', "(7,8,6,8,0,360); 13,16 13,-2 (8,-2,5,5,0,-170)"},
  {'h', "3,24 3,0; 3,10 (8,10,5,6,180,0) 13,0"},
  {'i', "3,16 3,0; 2,21 4,21 4,23 2,23 2,21"},
  {'j', "5,16 5,-3 (2,-3,3,4,0,-140); 4,21 6,21 6,23 4,23 4,21"},
  {'k', "3,24 3,0; 13,16 3,5; 7,9 13,0"},
  {'l', "3,24 3,0"},
  {'m', "3,16 3,0; 3,10 (8,10,5,6,180,0) 13,0; 13,10 (18,10,5,6,180,0) 23,0"},
  {'n', "3,16 3,0; 3,10 (8,10,5,6,180,0) 13,0"},
  {'o', "(8,8,6,8,0,360)"},
  {'p', "3,16 3,-8; (9,8,6,8,0,360)"},
  {'q', "13,16 13,-8; (7,8,6,8,0,360)"},
  {'r', "3,16 3,0; 3,9 (9,9,6,7,180,70)"},
  {'s', "(7,12,5,4,20,270) (7,4,5,4,90,-160)"},
  {'t', "4,22 4,3 (7,3,3,3,180,300); 1,16 8,16"},
  {'u', "3,16 3,6 (8,6,5,6,180,360) 13,6; 13,16 13,0"},
  {'v', "1,16 7,0 13,16"},
  {'w', "1,16 5,0 10,13 15,0 19,16"},
  {'x', "2,16 12,0; 12,16 2,0"},
  {'y', "1,16 7,0; 13,16 7,0 4,-7 1,-8"},
  {'z', "2,16 12,16 2,0 12,0"},
  {'{', "8,27 5,26 4,23 4,15 2,12 4,9 4,1 5,-2 8,-3"},
  {'|', "3,27 3,-3"},
  {'}', "2,27 5,26 6,23 6,15 8,12 6,9 6,1 5,-2 2,-3"},
  {'~', "2,10 5,13 9,11 13,9 16,12"},
};
// clang-format on

// Reads the numbers of "a,b,..." starting at s[i]; i ends past them.
std::vector<double> Numbers(const std::string &s, std::size_t &i, char end) {
  std::vector<double> v;
  while (i < s.size() && s[i] != end && s[i] != ' ' && s[i] != ';') {
    char *stop = nullptr;
    v.push_back(std::strtod(s.c_str() + i, &stop));
    i = static_cast<std::size_t>(stop - s.c_str());
    if (i < s.size() && s[i] == ',')
      ++i;
  }
  return v;
}

StrokeFont::Glyph Parse(const std::string &path) {
  StrokeFont::Glyph g;
  std::vector<StrokeFont::PointF> line;
  double right = 0;
  auto add = [&](double x, double y) {
    line.push_back({x, y});
    right = std::max(right, x);
  };
  for (std::size_t i = 0; i <= path.size();) {
    if (i == path.size() || path[i] == ';') {
      if (line.size() > 1)
        g.strokes.push_back(line);
      line.clear();
      if (i == path.size())
        break;
      ++i;
    } else if (path[i] == ' ') {
      ++i;
    } else if (path[i] == '(') {
      ++i;
      const std::vector<double> a = Numbers(path, i, ')');
      ++i; // ')'
      const int n = std::max(1, static_cast<int>(std::ceil(std::abs(a[5] - a[4]) / 15)));
      for (int k = 0; k <= n; ++k) {
        const double t = (a[4] + (a[5] - a[4]) * k / n) * std::numbers::pi / 180;
        add(a[0] + a[2] * std::cos(t), a[1] + a[3] * std::sin(t));
      }
    } else {
      const std::vector<double> p = Numbers(path, i, ' ');
      add(p[0], p[1]);
    }
  }
  g.advance = path.empty() ? 10 : right + 3;
  return g;
}

} // namespace

const StrokeFont &SharedStrokeFont() {
  static const StrokeFont font = [] {
    StrokeFont f;
    f.cap = 24;
    f.descent = -8;
    for (const Design &d : kDesign)
      f.glyphs[static_cast<unsigned char>(d.code)] = Parse(d.path);
    return f;
  }();
  return font;
}

const StrokeFont &SerifStrokeFont() {
  static const StrokeFont font = [] {
    StrokeFont f = SharedStrokeFont();
    for (StrokeFont::Glyph &g : f.glyphs) {
      std::vector<std::vector<StrokeFont::PointF>> serifs;
      for (const auto &line : g.strokes) {
        // each end of the polyline, with the point next to it
        const std::pair<StrokeFont::PointF, StrokeFont::PointF> ends[2] = {
            {line.front(), line[1]}, {line.back(), line[line.size() - 2]}};
        for (const auto &[end, next] : ends) {
          const double dx = next.x - end.x, dy = next.y - end.y;
          const bool steep = std::abs(dy) > 2 * std::abs(dx) && std::abs(dy) >= 4;
          const bool onLine = end.y == 0 || end.y == 16 || end.y == 24 || end.y == -8;
          if (steep && onLine)
            serifs.push_back({{end.x - 2, end.y}, {end.x + 2, end.y}});
        }
      }
      g.strokes.insert(g.strokes.end(), serifs.begin(), serifs.end());
    }
    return f;
  }();
  return font;
}

const StrokeStyle &StrokeStyleOf(int font) {
  static const StrokeStyle triplex{1, {{0, 0}, {1, 0}, {0, 1}}, true};
  static const StrokeStyle small{1.0 / 3, {{0, 0}}};
  static const StrokeStyle sans{1, {{0, 0}}};
  static const StrokeStyle gothic{1, {{0, 0}, {1, -1}}};
  switch (font) {
  case 1:
    return triplex;
  case 2:
    return small;
  case 4:
    return gothic;
  default:
    return sans;
  }
}

} // namespace graph::detail
