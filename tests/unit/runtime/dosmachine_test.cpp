// Tests of the DOS machine (runtime/src/dosmachine): segment:offset pairs of native variables,
// the modelled memory and its limits, the BIOS data area, the drives' containment of DOS
// paths, per-drive current directories and DOS names.
#include <roopl/pascal.hpp>
#include <roopl/units/dos.hpp>

#include "dosmachine/drives.hpp"
#include "dosmachine/machine.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
namespace drives = pas::pc::drives;

struct Pair {
  pas::word a;
  pas::longint b;
  pas::byte c[3];
};
Pair global_one{};
pas::longint global_two{};

// (This test program's data is larger than 64 KB; in a Pascal program's, DSeg holds all of it:
// tests/programs/dosmachine/segments.pas.)
TEST(Segments, GlobalsShareTheDataSegment) {
  EXPECT_EQ(pas::Seg(&global_one), pas::Seg(&global_two));
  EXPECT_EQ(pas::Ofs(&global_one.c) - pas::Ofs(&global_one.a),
            reinterpret_cast<char *>(&global_one.c) - reinterpret_cast<char *>(&global_one.a));
}

TEST(Segments, PtrOfSegAndOfsIsTheAddress) {
  pas::longint local = 5;
  int *heap = new int(3);
  for (void *p : {static_cast<void *>(&global_one), static_cast<void *>(&global_one.b),
                  static_cast<void *>(&local), static_cast<void *>(heap)}) {
    EXPECT_EQ(pas::Ptr(pas::Seg(p), pas::Ofs(p)), p);
    // and the same pair every time
    EXPECT_EQ(pas::Seg(p), pas::Seg(p));
    EXPECT_EQ(pas::Ofs(p), pas::Ofs(p));
  }
  EXPECT_EQ(pas::Seg(&local), pas::SSeg());
  // Mem reaches a variable through its pair
  global_two = 0x11223344;
  EXPECT_EQ(pas::Mem(pas::Seg(&global_two), pas::Ofs(&global_two)), 0x44);
  EXPECT_EQ(pas::MemW(pas::Seg(&global_two), pas::Ofs(&global_two) + 2), 0x1122);
  // heap pointers are TP's normalised ones
  EXPECT_LT(pas::Ofs(heap), 16);
  delete heap;
  EXPECT_EQ(pas::Ptr(0, 0), nullptr);
  EXPECT_EQ(pas::Seg(nullptr), 0);
}

TEST(Segments, DistinctAddressesHaveDistinctPairs) {
  static char block[3 * 65536];
  std::uint32_t first = pas::pc::seg_ofs_of(block);
  for (std::size_t i = 1; i < sizeof block; i += 4093)
    EXPECT_NE(pas::pc::seg_ofs_of(block + i), first);
  EXPECT_EQ(pas::Ptr(pas::Seg(block + 100000), pas::Ofs(block + 100000)), block + 100000);
}

TEST(Memory, TheModelledRegions) {
  EXPECT_EQ(pas::MemW(0x40, 0x4A), 80);   // columns
  EXPECT_EQ(pas::Mem(0x40, 0x84), 24);    // rows - 1
  EXPECT_EQ(pas::Mem(0xF000, 0xFFFE), 0xFC); // an AT
  EXPECT_EQ(pas::MemW(pas::PrefixSeg(), 0), 0x20CD); // int 20h starts the PSP
  // the tick count moves with the clock, 18.2 times a second
  pas::longint t0 = pas::MemL(0x40, 0x6C);
  usleep(120000);
  pas::longint t1 = pas::MemL(0x40, 0x6C);
  EXPECT_GE(t1 - t0, 1);
  EXPECT_LE(t1 - t0, 4);
  EXPECT_LT(t1, 1573040 + 1);
  // the same byte by two spellings of its address
  pas::Mem(0xB800, 0x10) = 'A';
  EXPECT_EQ(pas::Mem(0xB000, 0x8010), 'A');
}

TEST(Memory, AnAddressNothingIsModelledAtIsError216) {
  EXPECT_EXIT(
      {
        std::fflush(stdout);
        pas::Mem(0x0070, 0) = 1; // DOS's own memory: not modelled
      },
      testing::ExitedWithCode(216), "");
  using Bytes = pas::Array<pas::byte, 0, 255>;
  EXPECT_EXIT(
      {
        pas::Absolute<Bytes>(0x0040, 0x0180); // runs past DOS's area into unmodelled memory
        std::_Exit(0);
      },
      testing::ExitedWithCode(216), "");
}

