// Tests of the Dos unit: packed times, FindFirst/FindNext, FSplit/FExpand/FSearch,
// attributes, environment, Exec.
#include <roopl/pascal.hpp>
#include <roopl/units/dos.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

template <int N> std::string text(const pas::String<N> &s) {
  return std::string(reinterpret_cast<const char *>(s.chars()), static_cast<std::size_t>(s.length()));
}
pas::string pstr(const std::string &s) {
  return pas::string(pas::StrArg(reinterpret_cast<const pas::Char *>(s.data()),
                                 static_cast<int>(s.size())));
}

TEST(Dos, PackAndUnpackTime) {
  dos::DateTime t{1992, 6, 15, 13, 45, 58};
  pas::longint p = 0;
  dos::PackTime(t, p);
  EXPECT_EQ(static_cast<std::uint32_t>(p), (12u << 25 | 6u << 21 | 15u << 16 | 13u << 11 | 45u << 5 | 29u));
  dos::DateTime back{};
  dos::UnpackTime(p, back);
  EXPECT_EQ(back.Year, 1992);
  EXPECT_EQ(back.Month, 6);
  EXPECT_EQ(back.Day, 15);
  EXPECT_EQ(back.Hour, 13);
  EXPECT_EQ(back.Min, 45);
  EXPECT_EQ(back.Sec, 58);
}

TEST(Dos, DateAndTimeAreSane) {
  pas::word y, m, d, dow, h, mi, s, hs;
  dos::GetDate(y, m, d, dow);
  dos::GetTime(h, mi, s, hs);
  EXPECT_GE(y, 2000);
  EXPECT_TRUE(m >= 1 && m <= 12 && d >= 1 && d <= 31 && dow <= 6);
  EXPECT_TRUE(h <= 23 && mi <= 59 && s <= 60 && hs <= 99);
}

