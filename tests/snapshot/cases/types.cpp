// types: translated from types.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "types.pas"
namespace types {

#line 2 "types.pas"
// Declarations: enumerations, subranges, arrays with char and enum indices, records,
//   string[N], typed constants.
#line 5 "types.pas"
enum Color : std::uint8_t { Red, Green, Blue };
using Digit = pas::shortint;
using Letters = pas::Char;
using Counts = pas::Array<pas::integer, 97, 122>;
using Mixer = pas::Array<pas::RoundedReal, 0, 2>;
using Grid = pas::Array<pas::Array<Digit, 1, 4>, 1, 3>;
using Name = pas::String<12>;
struct Point {
  pas::RoundedReal x;
  pas::RoundedReal y;
  Name tag;
};
pas::Array<pas::integer, 1, 5> Primes = {{2, 3, 5, 7, 11}};
Point Origin = {.x = 0.0, .y = 0.0, .tag = "origin"};
Color Start = Green;
#line 21 "types.pas"
Color c{};
Digit d{};
pas::Char ch{};
Counts tally{};
Mixer mix{};
Grid g{};
Point p{};
struct shades_type {
  Color light;
  Color dark;
};
shades_type shades{};

#line 31 "types.pas"
void main_program() {
  for (ch = 'a'; ch <= 'z'; ++ch) {
    tally[ch] = pas::Ord(ch) - pas::Ord('a');
  }
#line 34 "types.pas"
  for (pas::ForRange c_for(c, Red, Blue); c_for; c_for.next()) {
    mix[c] = pas::Divide(pas::Ord(c), 2);
  }
#line 36 "types.pas"
  d = 9;
  g[2][3] = d;
  p = Origin;
  p.x = p.x + Primes[3];
  shades.light = pas::Succ(Start);
  shades.dark = pas::Pred(shades.light);
  pas::Writeln(pas::Output, tally['z'], ' ', pas::Fmt(mix[Blue], 4, 1), ' ', g[2][3], ' ', p.tag, ' ', pas::Fmt(p.x, 0, 1));
  pas::Writeln(pas::Output, pas::Ord(shades.dark), ' ', pas::Ord(pas::Succ(Start) == Blue));
}

} // namespace types

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  types::main_program();
  pas::Halt(0);
}