TEST(Memory, PortsAreLatches) {
  pas::Port(0x3D4) = 0x0A;
  EXPECT_EQ(pas::byte(pas::Port(0x3D4)), 0x0A);
  // the retrace bit toggles, so a wait for it ends
  int seen = 0;
  for (int i = 0; i < 4; ++i)
    seen |= (pas::Port(0x3DA) & 8) ? 1 : 2;
  EXPECT_EQ(seen, 3);
}

TEST(Interrupts, DosAndBiosServices) {
  dos::Registers r{};
  r.variant_1.AH = 0x30;
  dos::MsDos(r);
  EXPECT_EQ(r.variant_1.AL, 5);
  EXPECT_EQ(r.variant_1.AH, 0);
  r.variant_1.AH = 0x0F;
  dos::Intr(0x10, r);
  EXPECT_EQ(r.variant_1.AL, 3);
  EXPECT_EQ(r.variant_1.AH, 80);
  r.variant_0.AX = 0;
  dos::Intr(0x1A, r);
  pas::longint ticks = static_cast<pas::longint>(r.variant_0.CX) << 16 | r.variant_0.DX;
  EXPECT_NEAR(ticks, pas::MemL(0x40, 0x6C), 2);
  EXPECT_EXIT(
      {
        dos::Registers q{};
        q.variant_1.AH = 0x4B; // EXEC
        dos::MsDos(q);
      },
      testing::ExitedWithCode(1), "int \\$21 function \\$4B is not emulated");
}

// An interrupt procedure as roopc emits one: its pseudo-parameters are the frame's words.
void double_ax(pas::InterruptFrame &f) { f.AX = static_cast<pas::word>(f.AX * 2); }

TEST(Interrupts, AHookedUserVectorRunsTheProcedure) {
  void *old = nullptr;
  dos::GetIntVec(0x60, old);
  dos::SetIntVec(0x60, reinterpret_cast<void *>(&double_ax));
  void *now = nullptr;
  dos::GetIntVec(0x60, now);
  EXPECT_EQ(now, reinterpret_cast<void *>(&double_ax));
  EXPECT_EQ(pas::MemW(0, 0x60 * 4 + 2), pas::CSeg()); // the table holds its CSeg:ofs
  dos::Registers r{};
  r.variant_0.AX = 21;
  dos::Intr(0x60, r);
  EXPECT_EQ(r.variant_0.AX, 42);
  dos::SetIntVec(0x60, old);
  EXPECT_EXIT(
      {
        dos::Registers q{};
        dos::Intr(0x60, q);
      },
      testing::ExitedWithCode(1), "int \\$60");
  EXPECT_EXIT(dos::SetIntVec(0x09, reinterpret_cast<void *>(&double_ax)),
              testing::ExitedWithCode(1), "int \\$09 cannot be hooked");
}

// Ctrl-C: int $1B and $23 at the next safe point; without a hooked procedure TP's Halt(255).
int breaks = 0;
void count_break(pas::InterruptFrame &) { ++breaks; }

