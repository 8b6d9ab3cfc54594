// Tests of the null-terminated strings: rt/pchar.hpp (the helpers {$X+} translates to), the
// Strings unit (units/strings.hpp) and WinDos's string-handling routines (units/windos.hpp).
#include <roopl/pascal.hpp>
#include <roopl/units/dos.hpp>
#include <roopl/units/strings.hpp>
#include <roopl/units/windos.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

std::string str(const pas::Char *p) { return reinterpret_cast<const char *>(p); }
std::string str(pas::StrArg a) {
  std::string s;
  for (int i = 0; i < a.size(); ++i)
    s.push_back(static_cast<char>(a[i]));
  return s;
}

TEST(PChar, LiteralIsAWritableNullTerminatedCopy) {
  pas::PChar p = pas::PCharLit<"Hello">();
  EXPECT_EQ(str(p), "Hello");
  EXPECT_EQ(p[5], 0);
  p[0] = 'J'; // TP lets a program write into the constant; here it is static storage
  EXPECT_EQ(str(pas::PCharLit<"Hello">()), "Jello"); // the same constant, the same copy
  p[0] = 'H';
  EXPECT_NE(pas::PCharLit<"Hello">(), pas::PCharLit<"Hello!">());
}

TEST(PChar, ZeroBasedArrays) {
  auto a = pas::FromCharsPadded<pas::Array<pas::Char, 0, 7>>("abc");
  EXPECT_EQ(str(pas::ZStr(a)), "abc");
  for (int i = 3; i <= 7; ++i)
    EXPECT_EQ(a[i], 0);
  EXPECT_EQ(pas::PCharOf(a), a.e);
  auto full = pas::FromChars<pas::Array<pas::Char, 0, 3>>("wxyz"); // no #0 in it
  EXPECT_EQ(str(pas::ZStr(full)), "wxyz");                        // bounded by the array
  EXPECT_EQ(pas::ZStr(static_cast<pas::PChar>(nullptr)).size(), 0);
}

TEST(PChar, ArithmeticAndIncDec) {
  auto a = pas::FromCharsPadded<pas::Array<pas::Char, 0, 9>>("pointer");
  pas::PChar p = pas::PCharOf(a);
  pas::PChar q = p;
  pas::Inc(q);
  pas::Inc(q, 2);
  EXPECT_EQ(str(q), "nter");
  EXPECT_EQ(pas::PCharDiff(q, p), 3);
  pas::Dec(q, 3);
  EXPECT_EQ(q, p);
}

TEST(PChar, StrIntoZeroBasedArray) {
  pas::Array<pas::Char, 0, 4> a{};
  pas::Str(123456, a); // at most High(a) = 4 characters, then #0
  EXPECT_EQ(str(a.e), "1234");
  pas::Str(7, 3, a);
  EXPECT_EQ(str(a.e), "  7");
}

TEST(StringsUnit, CopyAndAppend) {
  pas::Char buf[32] = {};
  EXPECT_EQ(strings::StrCopy(buf, pas::PCharLit<"abc">()), buf);
  EXPECT_EQ(strings::StrLen(buf), 3);
  EXPECT_EQ(strings::StrECopy(buf + 3, pas::PCharLit<"def">()), buf + 6);
  EXPECT_EQ(str(buf), "abcdef");
  strings::StrLCat(buf, pas::PCharLit<"0123456789">(), 9); // MaxLen: the whole result
  EXPECT_EQ(str(buf), "abcdef012");
  strings::StrLCopy(buf, pas::PCharLit<"truncated">(), 5);
  EXPECT_EQ(str(buf), "trunc");
  strings::StrPCopy(buf, pas::string("pascal"));
  EXPECT_EQ(str(buf), "pascal");
  strings::StrMove(buf + 1, buf, 3); // overlapping, exactly Count characters
  EXPECT_EQ(str(buf), "ppasal");
  EXPECT_EQ(strings::StrEnd(buf), buf + 6);
}

