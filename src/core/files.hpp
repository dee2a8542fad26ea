#pragma once
// Output files are written whole or not at all: content goes to a temporary file beside the
// target and is renamed into place, so an interrupted run never leaves a half-written file.
#include <cstdio>
#include <filesystem>
#include <string>

namespace pcavr {

// Writes `content` to `path` atomically; throws RuntimeError naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// The same for a file several processes may write at once with identical content (e.g. a
// study's study.yaml): the temporary file is unique to this process, and an existing file with
// this content is left as it is.
void write_shared_file_atomic(const std::filesystem::path& path, const std::string& content);

// A file written piece by piece, whole or not at all: the pieces go to PATH.partial, commit()
// renames it into place; destroyed without commit() (an exception, a failed run) the partial
// file is removed. For outputs too large to build in memory first (a long run's trajectory).
class AtomicFileStream {
 public:
  explicit AtomicFileStream(std::filesystem::path path);  // throws RuntimeError naming the path
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;
  ~AtomicFileStream();
  void write(const std::string& piece);  // throws RuntimeError naming the path
  void commit();                         // closes and moves into place; throws RuntimeError
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_, tmp_;
  std::FILE* f_ = nullptr;
};

// Reads a whole text file; throws InputError naming the path if it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// Creates an output directory (and parents); throws InputError if it exists as a file.
void make_output_dir(const std::filesystem::path& dir);

// Root of the shipped models/, scenes/ and config/ (compiled in; PCAVR_ROOT overrides).
std::filesystem::path source_root();

// Resolves a user path: as given if it exists, else relative to source_root() if that exists,
// else as given (so the caller's error names the user's path).
std::filesystem::path resolve_data_path(const std::filesystem::path& p);

}  // namespace pcavr
