#include "core/files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace pcavr {

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  AtomicFileStream out(path);
  out.write(content);
  out.commit();
}

AtomicFileStream::AtomicFileStream(std::filesystem::path path) : path_(std::move(path)), tmp_(path_) {
  tmp_ += ".partial";
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw RuntimeError(path_.string() + ": cannot open for writing");
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
}

AtomicFileStream::~AtomicFileStream() {
  if (!f_) return;
  std::fclose(f_);
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFileStream::write(const std::string& piece) {
  if (!f_) throw RuntimeError(path_.string() + ": written after it was committed");
  if (std::fwrite(piece.data(), 1, piece.size(), f_) != piece.size()) throw RuntimeError(path_.string() + ": write failed");
}

void AtomicFileStream::commit() {
  if (!f_) throw RuntimeError(path_.string() + ": committed twice");
  const bool ok = std::fflush(f_) == 0;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp_, ec);
    throw RuntimeError(path_.string() + ": write failed");
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw RuntimeError(path_.string() + ": cannot move into place: " + ec.message());
  }
}

void write_shared_file_atomic(const std::filesystem::path& path, const std::string& content) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {
      if (read_text_file(path) == content) return;
    } catch (const InputError&) {
    }
  }
  // A temporary name of our own, so that concurrent writers never share one.
  std::filesystem::path tmp = path;
  tmp += ".";
  tmp += std::to_string(::getpid());
  tmp += ".tmp";
  write_file_atomic(tmp, content);
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeError(path.string() + ": cannot move into place: " + ec.message());
  }
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": file not found or unreadable");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void make_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": exists and is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory: " + ec.message());
}

std::filesystem::path source_root() {
  if (const char* env = std::getenv("PCAVR_ROOT"); env && *env) return env;
  return PCAVR_SOURCE_ROOT;
}

std::filesystem::path resolve_data_path(const std::filesystem::path& p) {
  std::error_code ec;
  if (p.is_absolute() || std::filesystem::exists(p, ec)) return p;
  auto candidate = source_root() / p;
  if (std::filesystem::exists(candidate, ec)) return candidate;
  return p;
}

}  // namespace pcavr
