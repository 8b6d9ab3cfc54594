// ChDir, MkDir, RmDir, GetDir, FileMode, on the DOS machine's drives (dosmachine/drives.hpp).
#include "dosmachine/drives.hpp"
#include "state.hpp"

#include <roopl/rt/dirs.hpp>

#include <cerrno>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace pas {

namespace {
std::string text(StrArg s) {
  std::string r;
  for (int i = 0; i < s.size(); ++i)
    r.push_back(static_cast<char>(s[i]));
  return r;
}

/// Records a DOS error code (the first one stays) and raises it under {$I+}.
void report(int code, DirCheck c) {
  if (code == 0)
    return;
  auto &res = detail::system_state().in_out_res;
  if (res == 0)
    res = code;
  if (c.check) {
    int r = res;
    res = 0;
    RunError(r, c.loc);
  }
}

void finish(int rc, DirCheck c) {
  if (rc == 0)
    return;
  int code = errno == ENOENT ? 3 : 5; // path not found, access denied
  auto &res = detail::system_state().in_out_res;
  if (res == 0)
    res = code;
  if (c.check) {
    int r = res;
    res = 0;
    RunError(r, c.loc);
  }
}
bool pending(DirCheck c) {
  auto &res = detail::system_state().in_out_res;
  if (res == 0)
    return false;
  if (c.check) {
    int r = res;
    res = 0;
    RunError(r, c.loc);
  }
  return true;
}
} // namespace

void ChDir(StrArg dir, DirCheck c) {
  if (!pending(c))
    report(pc::drives::change_dir(text(dir)), c);
}

void MkDir(StrArg dir, DirCheck c) {
  if (pending(c))
    return;
  pc::drives::Resolved r = pc::drives::resolve(text(dir));
  if (r.error)
    report(r.error, c);
  else
    finish(::mkdir(r.host.c_str(), 0777), c);
}

void RmDir(StrArg dir, DirCheck c) {
  if (pending(c))
    return;
  pc::drives::Resolved r = pc::drives::resolve(text(dir));
  if (r.error)
    report(r.error, c);
  else if (r.exists && r.host == pc::drives::resolve(".").host)
    report(pc::drives::kCurrentDirectory, c); // DOS refuses to remove the current directory
  else
    finish(::rmdir(r.host.c_str()), c);
}

void GetDir(long long drive, string &s) {
  std::string d = pc::drives::get_dir(static_cast<int>(drive));
  s = string(StrArg(reinterpret_cast<const Char *>(d.data()),
                    static_cast<int>(d.size() > 255 ? 255 : d.size())));
}

byte &FileMode() { return detail::system_state().file_mode; }

} // namespace pas
