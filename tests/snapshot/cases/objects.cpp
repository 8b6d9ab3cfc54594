// objects: translated from objects.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "objects.pas"
namespace objects {

#line 2 "objects.pas"
// A four-type hierarchy: a root with a virtual method, a descendant that
//   overrides it and adds a static method hiding the root's, one that calls its
//   ancestors both ways, and a fourth reached only through root pointers.
#line 6 "objects.pas"
struct TShape;
using PShape = TShape *;
#line 7 "objects.pas"
struct TShape {
  pas::String<12> Name;
  bool Init(const pas::string &N); // constructor
  virtual pas::real Area();
  void Describe();
  virtual void Done(); // destructor
#line 14 "objects.pas"
  // private: only this program uses the members below
  pas::Packed<pas::integer> Serial; // private to this program
  // Dispose may delete a descendant through a pointer to this type
  virtual ~TShape() = default;
};

#line 17 "objects.pas"
struct TRect;
using PRect = TRect *;
#line 18 "objects.pas"
struct TRect : TShape {
  pas::Real48 W;
  pas::Real48 H;
#line 20 "objects.pas"
  bool Init(const pas::string &N, pas::RoundedReal AW, pas::RoundedReal AH); // constructor
  pas::real Area() override;
  void Describe(pas::integer Indent); // hides TShape.Describe
};

struct TSquare;
using PSquare = TSquare *;
#line 26 "objects.pas"
struct TSquare : TRect {
  bool Init(const pas::string &N, pas::RoundedReal Side); // constructor
  pas::real Area() override;
};

struct TCube;
using PCube = TCube *;
#line 32 "objects.pas"
struct TCube : TSquare {
  void Done() override; // destructor
};

#line 37 "objects.pas"
pas::integer Count{};
#line 39 "objects.pas"
bool TShape::Init(const pas::string &N) {
  bool Init_result = true; // false after Fail
  Name = N;
  pas::Inc(Count);
  Serial = Count;
  return Init_result;
}

#line 46 "objects.pas"
pas::real TShape::Area() {
  pas::RoundedReal Area_result{};
  Area_result = 0;
  return Area_result;
}

#line 51 "objects.pas"
void TShape::Describe() {
#line 53 "objects.pas"
  pas::Write(pas::Output, Name), pas::Write(pas::Output, " #"), pas::Write(pas::Output, Serial), pas::Write(pas::Output, ": "), pas::Writeln(pas::Output, pas::Fmt(Area(), 0, 2));
}

void TShape::Done() {
#line 58 "objects.pas"
  pas::Dec(Count);
}

bool TRect::Init(const pas::string &N, pas::RoundedReal AW, pas::RoundedReal AH) {
  bool Init_result = true; // false after Fail
  TShape::Init(N);
  W = AW;
  H = AH;
  return Init_result;
}

#line 68 "objects.pas"
pas::real TRect::Area() {
  pas::RoundedReal Area_result{};
  Area_result = W * H;
  return Area_result;
}

#line 73 "objects.pas"
void TRect::Describe(pas::integer Indent) {
#line 75 "objects.pas"
  pas::Write(pas::Output, pas::Fmt("", Indent));
  TShape::Describe();
}

bool TSquare::Init(const pas::string &N, pas::RoundedReal Side) {
  bool Init_result = true; // false after Fail
  TRect::Init(N, Side, Side);
  return Init_result;
}

#line 84 "objects.pas"
pas::real TSquare::Area() {
  pas::RoundedReal Area_result{};
  Area_result = TRect::Area();
  return Area_result;
}

#line 89 "objects.pas"
void TCube::Done() {
#line 91 "objects.pas"
  pas::Writeln(pas::Output, "cube ", this->Name, " goes");
  TShape::Done();
}

#line 96 "objects.pas"
pas::Array<PShape, 1, 3> Shapes{};
TSquare S{};
TRect R{};
pas::integer i{};

void main_program() {
  Shapes[1] = pas::Construct(new TRect(), &TRect::Init, pas::string("rect"), 2, 3);
  Shapes[2] = pas::Construct(new TSquare(), &TSquare::Init, pas::string("square"), 2);
  Shapes[3] = pas::Construct(new TCube(), &TCube::Init, pas::string("cube"), 1);
  for (i = 1; i <= 3; ++i) {
    Shapes[i]->Describe();
  }
#line 107 "objects.pas"
  S.Init('s', 4);
  R = S;
  R.Describe(2);
  {
    auto &with1 = S;
#line 111 "objects.pas"
    with1.Describe(4);
  }
#line 112 "objects.pas"
  pas::Writeln(pas::Output, pas::TypeOf(*pas::Deref(Shapes[3])) == pas::TypeOf(typeid(TCube)));
  for (i = 1; i <= 3; ++i) {
    Shapes[i]->Done(), delete Shapes[i];
  }
#line 115 "objects.pas"
  pas::Writeln(pas::Output, Count);
}

} // namespace objects

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  objects::main_program();
  pas::Halt(0);
}