TEST(StringsUnit, CompareLikeTP) {
  using strings::StrComp;
  EXPECT_EQ(StrComp(pas::PCharLit<"abc">(), pas::PCharLit<"abd">()), -1);
  EXPECT_EQ(StrComp(pas::PCharLit<"ab">(), pas::PCharLit<"abc">()), -'c');
  EXPECT_EQ(StrComp(pas::PCharLit<"\310">(), pas::PCharLit<"a">()), 200 - 'a');
  EXPECT_EQ(strings::StrIComp(pas::PCharLit<"HeLLo">(), pas::PCharLit<"hello">()), 0);
  EXPECT_EQ(strings::StrLComp(pas::PCharLit<"abcX">(), pas::PCharLit<"abcY">(), 3), 0);
  EXPECT_EQ(strings::StrLIComp(pas::PCharLit<"ABCx">(), pas::PCharLit<"abcY">(), 4), 'X' - 'Y');
  EXPECT_EQ(StrComp(nullptr, pas::PCharLit<"">()), 0); // nil reads as ""
}

TEST(StringsUnit, Search) {
  pas::PChar s = pas::PCharLit<"C:\\TP\\BIN\\TURBO.EXE">();
  EXPECT_EQ(str(strings::StrScan(s, '\\')), "\\TP\\BIN\\TURBO.EXE");
  EXPECT_EQ(str(strings::StrRScan(s, '\\')), "\\TURBO.EXE");
  EXPECT_EQ(strings::StrScan(s, 0), strings::StrEnd(s)); // the #0 is part of the string
  EXPECT_EQ(strings::StrScan(s, 'Z'), nullptr);
  EXPECT_EQ(str(strings::StrPos(s, pas::PCharLit<"BIN">())), "BIN\\TURBO.EXE");
  EXPECT_EQ(strings::StrPos(s, pas::PCharLit<"">()), nullptr); // TP: nil
  EXPECT_EQ(strings::StrPos(pas::PCharLit<"ab">(), pas::PCharLit<"abc">()), nullptr);
}

TEST(StringsUnit, CaseHeapAndPascalStrings) {
  pas::Char buf[16] = {};
  strings::StrCopy(buf, pas::PCharLit<"Mixed \x81 1">());
  EXPECT_EQ(str(strings::StrUpper(buf)), "MIXED \x81 1"); // only a..z change
  EXPECT_EQ(str(strings::StrLower(buf)), "mixed \x81 1");
  pas::string s = strings::StrPas(buf);
  EXPECT_EQ(s.length(), 9);
  pas::PChar p = strings::StrNew(buf);
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p, buf);
  EXPECT_EQ(str(p), str(buf));
  strings::StrDispose(p);
  EXPECT_EQ(strings::StrNew(pas::PCharLit<"">()), nullptr);
  EXPECT_EQ(strings::StrNew(nullptr), nullptr);
  strings::StrDispose(nullptr);
}

TEST(WinDos, FileSplitPartsAndFlags) {
  pas::Char dir[windos::fsDirectory + 1], name[windos::fsFileName + 1],
      ext[windos::fsExtension + 1];
  pas::word f = windos::FileSplit(pas::PCharLit<"C:\\TP\\TURBO.EXE">(), dir, name, ext);
  EXPECT_EQ(str(dir), "C:\\TP\\");
  EXPECT_EQ(str(name), "TURBO");
  EXPECT_EQ(str(ext), ".EXE");
  EXPECT_EQ(f, windos::fcDirectory | windos::fcFileName | windos::fcExtension);
  f = windos::FileSplit(pas::PCharLit<"LONGFILENAME.TEXT">(), nullptr, name, ext);
  EXPECT_EQ(str(name), "LONGFILE"); // at most fsFileName characters
  EXPECT_EQ(str(ext), ".TEX");      // at most fsExtension
  EXPECT_EQ(f, windos::fcFileName | windos::fcExtension);
  f = windos::FileSplit(pas::PCharLit<"*.PAS">(), dir, name, ext);
  EXPECT_EQ(f & windos::fcWildcards, windos::fcWildcards);
  EXPECT_EQ(str(dir), "");
}

TEST(WinDos, OwnDosError) {
  dos::DosError = 0;
  windos::TSearchRec s{};
  windos::FindFirst(pas::PCharLit<"/nonexistent-windos-dir/*.*">(), windos::faAnyFile, s);
  EXPECT_EQ(windos::DosError, 3);
  EXPECT_EQ(dos::DosError, 0); // the Dos unit's DosError is its own
  windos::CreateDir(pas::PCharLit<"/nonexistent-windos-dir/sub">());
  EXPECT_EQ(windos::DosError, 3);
  EXPECT_EQ(pas::IOResult(), 0); // reported in DosError, not InOutRes
}

} // namespace
