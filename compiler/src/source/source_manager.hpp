// The SourceManager owns every file roopc reads (the main source, units, include files) as raw
// bytes and answers where a SourceLoc is: file name, line, column, the text of its line.
//
// DOS sources are handled here once so no later phase has to care: the buffer a phase sees ends
// at the first Ctrl-Z (Turbo Pascal's end-of-file mark), and line breaks may be CRLF, LF or a
// lone CR. Bytes above 127 (code page 437) are kept unchanged in the buffer; the diagnostic
// renderer converts them to UTF-8 when it prints a source line (see Cp437ToUtf8).
#pragma once

#include "source/source_loc.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roopc {

class SourceManager {
public:
  // Reads a file from disk. Returns nullopt (and leaves `error` describing why) when the file
  // cannot be read.
  std::optional<FileId> AddFile(const std::string &path, std::string *error = nullptr);
  // Adds an in-memory buffer under a display name (tests, generated code).
  FileId AddBuffer(std::string name, std::string bytes);

  // The text the lexer reads: the file's bytes up to (not including) the first Ctrl-Z.
  // Inline: every token's spelling is a view of it.
  std::string_view Text(FileId file) const {
    if (file >= files_.size())
      return {};
    const File &f = *files_[file];
    return std::string_view(f.data, f.text_size);
  }
  // The name the file was added under (the path as given).
  const std::string &Name(FileId file) const;
  // The name generated code gives the file (`#line`): set by the driver to a path that does
  // not depend on where the tree sits (relative to the working folder, or to the built-in
  // unit folder), so the C++ of the same sources is byte-identical anywhere. Defaults to Name.
  const std::string &DisplayName(FileId file) const;
  void SetDisplayName(FileId file, std::string name);
  std::size_t FileCount() const { return files_.size(); }

  // Finds a file already added under this exact path.
  std::optional<FileId> FindByName(std::string_view name) const;

  LineCol GetLineCol(SourceLoc loc) const;
  // The whole line containing loc, without its line break.
  std::string_view GetLineText(SourceLoc loc) const;
  // The text of 1-based line `line` of file, without its line break (empty if out of range).
  std::string_view GetLine(FileId file, std::uint32_t line) const;
  std::uint32_t LineCount(FileId file) const;

private:
  struct File {
    File() = default;
    File(const File &) = delete;
    File &operator=(const File &) = delete;
    ~File();
    std::string name;
    std::string display_name; // empty: name
    // The bytes: `owned`, or a read-only mapping of the file (a large file is mapped, not
    // copied: reading 1.3 MB cost a twentieth of a translation in faults and copying).
    std::string owned;
    const char *data = nullptr;
    std::size_t size = 0;
    void *mapping = nullptr;
    std::size_t mapping_size = 0;
    std::size_t text_size = 0;              // bytes before the first Ctrl-Z
    std::vector<std::uint32_t> line_starts; // offset of the first byte of each line
    // The line (0-based) GetLineCol found last: the emitter asks about locations in source
    // order, so the next answer is usually this line or the one after (a cache, not state
    // anyone can observe; a SourceManager is used by one thread).
    mutable std::uint32_t last_line = 0;
  };
  static void IndexLines(File &file);
  FileId Add(std::unique_ptr<File> file); // cuts at Ctrl-Z, indexes the lines
  const File *Lookup(FileId file) const;

  std::vector<std::unique_ptr<File>> files_;
};

// Converts code page 437 bytes (as found in DOS sources) to UTF-8 for display. ASCII passes
// through unchanged, control characters included.
std::string Cp437ToUtf8(std::string_view bytes);
// The same for showing a source line on a terminal: control bytes other than tab become the
// glyphs DOS showed for them (so a stray ESC cannot drive the terminal); NUL becomes a blank.
// Every byte stays one character wide.
std::string Cp437ToDisplay(std::string_view bytes);

} // namespace roopc
