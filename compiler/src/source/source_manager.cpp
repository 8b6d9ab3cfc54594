// The SourceManager: reads (or, when large, maps) files as bytes, cuts them at Ctrl-Z, indexes line starts (CRLF, LF
// and lone CR all end a line) and maps byte offsets to 1-based line and column.
#include "source/source_manager.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace roopc {

namespace {

// Files from this size on are mapped rather than read (below it a read costs no more).
constexpr std::size_t kMapFrom = 64 * 1024;

} // namespace

SourceManager::File::~File() {
  if (mapping != nullptr)
    munmap(mapping, mapping_size);
}

std::optional<FileId> SourceManager::AddFile(const std::string &path, std::string *error) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (error != nullptr)
      *error = std::strerror(errno);
    return std::nullopt;
  }
  auto file = std::make_unique<File>();
  file->name = path;
  struct stat st {};
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::size_t>(st.st_size) >= kMapFrom) {
    // The page cache's pages themselves, mapped in one call (MAP_POPULATE: no fault each).
    const auto size = static_cast<std::size_t>(st.st_size);
    void *m = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (m != MAP_FAILED) {
      file->mapping = m;
      file->mapping_size = size;
      file->data = static_cast<const char *>(m);
      file->size = size;
      close(fd);
      return Add(std::move(file));
    }
  }
  // Small files, pipes, and what cannot be mapped: read, in chunks of the size there is.
  std::string &bytes = file->owned;
  if (S_ISREG(st.st_mode) && st.st_size > 0)
    bytes.reserve(static_cast<std::size_t>(st.st_size));
  char chunk[65536];
  while (true) {
    const ssize_t n = read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0) {
      if (error != nullptr)
        *error = std::strerror(errno);
      close(fd);
      return std::nullopt;
    }
    if (n == 0)
      break;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  close(fd);
  file->data = bytes.data();
  file->size = bytes.size();
  return Add(std::move(file));
}

FileId SourceManager::AddBuffer(std::string name, std::string bytes) {
  auto file = std::make_unique<File>();
  file->name = std::move(name);
  file->owned = std::move(bytes);
  file->data = file->owned.data();
  file->size = file->owned.size();
  return Add(std::move(file));
}

FileId SourceManager::Add(std::unique_ptr<File> file) {
  // A file offset must fit a SourceLoc's 32 bits; larger files are cut (and will fail to
  // parse at the cut, which is a diagnostic, not a crash).
  file->size = std::min<std::size_t>(file->size, UINT32_MAX - 1);
  const void *ctrl_z = std::memchr(file->data, '\x1A', file->size);
  file->text_size = ctrl_z == nullptr
                        ? file->size
                        : static_cast<std::size_t>(static_cast<const char *>(ctrl_z) - file->data);
  IndexLines(*file);
  files_.push_back(std::move(file));
  return static_cast<FileId>(files_.size() - 1);
}

void SourceManager::IndexLines(File &file) {
  file.line_starts.reserve(file.text_size / 16 + 2); // about 20 bytes a line in Pascal
  file.line_starts.push_back(0);
  const char *b = file.data;
  const char *text = b;
  if (std::memchr(text, '\r', file.text_size) == nullptr) {
    // LF only (the usual case): memchr finds each line end.
    for (const char *p = text, *end = text + file.text_size;
         (p = static_cast<const char *>(std::memchr(p, '\n', end - p))) != nullptr;)
      file.line_starts.push_back(static_cast<std::uint32_t>(++p - text));
    return;
  }
  for (std::size_t i = 0; i < file.text_size; ++i) {
    if (b[i] == '\r') {
      if (i + 1 < file.text_size && b[i + 1] == '\n')
        ++i;
      file.line_starts.push_back(static_cast<std::uint32_t>(i + 1));
    } else if (b[i] == '\n') {
      file.line_starts.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
}

const SourceManager::File *SourceManager::Lookup(FileId file) const {
  return file < files_.size() ? files_[file].get() : nullptr;
}

const std::string &SourceManager::Name(FileId file) const {
  static const std::string kUnknown = "<unknown>";
  const File *f = Lookup(file);
  return f == nullptr ? kUnknown : f->name;
}

const std::string &SourceManager::DisplayName(FileId file) const {
  const File *f = Lookup(file);
  if (f != nullptr && !f->display_name.empty())
    return f->display_name;
  return Name(file);
}

void SourceManager::SetDisplayName(FileId file, std::string name) {
  if (file < files_.size())
    files_[file]->display_name = std::move(name);
}

std::optional<FileId> SourceManager::FindByName(std::string_view name) const {
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (files_[i]->name == name)
      return static_cast<FileId>(i);
  return std::nullopt;
}

LineCol SourceManager::GetLineCol(SourceLoc loc) const {
  const File *f = Lookup(loc.file);
  if (f == nullptr)
    return {};
  const std::uint32_t offset = std::min<std::uint32_t>(loc.offset, f->text_size);
  const std::vector<std::uint32_t> &starts = f->line_starts;
  auto contains = [&](std::uint32_t i) { // line i (0-based) holds offset
    return starts[i] <= offset && (i + 1 == starts.size() || offset < starts[i + 1]);
  };
  std::uint32_t line = f->last_line; // 0-based
  if (!contains(line)) {
    if (line + 1 < starts.size() && contains(line + 1)) {
      ++line;
    } else {
      auto it = std::upper_bound(starts.begin(), starts.end(), offset);
      line = static_cast<std::uint32_t>(it - starts.begin()) - 1;
    }
    f->last_line = line;
  }
  return {line + 1, offset - starts[line] + 1};
}

std::string_view SourceManager::GetLine(FileId file, std::uint32_t line) const {
  const File *f = Lookup(file);
  if (f == nullptr || line == 0 || line > f->line_starts.size())
    return {};
  std::size_t begin = f->line_starts[line - 1];
  std::size_t end = begin;
  while (end < f->text_size && f->data[end] != '\r' && f->data[end] != '\n')
    ++end;
  return std::string_view(f->data + begin, end - begin);
}

std::string_view SourceManager::GetLineText(SourceLoc loc) const {
  return GetLine(loc.file, GetLineCol(loc).line);
}

std::uint32_t SourceManager::LineCount(FileId file) const {
  const File *f = Lookup(file);
  return f == nullptr ? 0 : static_cast<std::uint32_t>(f->line_starts.size());
}

} // namespace roopc
