// pallet: translated from pallet.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "pallet.pas"
namespace pallet {

#line 2 "pallet.pas"
// A palletising planner in the style of a ROOPL application, using only the core language:
//   it lays parts out on a pallet, plans the order of the pick-and-place moves, estimates the
//   joint motion of a two-link arm for each and prints a report. This is the snapshot that shows
//   how the generated C++ reads: one C++ function per routine, the comments carried along.
#line 8 "pallet.pas"
constexpr pas::integer Rows = 3;
constexpr pas::integer Cols = 4;
constexpr pas::integer PartCount = 12; // Rows * Cols
constexpr pas::real Pitch = 55.0; // mm between part centres
constexpr pas::real L1 = 431.8; // upper arm, mm
constexpr pas::real L2 = 433.07; // forearm, mm
constexpr pas::integer MaxName = 10;
#line 17 "pallet.pas"
enum Motion : std::uint8_t { JointMove, StraightMove, Approach, Depart };
using Slot = pas::shortint;
using PartName = pas::String<MaxName>;
struct Position {
  pas::RoundedReal x;
  pas::RoundedReal y;
  pas::RoundedReal z;
};
#line 23 "pallet.pas"
struct Part {
  PartName name;
  Position home;
  pas::integer weight;
  bool placed;
};
using PartList = pas::Array<Part, 1, PartCount>;
using Plan = pas::Array<Slot, 1, PartCount>;
using MotionCount = pas::Array<pas::integer, 0, 3>;
#line 34 "pallet.pas"
PartList parts{};
Plan order{};
MotionCount counts{};
pas::longint totalWeight{};
pas::RoundedReal reach{};
Motion m{};
pas::integer i{};
#line 42 "pallet.pas"
// Builds the name of part number n: 'P01' .. 'P12'.
PartName PartLabel(pas::integer n) {
  PartName PartLabel_result{};
  PartName s{};
#line 47 "pallet.pas"
  s = 'P';
  if (n < 10)
    pas::AppendTo(s, '0');
  if (n >= 10)
    pas::AppendTo(s, pas::Chr(pas::Ord('0') + pas::Div(n, 10)));
  PartLabel_result = s + pas::Chr(pas::Ord('0') + pas::Mod(n, 10));
  return PartLabel_result;
}

#line 55 "pallet.pas"
// Fills the pallet row by row.
void LayOut(PartList &list) {
#line 58 "pallet.pas"
  pas::integer r{}, c{}, n{};
#line 60 "pallet.pas"
  n = 0;
  for (r = 1; r <= Rows; ++r) {
    for (c = 1; c <= Cols; ++c) {
#line 64 "pallet.pas"
      n = n + 1;
      {
        auto &with1 = list[n];
        with1.name = PartLabel(n);
        with1.home.x = 300.0 + (pas::integer(c - 1)) * Pitch;
        with1.home.y = -100.0 + (pas::integer(r - 1)) * Pitch;
        with1.home.z = 20.0;
        with1.weight = 150 + pas::Mod((pas::integer(n * 37)), 90);
        with1.placed = false;
      }
    }
  }
}

#line 77 "pallet.pas"
// Distance of a position from the shoulder axis, in the horizontal plane.
pas::real Radius(const Position &p) {
  pas::RoundedReal Radius_result{};
  Radius_result = pas::Sqrt(pas::Sqr(p.x) + pas::Sqr(p.y));
  return Radius_result;
}

#line 83 "pallet.pas"
// Elbow angle (degrees) for a point at distance d, by the law of cosines; -1 when out of reach.
pas::real ElbowAngle(pas::RoundedReal d) {
  pas::RoundedReal ElbowAngle_result{};
  pas::RoundedReal c{};
#line 88 "pallet.pas"
  c = pas::Divide((pas::Sqr(d) - pas::Sqr(L1) - pas::Sqr(L2)), (2 * L1 * L2));
  if ((c < -1) || (c > 1)) {
    ElbowAngle_result = -1;
  } else {
    ElbowAngle_result = pas::Divide(pas::ArcTan(pas::Divide(pas::Sqrt(1 - pas::Sqr(c)), c)) * 180, pas::Pi);
  }
#line 93 "pallet.pas"
  return ElbowAngle_result;
}

#line 95 "pallet.pas"
// Orders the slots by decreasing weight: heavy parts go first (a plain insertion sort).
void PlanOrder(const PartList &list, Plan &p) {
#line 98 "pallet.pas"
  pas::integer i{}, j{};
  Slot key{};
#line 101 "pallet.pas"
  auto Heavier = [&](Slot a, Slot b) -> bool {
    bool Heavier_result{};
    Heavier_result = list[a].weight > list[b].weight;
    return Heavier_result;
  };
#line 107 "pallet.pas"
  for (i = 1; i <= PartCount; ++i) {
    p[i] = i;
  }
#line 109 "pallet.pas"
  for (i = 2; i <= PartCount; ++i) {
#line 111 "pallet.pas"
    key = p[i];
    j = i - 1;
    while ((j >= 1) && Heavier(key, p[j])) {
#line 115 "pallet.pas"
      p[pas::integer(j + 1)] = p[j];
      j = j - 1;
    }
    p[pas::integer(j + 1)] = key;
  }
}

// Counts the motions one pick-and-place needs and returns how many there were.
pas::integer Moves(MotionCount &n, bool straight) {
  pas::integer Moves_result{};
  pas::integer before{}, after{};
  Motion k{};
#line 128 "pallet.pas"
  auto Count = [&](Motion what) -> void {
#line 130 "pallet.pas"
    pas::Inc(n[what]);
  };
#line 134 "pallet.pas"
  before = 0;
  for (pas::ForRange k_for(k, JointMove, Depart); k_for; k_for.next()) {
    before = before + n[k];
  }
#line 137 "pallet.pas"
  Count(JointMove);
  Count(Approach);
  if (straight) {
    Count(StraightMove);
  } else {
    Count(JointMove);
  }
#line 143 "pallet.pas"
  Count(Depart);
  after = 0;
  for (pas::ForRange k_for(k, JointMove, Depart); k_for; k_for.next()) {
    after = after + n[k];
  }
#line 147 "pallet.pas"
  Moves_result = after - before;
  return Moves_result;
}

#line 150 "pallet.pas"
pas::string MotionName(Motion k) {
  pas::string MotionName_result{};
  switch (k) {
    case JointMove:
#line 153 "pallet.pas"
      MotionName_result = "joint";
      break;
    case StraightMove:
#line 154 "pallet.pas"
      MotionName_result = "straight";
      break;
    case Approach:
#line 155 "pallet.pas"
      MotionName_result = "approach";
      break;
    case Depart:
#line 156 "pallet.pas"
      MotionName_result = "depart";
      break;
    default:
      break;
  }
#line 158 "pallet.pas"
  return MotionName_result;
}

#line 160 "pallet.pas"
void Report() {
#line 162 "pallet.pas"
  pas::integer i{}, steps{};
  pas::RoundedReal d{}, e{};
#line 165 "pallet.pas"
  pas::Writeln(pas::Output, "slot part    x       y      radius  elbow  moves");
  for (i = 1; i <= PartCount; ++i) {
    {
      auto &with1 = parts[order[i]];
      d = Radius(with1.home);
      e = ElbowAngle(d);
      steps = Moves(counts, d > 400);
      pas::Write(pas::Output, pas::Fmt(i, 4), ' ', pas::Fmt(with1.name, 4), pas::Fmt(with1.home.x, 8, 1), pas::Fmt(with1.home.y, 8, 1), pas::Fmt(d, 9, 2));
      if (e < 0) {
        pas::Write(pas::Output, "   -----");
      } else {
        pas::Write(pas::Output, pas::Fmt(e, 8, 2));
      }
#line 177 "pallet.pas"
      pas::Writeln(pas::Output, pas::Fmt(steps, 6));
      with1.placed = true;
      totalWeight = totalWeight + with1.weight;
    }
  }
}


#line 183 "pallet.pas"
void main_program() {
  LayOut(parts);
  PlanOrder(parts, order);
  for (pas::ForRange m_for(m, JointMove, Depart); m_for; m_for.next()) {
    counts[m] = 0;
  }
#line 188 "pallet.pas"
  totalWeight = 0;
  Report();
  reach = L1 + L2;
  pas::Writeln(pas::Output, "total weight ", totalWeight, " g, reach ", pas::Fmt(reach, 0, 2), " mm");
  for (pas::ForRange m_for(m, JointMove, Depart); m_for; m_for.next()) {
    pas::Write(pas::Output, pas::Fmt(MotionName(m), 9)), pas::Writeln(pas::Output, pas::Fmt(counts[m], 4));
  }
#line 194 "pallet.pas"
  i = 0;
  do {
    i = i + 1;
  } while (!((parts[i].placed && (parts[i].weight > 200)) || (i == PartCount)));
  pas::Writeln(pas::Output, "first heavy part: ", parts[i].name);
}

} // namespace pallet

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  pallet::main_program();
  pas::Halt(0);
}
