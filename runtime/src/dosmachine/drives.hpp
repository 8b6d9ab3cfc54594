// Drives and DOS paths (internal to the runtime): every file name a program gives (Assign,
// ChDir, MkDir, RmDir, Erase, Rename, FindFirst, FExpand, Exec, the DOS services) goes through
// resolve(), which turns a DOS path into a host path that cannot leave the drive's folder.
//
// A drive letter is a host folder: ROOPL_DRIVE_X=DIR for drive X:, and drive C: is by default
// the folder the program started in. `C:\` is that folder; `..` stops at it; each drive has
// its current directory and one drive is current (GetDir(0) is 'C:\DATA' after
// ChDir('C:\DATA')). A name without a drive is on the current drive; only a name that starts
// with '/' and has no '\' is a host (Unix) path, taken as it is. Names are matched as DOS did:
// without regard to case, and a host name that is no DOS name (longer than 8.3, several dots,
// a blank, a leading dot) is seen under a short alias NAME~1.EXT, by which it can be opened.
// FindFirst lists the DOS names, upper case. docs/dos.md is the users' description.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <vector>

namespace pas::pc::drives {

// DOS error codes.
inline constexpr int kFileNotFound = 2, kPathNotFound = 3, kAccessDenied = 5,
                     kInvalidDrive = 15, kCurrentDirectory = 16, kNoMoreFiles = 18;

struct Resolved {
  int error = 0;       // 0, or kPathNotFound (a folder of the path is missing, or the drive
                       // is not mapped)
  std::string host;    // the host path
  std::string dos;     // the DOS path: "C:\DATA\POINTS.TXT" (empty for a host path)
  int drive = -1;      // 0 = A:, -1 for a host path
  bool exists = false; // the last component exists
  enum class Device { None, Nul, Con, Prn } device = Device::None;
};

/// A file name as the program spelled it.
Resolved resolve(std::string_view name);

/// The current drive (0 = A:) and directory.
int current_drive();
bool mapped(int drive);
std::string root(int drive);
/// 'C:\DATA' (or 'X:\' for a drive that is not mapped, as TP's GetDir gives); drive 0 is the
/// current drive, 1 = A:; a host path if the program changed to one.
std::string get_dir(int drive);
/// ChDir: 0, or the DOS error (3, 15).
int change_dir(std::string_view path);
/// Selects the current drive (0 = A:); false when it is not mapped.
bool select_drive(int drive);

/// FExpand: the full DOS path, upper case ('C:\DATA\X.TXT'); a host path stays one.
std::string expand(std::string_view path);

/// One directory entry as DOS shows it.
struct Entry {
  std::string dos;  // the 8.3 name, upper case ("." and ".." too)
  std::string host; // the host name
  struct stat st;
};
/// The entries of a host folder, with DOS names (`dots`: begin with "." and "..").
std::vector<Entry> list(const std::string &host_dir, bool dots);
/// DOS's attributes of a host file.
std::uint8_t attributes(const std::string &host_path, const struct stat &st);
/// DOS's matching of a file name against a pattern with * and ? (each of name and extension
/// filled out to 8 and 3 characters, as in a file control block).
bool matches(std::string_view pattern, std::string_view dos_name);

/// FindFirst's entries: pattern is a DOS or host path whose last part may hold wildcards.
struct Found {
  std::string name;
  std::uint8_t attr;
  std::int32_t time; // DOS's packed date and time
  std::int32_t size;
};
/// 0 and the entries (in the folder's order), or a DOS error: 3 (no such folder), 18 (none).
int find(std::string_view pattern, std::uint8_t attr, std::vector<Found> &out);

/// DOS's packed date and time of a host time.
std::int32_t dos_time(long long when);

/// Bytes free and in all of a drive's folder (0 = current, 1 = A:); false when not mapped.
bool disk_space(int drive, unsigned long long &free, unsigned long long &total);

/// Tests: forget the drives, so that the next use reads ROOPL_DRIVE_* and the current folder
/// again.
void reset_for_tests();

} // namespace pas::pc::drives