TEST(Interrupts, CtrlCReachesTheHookedVectorAtASafePoint) {
  EXPECT_EXIT(
      {
        pas::pc::init_break();
        dos::SetIntVec(0x23, reinterpret_cast<void *>(&count_break));
        std::raise(SIGINT);
        bool before = breaks == 0; // nothing happens until a safe point
        pas::pc::safe_point();
        std::_Exit(before && breaks == 1 ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
  EXPECT_EXIT(
      {
        pas::pc::init_break();
        std::raise(SIGINT);
        pas::pc::safe_point();
        std::_Exit(3);
      },
      testing::ExitedWithCode(255), "\\^C");
  // a second Ctrl-C before any safe point ends the program at once
  EXPECT_EXIT(
      {
        pas::pc::init_break();
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::_Exit(3);
      },
      testing::ExitedWithCode(255), "");
}

// The drives: a temporary tree with C: and D: mapped, and a file outside them both.
class Drives : public testing::Test {
protected:
  void SetUp() override {
    // one tree per process: ctest runs the cases of this fixture in parallel
    base = testing::TempDir() + "rt_drives_" + std::to_string(getpid());
    fs::remove_all(base);
    fs::create_directories(base + "/c/data/sub");
    fs::create_directories(base + "/d/tools");
    std::ofstream(base + "/c/data/points.txt") << "1 2 3\n";
    std::ofstream(base + "/c/data/Long File Name.text") << "long\n";
    std::ofstream(base + "/outside.txt") << "secret\n";
    char buf[4096];
    saved = getcwd(buf, sizeof buf) ? buf : "/";
    setenv("ROOPL_DRIVE_C", (base + "/c").c_str(), 1);
    setenv("ROOPL_DRIVE_D", (base + "/d").c_str(), 1);
    drives::reset_for_tests();
  }
  void TearDown() override {
    unsetenv("ROOPL_DRIVE_C");
    unsetenv("ROOPL_DRIVE_D");
    (void)!chdir(saved.c_str());
    drives::reset_for_tests();
    fs::remove_all(base);
  }
  std::string root() const { return fs::canonical(base + "/c").string(); }
  std::string base, saved;
};

TEST_F(Drives, NoDosPathLeavesTheMappedFolders) {
  const std::string c = root();
  auto inside = [&](const std::string &dos) {
    drives::Resolved r = drives::resolve(dos);
    EXPECT_EQ(r.host.compare(0, c.size(), c), 0) << dos << " -> " << r.host;
    return r;
  };
  EXPECT_EQ(inside("C:\\..\\..").host, c);
  EXPECT_EQ(inside("C:\\..\\..\\outside.txt").host, c + "/outside.txt");
  EXPECT_FALSE(inside("C:\\..\\..\\outside.txt").exists);
  EXPECT_EQ(inside("..\\..\\..\\..\\..\\..\\DATA\\POINTS.TXT").host, c + "/data/points.txt");
  // a folder that is not there is "path not found", whatever the .. before it
  EXPECT_EQ(drives::resolve("..\\..\\..\\..\\etc\\passwd").error, drives::kPathNotFound);
  EXPECT_EQ(inside("C:/../../../outside.txt").host, c + "/outside.txt");       // DOS's '/'
  EXPECT_EQ(inside("C:..\\..\\outside.txt").host, c + "/outside.txt");       // drive-relative
  EXPECT_EQ(inside("C:\\DATA\\..\\..\\..\\DATA\\POINTS.TXT").host, c + "/data/points.txt");
  std::string chain = "C:";
  for (int i = 0; i < 200; ++i)
    chain += "\\..";
  EXPECT_EQ(inside(chain + "\\DATA").host, c + "/data");
  // ChDir('\') and '..' at the root stay there
  EXPECT_EQ(drives::change_dir("\\"), 0);
  EXPECT_EQ(drives::get_dir(0), "C:\\");
  EXPECT_EQ(drives::change_dir(".."), 0);
  EXPECT_EQ(drives::get_dir(0), "C:\\");
  EXPECT_EQ(drives::change_dir("..\\..\\.."), 0);
  EXPECT_EQ(drives::get_dir(0), "C:\\");
  char buf[4096];
  EXPECT_EQ(std::string(getcwd(buf, sizeof buf)), c);
  // a drive no variable maps
  EXPECT_EQ(drives::resolve("E:\\X.TXT").error, drives::kPathNotFound);
  EXPECT_EQ(drives::change_dir("E:\\"), drives::kInvalidDrive);
}

TEST_F(Drives, EachDriveHasItsCurrentDirectory) {
  EXPECT_EQ(drives::change_dir("C:\\data"), 0);
  EXPECT_EQ(drives::get_dir(0), "C:\\DATA");
  EXPECT_EQ(drives::resolve("points.txt").host, root() + "/data/points.txt");
  EXPECT_EQ(drives::change_dir("D:\\TOOLS"), 0); // TP's ChDir changes the drive too
  EXPECT_EQ(drives::get_dir(0), "D:\\TOOLS");
  EXPECT_EQ(drives::get_dir(3), "C:\\DATA"); // C:'s own is kept
  EXPECT_EQ(drives::resolve("C:POINTS.TXT").host, root() + "/data/points.txt");
  EXPECT_EQ(drives::get_dir(5), "E:\\"); // TP's answer for a drive that is not there
  EXPECT_EQ(drives::expand("C:sub\\..\\x.txt"), "C:\\DATA\\X.TXT");
}

TEST_F(Drives, NamesAsDosShowsThem) {
  std::vector<drives::Found> found;
  ASSERT_EQ(drives::find("C:\\DATA\\*.*", 0x10, found), 0);
  std::vector<std::string> names;
  for (const auto &f : found)
    names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{".", "..", "LONGFI~1.TEX", "POINTS.TXT", "SUB"}));
  // the alias opens the file
  EXPECT_EQ(drives::resolve("C:\\DATA\\longfi~1.tex").host, root() + "/data/Long File Name.text");
  found.clear();
  EXPECT_EQ(drives::find("C:\\NODIR\\*.*", 0, found), drives::kPathNotFound);
  unsigned long long free = 0, total = 0;
  EXPECT_TRUE(drives::disk_space(3, free, total));
  EXPECT_GT(total, 0u);
  EXPECT_FALSE(drives::disk_space(5, free, total));
}

} // namespace
