// The file layer under Write/Read and the file procedures (internal header): TP's I/O error
// codes and InOutRes, the C stream of a file, TP's view of a text file's characters, opening
// files by their Pascal names.
#pragma once

#include <roopl/rt/text.hpp>

#include <cstdio>
#include <string>

namespace pas::detail {

// TP's I/O error codes.
inline constexpr int FileNotFound = 2;
inline constexpr int PathNotFound = 3;
inline constexpr int AccessDenied = 5;
inline constexpr int FileNotAssigned = 102;
inline constexpr int DiskReadError = 100;
inline constexpr int DiskWriteError = 101;
inline constexpr int FileNotOpen = 103;
inline constexpr int NotOpenForInput = 104;
inline constexpr int NotOpenForOutput = 105;
inline constexpr int InvalidNumericFormat = 106;

inline constexpr int CtrlZ = 26;

/// TP's InOutRes (the pending I/O error) and recording an error (the first one stays).
int &in_out_res();
void fail(int code);

/// The C stream behind a file (stdin/stdout for the standard files).
std::FILE *stream(FileRec &f);
/// The next character of a text file as TP would see it (a bare LF shows as CR LF, Ctrl-Z
/// ends the file), without consuming it; EOF at the end.
int peek(FileRec &f);
/// Consumes and returns the next character (see peek).
int next(FileRec &f);
/// Blank, tab or line end: what Read skips before a number.
bool blank(int c);
/// Writes bytes to a file (through Crt's console for the standard output when Crt is used).
void write_raw(IOArg &f, const char *p, std::size_t n);

/// TP's error code for the current errno.
int errno_code();
/// The host path for a Pascal file name (see fileio.cpp).
std::string host_path(const char *name);
/// The name a file's operations use: the assigned one, or the Name field of TP's view when
/// the program has written another name there through FileRec/TextRec.
std::string file_name(const FileRec &f);
/// TP's view of the file's Name field (TextRec's or FileRec's), and setting it from a name
/// (at most 79 characters and a #0, as TP's Assign stores it).
Array<Char, 0, 79> &view_name(FileRec &f);
const Array<Char, 0, 79> &view_name(const FileRec &f);
void set_view_name(FileRec &f, const char *name);
/// The record size of a typed or untyped file: a typed file's component size, an untyped
/// file's RecSize field (which Reset/Rewrite set and a program may change).
long long record_size(const FileRec &f);
void close_stream(FileRec &f);
/// Opens f (assigned, closed or reopened) with a C mode string.
void open(IOArg &a, const char *mode, FileRec::Mode m);
/// A typed file's Read/Write move whole components; stops the program on a size mismatch.
void check_component(const FileRec &f, std::size_t n);
/// stdio wants a seek when a typed file switches between reading and writing.
void switch_direction(FileRec &f, std::uint8_t op);

} // namespace pas::detail
