// Tests of what the Objects unit's C++ side gives the translated code (rt/objects.hpp,
// rt/localcode.hpp, src/objects_rt.cpp): far local routines called through their address,
// the code of a Load/Store method called through @T.M, the VMT identity words and the
// objects TStream.Get makes from them, and TDosStream's DOS handles.
#include <roopl/pascal.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace objects::rt {
pas::integer DosOpen(const pas::string &Name, pas::word Mode, pas::word &Handle);
pas::integer DosClose(pas::word Handle);
pas::integer DosRead(pas::word Handle, void *Buf, pas::word Count, pas::word &Done);
pas::integer DosWrite(pas::word Handle, void *Buf, pas::word Count, pas::word &Done);
pas::integer DosSeek(pas::word Handle, pas::longint Pos);
pas::integer DosTell(pas::word Handle, pas::longint &Pos);
pas::integer DosFileSize(pas::word Handle, pas::longint &Size);
pas::integer DosTruncate(pas::word Handle);
pas::integer CStrComp(pas::Char *A, pas::Char *B);
pas::word CStrLen(pas::Char *P);
} // namespace objects::rt

namespace {

struct Item {
  int value;
};

TEST(LocalCode, CallsTheLambdaWithTheItemAsTpPassedIt) {
  int sum = 0;
  Item a{5};
  // value parameter of a pointer type: the item's pointer itself
  auto byPointer = [&](Item *p) -> void { sum += p->value; };
  // var parameter: the item as the variable
  auto byVar = [&](Item &it) -> void { it.value *= 10; };
  // const parameter of a pointer type: a value as well
  auto byConstPointer = [&](Item *const &p) -> bool { return p->value > 20; };
  pas::LocalCode c1{byPointer}, c2{byVar}, c3{byConstPointer};
  pas::CallLocalProc(c1.address(), &a);
  EXPECT_EQ(sum, 5);
  pas::CallLocalProc(c2.address(), &a);
  EXPECT_EQ(a.value, 50);
  EXPECT_TRUE(pas::CallLocalFunc(c3.address(), &a));
  a.value = 1;
  EXPECT_FALSE(pas::CallLocalFunc(c3.address(), &a));
  // a procedure called as a test is false
  EXPECT_FALSE(pas::CallLocalFunc(c1.address(), &a));
}

TEST(LocalCode, RecursiveFormAndNesting) {
  int depth = 0;
  std::function<void(Item *)> visit;
  pas::LocalCode outer{visit};
  visit = [&](Item *p) -> void {
    ++depth;
    auto inner = [&](Item *q) -> void { depth += q->value; };
    pas::LocalCode in{inner};
    pas::CallLocalProc(in.address(), p);
  };
  Item it{100};
  pas::CallLocalProc(outer.address(), &it);
  EXPECT_EQ(depth, 101);
}

// g++ cannot see that the destructor unlinks the object from the list of live ones
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdangling-pointer"
TEST(LocalCode, LiveOnesAreFoundAndEndedOnesAreNot) {
  auto f = [](Item *) -> void {};
  std::uintptr_t gone = 0; // only compared: the object it was ended with its scope
  {
    pas::LocalCode c{f};
    gone = reinterpret_cast<std::uintptr_t>(c.address());
    EXPECT_EQ(pas::LocalCode::Find(c.address()), &c);
  }
  EXPECT_EQ(pas::LocalCode::Find(reinterpret_cast<const void *>(gone)), nullptr);
}
#pragma GCC diagnostic pop

int globalCalls = 0;
void GlobalAction(void *p) { globalCalls += static_cast<Item *>(p)->value; }

TEST(LocalCode, AnyOtherPointerIsAGlobalRoutine) {
  Item it{7};
  pas::CallLocalProc(reinterpret_cast<void *>(&GlobalAction), &it);
  EXPECT_EQ(globalCalls, 7);
}

struct Root {
  virtual ~Root() = default;
  int loaded = 0;
};
struct Shape : Root {
  int x = 0;
  bool Load(int &source) {
    x = source;
    loaded = 1;
    return source >= 0; // a constructor: false after Fail
  }
  void Store(int &target) { target = x; }
};
struct Circle : Shape {
  int r = 3;
};

TEST(MethodCode, CallsTheMemberForAnObjectGivenAsItsRoot) {
  void *load = pas::CodeOf<Shape, Root, &Shape::Load>();
  void *store = pas::CodeOf<Shape, Root, &Shape::Store>();
  Circle c;
  Root *asRoot = &c;
  int v = 42;
  EXPECT_TRUE(pas::CallConstructorCode(load, asRoot, &v));
  EXPECT_EQ(c.x, 42);
  int out = 0;
  pas::CallMethodCode(store, asRoot, &out);
  EXPECT_EQ(out, 42);
  v = -1;
  EXPECT_FALSE(pas::CallConstructorCode(load, asRoot, &v));
  EXPECT_EQ(load, (pas::CodeOf<Shape, Root, &Shape::Load>())); // one code per method
}

TEST(VmtOfs, EveryTypeHasAWordOfItsOwn) {
  const pas::word shape = pas::VmtOfs<Shape, Root>();
  const pas::word circle = pas::VmtOfs<Circle, Root>();
  EXPECT_NE(shape, 0);
  EXPECT_NE(circle, 0);
  EXPECT_NE(shape, circle);
  EXPECT_EQ(shape, (pas::VmtOfs<Shape, Root>()));
  Circle c;
  Shape &asShape = c;
  EXPECT_EQ(pas::VmtOfsOf(asShape), circle); // the dynamic type
}

TEST(VmtOfs, GetMakesTheObjectOfTheRegisteredType) {
  const pas::word circle = pas::VmtOfs<Circle, Root>();
  void *obj = pas::NewObjectOfVmt(circle);
  ASSERT_NE(obj, nullptr);
  Root *r = static_cast<Root *>(obj);
  EXPECT_NE(dynamic_cast<Circle *>(r), nullptr);
  EXPECT_EQ(static_cast<Circle *>(r)->r, 3); // value-initialised, then the class's own
  // the ancestor's Load run on the descendant the record names
  int v = 9;
  EXPECT_TRUE(pas::CallConstructorCode(pas::CodeOf<Shape, Root, &Shape::Load>(), obj, &v));
  EXPECT_EQ(static_cast<Circle *>(r)->x, 9);
  pas::FreeObjectOfVmt(circle, obj);
  // a word that names no type makes nothing
  EXPECT_EQ(pas::NewObjectOfVmt(0), nullptr);
  EXPECT_EQ(pas::NewObjectOfVmt(60000), nullptr);
}

TEST(DosHandles, CreateWriteSeekReadTruncate) {
  char tmpl[] = "/tmp/objects_test_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  pas::string name;
  name = pas::string(pas::StrArg(reinterpret_cast<const pas::Char *>((dir + "/DATA.BIN").c_str()),
                                 static_cast<int>(dir.size() + 9)));
  pas::word h = 0, done = 0;
  ASSERT_EQ(objects::rt::DosOpen(name, 0x3C00, h), 0);
  char text[] = "Turbo Pascal";
  EXPECT_EQ(objects::rt::DosWrite(h, text, 12, done), 0);
  EXPECT_EQ(done, 12);
  pas::longint pos = -1, size = -1;
  EXPECT_EQ(objects::rt::DosTell(h, pos), 0);
  EXPECT_EQ(pos, 12);
  EXPECT_EQ(objects::rt::DosSeek(h, 6), 0);
  char back[8] = {};
  EXPECT_EQ(objects::rt::DosRead(h, back, 8, done), 0);
  EXPECT_EQ(done, 6); // the end of the file
  EXPECT_EQ(std::string(back, 6), "Pascal");
  EXPECT_EQ(objects::rt::DosSeek(h, 5), 0);
  EXPECT_EQ(objects::rt::DosTruncate(h), 0);
  EXPECT_EQ(objects::rt::DosFileSize(h, size), 0);
  EXPECT_EQ(size, 5);
  EXPECT_EQ(objects::rt::DosClose(h), 0);
  // open for reading only: writing fails with access denied
  ASSERT_EQ(objects::rt::DosOpen(name, 0x3D00, h), 0);
  EXPECT_NE(objects::rt::DosWrite(h, text, 1, done), 0);
  objects::rt::DosClose(h);
  std::remove((dir + "/DATA.BIN").c_str());
  // DOS's error codes: file not found, path not found, invalid access code
  pas::string missing = pas::string(pas::StrArg(
      reinterpret_cast<const pas::Char *>((dir + "/NONE.DAT").c_str()),
      static_cast<int>(dir.size() + 9)));
  EXPECT_EQ(objects::rt::DosOpen(missing, 0x3D00, h), 2);
  pas::string noDir = pas::string(pas::StrArg(
      reinterpret_cast<const pas::Char *>((dir + "/NODIR/X.DAT").c_str()),
      static_cast<int>(dir.size() + 12)));
  EXPECT_EQ(objects::rt::DosOpen(noDir, 0x3C00, h), 3);
  EXPECT_EQ(objects::rt::DosOpen(missing, 0x3D03, h), 12);
  EXPECT_EQ(objects::rt::DosClose(0xFFFF), 6);
  rmdir(tmpl);
}

TEST(CStrings, LengthAndComparisonAsStrComp) {
  pas::Char a[] = {'a', 'b', 'c', 0}, b[] = {'a', 'b', 'd', 0}, e[] = {0};
  EXPECT_EQ(objects::rt::CStrLen(a), 3);
  EXPECT_EQ(objects::rt::CStrLen(nullptr), 0);
  EXPECT_LT(objects::rt::CStrComp(a, b), 0);
  EXPECT_GT(objects::rt::CStrComp(b, a), 0);
  EXPECT_EQ(objects::rt::CStrComp(a, a), 0);
  EXPECT_EQ(objects::rt::CStrComp(e, nullptr), 0);
}

} // namespace