class DosFiles : public testing::Test {
protected:
  void SetUp() override {
    dir = testing::TempDir() + "rt_dos_" + std::to_string(getpid()); // cases run in parallel
    fs::remove_all(dir);
    fs::create_directories(dir + "/SUB");
    for (const char *n : {"ONE.PAS", "two.pas", "three.txt", "README", ".hidden"})
      std::ofstream(dir + "/" + n) << "12345";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::set<std::string> find(const std::string &pattern, pas::word attr) {
    std::set<std::string> names;
    dos::SearchRec s{};
    dos::FindFirst(pstr(dir + "/" + pattern), attr, s);
    while (dos::DosError == 0) {
      names.insert(text(s.Name));
      dos::FindNext(s);
    }
    EXPECT_EQ(dos::DosError, 18);
    return names;
  }
  std::string dir;
};

// FindFirst gives DOS's names: upper case, 8.3 (a host name that is none gets an alias).
TEST_F(DosFiles, FindFirstMatchesDosWildcardsCaseInsensitively) {
  EXPECT_EQ(find("*.PAS", dos::Archive), (std::set<std::string>{"ONE.PAS", "TWO.PAS"}));
  EXPECT_EQ(find("t*.*", 0), (std::set<std::string>{"THREE.TXT", "TWO.PAS"}));
  EXPECT_EQ(find("*.*", 0), (std::set<std::string>{"ONE.PAS", "README", "THREE.TXT", "TWO.PAS"}));
  EXPECT_EQ(find("*.*", dos::AnyFile),
            (std::set<std::string>{".", "..", "HIDDEN~1", "ONE.PAS", "README", "SUB", "THREE.TXT",
                                   "TWO.PAS"}));
  EXPECT_EQ(find("?NE.PAS", 0), (std::set<std::string>{"ONE.PAS"}));
  // "*" is "*." to DOS: the names without an extension
  EXPECT_EQ(find("*", 0), (std::set<std::string>{"README"}));
  dos::SearchRec s{};
  dos::FindFirst(pstr(dir + "/one.pas"), 0, s);
  EXPECT_EQ(dos::DosError, 0);
  EXPECT_EQ(s.Size, 5);
  EXPECT_EQ(s.Attr & dos::Directory, 0);
  dos::FindFirst(pstr(dir + "/nothing.*"), 0, s);
  EXPECT_EQ(dos::DosError, 18);
  dos::FindFirst(pstr(dir + "/nodir/x.*"), 0, s);
  EXPECT_EQ(dos::DosError, 3);
}

TEST_F(DosFiles, AttributesAndFileTime) {
  pas::Text f;
  pas::Assign(f, pstr(dir + "/SUB"));
  pas::word attr = 0;
  dos::GetFAttr(f, attr);
  EXPECT_EQ(dos::DosError, 0);
  EXPECT_NE(attr & dos::Directory, 0);
  pas::Assign(f, pstr(dir + "/README"));
  dos::SetFAttr(f, dos::ReadOnly);
  dos::GetFAttr(f, attr);
  if (geteuid() != 0) { // root may write anything
    EXPECT_NE(attr & dos::ReadOnly, 0);
  }
  dos::SetFAttr(f, dos::Archive | dos::Hidden); // Hidden is remembered for the run
  dos::GetFAttr(f, attr);
  EXPECT_EQ(attr & (dos::Hidden | dos::Archive | dos::ReadOnly), dos::Hidden | dos::Archive);
  dos::SetFAttr(f, 0);
  dos::GetFAttr(f, attr);
  EXPECT_EQ(attr & (dos::Hidden | dos::Archive), 0);
  dos::DateTime t{1994, 3, 4, 10, 20, 30};
  pas::longint p = 0;
  dos::PackTime(t, p);
  dos::SetFTime(f, p); // DOS asks for an open file: invalid handle
  EXPECT_EQ(dos::DosError, 6);
  pas::Reset(f);
  dos::SetFTime(f, p);
  EXPECT_EQ(dos::DosError, 0);
  pas::longint q = 0;
  dos::GetFTime(f, q);
  EXPECT_EQ(q, p);
  pas::Close(f);
}

TEST_F(DosFiles, AttributeErrorsAreDosCodes) {
  pas::Text f;
  pas::word attr = 0;
  pas::Assign(f, pstr(dir + "/NOSUCH.TXT"));
  dos::GetFAttr(f, attr);
  EXPECT_EQ(dos::DosError, 2); // file not found
  pas::Assign(f, pstr(dir + "/NODIR/X.TXT"));
  dos::GetFAttr(f, attr);
  EXPECT_EQ(dos::DosError, 3); // path not found
  pas::Assign(f, pstr(dir + "/README"));
  dos::SetFAttr(f, dos::Directory);
  EXPECT_EQ(dos::DosError, 5); // access denied
  dos::SearchRec s{};
  dos::FindFirst(pstr(dir + "/*.XYZ"), dos::AnyFile, s);
  EXPECT_EQ(dos::DosError, 18); // no more files: DOS's answer when nothing matches
  dos::FindFirst(pstr(dir + "/NODIR/*.*"), dos::AnyFile, s);
  EXPECT_EQ(dos::DosError, 3);
}

TEST_F(DosFiles, FileRecViewFollowsTheFile) {
  pas::UntypedFile f;
  EXPECT_EQ(f.tp_.file.Mode, 0); // not assigned yet, as TP's zeroed globals
  pas::Assign(f, pstr(dir + "/README"));
  EXPECT_EQ(f.tp_.file.Mode, pas::fmClosed);
  EXPECT_EQ(std::string(reinterpret_cast<const char *>(f.tp_.file.Name.e)), dir + "/README");
  pas::Reset(f, 16);
  EXPECT_EQ(f.tp_.file.Mode, pas::fmInOut);
  EXPECT_EQ(f.tp_.file.RecSize, 16);
  EXPECT_GT(f.tp_.file.Handle, 2);
  pas::Close(f);
  EXPECT_EQ(f.tp_.file.Mode, pas::fmClosed);
  pas::Text t;
  pas::Assign(t, pstr(dir + "/README"));
  EXPECT_EQ(t.tp_.text.BufSize, 128);
  EXPECT_EQ(t.tp_.text.BufPtr, &t.tp_.text.Buffer);
  pas::Reset(t);
  EXPECT_EQ(t.tp_.text.Mode, pas::fmInput);
  pas::Close(t);
  f.tp_.file.Mode = 0; // a mode a program wrote: the runtime believes it
  pas::Reset(pas::NoIOCheck(f));
  EXPECT_EQ(pas::IOResult(), 102); // file not assigned
}

TEST_F(DosFiles, FSplitFExpandFSearch) {
  dos::DirStr d;
  dos::NameStr n;
  dos::ExtStr e;
  dos::FSplit("C:\\TP\\BIN\\TURBO.EXE", d, n, e);
  EXPECT_EQ(text(d), "C:\\TP\\BIN\\");
  EXPECT_EQ(text(n), "TURBO");
  EXPECT_EQ(text(e), ".EXE");
  dos::FSplit("longfilename.extension", d, n, e);
  EXPECT_EQ(text(n), "longfile");
  EXPECT_EQ(text(e), ".ext");
  EXPECT_EQ(text(dos::FExpand(pstr(dir + "/SUB/../README"))),
            (fs::path(dir) / "README").lexically_normal().string());
  EXPECT_EQ(text(dos::FSearch("README", pstr("/nonexistent;" + dir))), dir + "/README");
  EXPECT_EQ(text(dos::FSearch("NOPE", pstr(dir))), "");
}

TEST(Dos, Environment) {
  setenv("ROOPL_RT_TEST", "value", 1);
  EXPECT_EQ(text(dos::GetEnv("ROOPL_RT_TEST")), "value");
  EXPECT_EQ(text(dos::GetEnv("ROOPL_RT_UNSET_VARIABLE")), "");
  bool seen = false;
  for (pas::integer i = 1; i <= dos::EnvCount(); ++i)
    seen = seen || text(dos::EnvStr(i)) == "ROOPL_RT_TEST=value";
  EXPECT_TRUE(seen);
  EXPECT_EQ(pas::Lo(dos::DosVersion()), 5);
}

TEST(Dos, ExecReportsTheExitCode) {
  dos::Exec("/bin/sh", "-c 'exit 7'");
  EXPECT_EQ(dos::DosError, 0);
  EXPECT_EQ(dos::DosExitCode(), 7);
  EXPECT_GT(dos::DiskSize(0), 0);
}

} // namespace
