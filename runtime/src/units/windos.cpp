// The WinDos unit: the Dos unit's C++ (dos.cpp) behind TP 7's WinDos names and PChar
// arguments. WinDos keeps its own DosError; calling the Dos unit's routines here leaves the
// Dos unit's DosError as the program last saw it.
#include <roopl/units/windos.hpp>

#include <roopl/rt/dirs.hpp>
#include <roopl/rt/loc.hpp>
#include <roopl/rt/pchar.hpp>
#include <roopl/units/dos.hpp>

#include "../state.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

namespace windos {

pas::integer DosError = 0;

namespace {

std::string text(const pas::Char *p) {
  return p ? std::string(reinterpret_cast<const char *>(p)) : std::string();
}

pas::string pstr(const std::string &s) {
  return pas::string(pas::StrArg(reinterpret_cast<const pas::Char *>(s.data()),
                                 static_cast<int>(s.size() > 255 ? 255 : s.size())));
}

/// Copies at most `max` characters of `s` to `dest` and a #0 (nothing for a nil dest).
void store(pas::PChar dest, const std::string &s, std::size_t max) {
  if (!dest)
    return;
  const std::size_t n = s.size() < max ? s.size() : max;
  std::memcpy(dest, s.data(), n);
  dest[n] = 0;
}

template <int N> std::string text(const pas::String<N> &s) {
  return std::string(reinterpret_cast<const char *>(s.chars()),
                     static_cast<std::size_t>(s.length()));
}

/// Runs a Dos unit routine for WinDos: its DosError becomes WinDos's, the Dos unit's stays.
template <class F> void via_dos(F f) {
  const pas::integer saved = dos::DosError;
  f();
  DosError = dos::DosError;
  dos::DosError = saved;
}

/// A System directory routine (ChDir, MkDir, RmDir) reporting in DosError: its I/O error,
/// taken without disturbing an error the program has pending for IOResult.
template <class F> void dir_call(F f) {
  int &res = pas::detail::system_state().in_out_res;
  const int pending = res;
  res = 0;
  f();
  DosError = static_cast<pas::integer>(res);
  res = pending;
}

void to_windos(const dos::SearchRec &s, TSearchRec &f) {
  f.Fill = s.Fill;
  f.Attr = s.Attr;
  f.Time = s.Time;
  f.Size = s.Size;
  store(f.Name.e, text(s.Name), 12);
}

} // namespace

pas::word DosVersion() { return dos::DosVersion(); }
void GetDate(pas::word &Year, pas::word &Month, pas::word &Day, pas::word &DayOfWeek) {
  dos::GetDate(Year, Month, Day, DayOfWeek);
}
void SetDate(pas::word Year, pas::word Month, pas::word Day) { dos::SetDate(Year, Month, Day); }
void GetTime(pas::word &Hour, pas::word &Minute, pas::word &Second, pas::word &Sec100) {
  dos::GetTime(Hour, Minute, Second, Sec100);
}
void SetTime(pas::word Hour, pas::word Minute, pas::word Second, pas::word Sec100) {
  dos::SetTime(Hour, Minute, Second, Sec100);
}
void GetCBreak(bool &Break) { dos::GetCBreak(Break); }
void SetCBreak(bool Break) { dos::SetCBreak(Break); }
void GetVerify(bool &Verify) { dos::GetVerify(Verify); }
void SetVerify(bool Verify) { dos::SetVerify(Verify); }
pas::longint DiskFree(pas::byte Drive) { return dos::DiskFree(Drive); }
pas::longint DiskSize(pas::byte Drive) { return dos::DiskSize(Drive); }

void GetFAttr(pas::Untyped F, pas::word &Attr) { via_dos([&] { dos::GetFAttr(F, Attr); }); }
void SetFAttr(pas::Untyped F, pas::word Attr) { via_dos([&] { dos::SetFAttr(F, Attr); }); }
void GetFTime(pas::Untyped F, pas::longint &Time) { via_dos([&] { dos::GetFTime(F, Time); }); }
void SetFTime(pas::Untyped F, pas::longint Time) { via_dos([&] { dos::SetFTime(F, Time); }); }

void FindFirst(pas::PChar Path, pas::word Attr, TSearchRec &F) {
  dos::SearchRec s{};
  via_dos([&] { dos::FindFirst(pstr(text(Path)), Attr, s); });
  to_windos(s, F);
}

void FindNext(TSearchRec &F) {
  dos::SearchRec s{};
  s.Fill = F.Fill; // the search in progress
  via_dos([&] { dos::FindNext(s); });
  to_windos(s, F);
}

void UnpackTime(pas::longint P, TDateTime &T) {
  dos::DateTime d{};
  dos::UnpackTime(P, d);
  T = TDateTime{d.Year, d.Month, d.Day, d.Hour, d.Min, d.Sec};
}

void PackTime(const TDateTime &T, pas::longint &P) {
  dos::PackTime(dos::DateTime{T.Year, T.Month, T.Day, T.Hour, T.Min, T.Sec}, P);
}

pas::PChar FileSearch(pas::PChar Dest, pas::PChar Name, pas::PChar List) {
  store(Dest, text(dos::FSearch(pstr(text(Name)), pstr(text(List)))), fsPathName);
  return Dest;
}

pas::PChar FileExpand(pas::PChar Dest, pas::PChar Name) {
  store(Dest, text(dos::FExpand(pstr(text(Name)))), fsPathName);
  return Dest;
}

pas::word FileSplit(pas::PChar Path, pas::PChar Dir, pas::PChar Name, pas::PChar Ext) {
  const std::string p = text(Path);
  const auto slash = p.find_last_of("\\/:");
  const std::string dir = slash == std::string::npos ? "" : p.substr(0, slash + 1);
  const std::string rest = slash == std::string::npos ? p : p.substr(slash + 1);
  const auto dot = rest.rfind('.');
  const std::string name = dot == std::string::npos ? rest : rest.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : rest.substr(dot);
  store(Dir, dir, fsDirectory);
  store(Name, name, fsFileName);
  store(Ext, ext, fsExtension);
  pas::word flags = 0;
  if (!dir.empty())
    flags |= fcDirectory;
  if (!name.empty())
    flags |= fcFileName;
  if (!ext.empty())
    flags |= fcExtension;
  if (rest.find_first_of("*?") != std::string::npos)
    flags |= fcWildcards;
  return flags;
}

pas::PChar GetCurDir(pas::PChar Dir, pas::byte Drive) {
  pas::string s;
  pas::GetDir(Drive, s);
  store(Dir, text(s), fsDirectory);
  DosError = 0;
  return Dir;
}

void SetCurDir(pas::PChar Dir) { dir_call([&] { pas::ChDir(pas::ZStr(Dir), pas::NoDirCheck()); }); }
void CreateDir(pas::PChar Dir) { dir_call([&] { pas::MkDir(pas::ZStr(Dir), pas::NoDirCheck()); }); }
void RemoveDir(pas::PChar Dir) { dir_call([&] { pas::RmDir(pas::ZStr(Dir), pas::NoDirCheck()); }); }

pas::integer GetArgCount() { return static_cast<pas::integer>(pas::ParamCount()); }

pas::PChar GetArgStr(pas::PChar Dest, pas::integer Index, pas::word MaxLen) {
  store(Dest, text(pas::ParamStr(Index)), MaxLen);
  return Dest;
}

pas::PChar GetEnvVar(pas::PChar VarName) {
  // a pointer into the environment itself, as TP's, or nil when the variable is not set
  return reinterpret_cast<pas::PChar>(std::getenv(text(VarName).c_str()));
}

} // namespace windos
