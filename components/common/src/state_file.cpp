#include "vtol/common/state_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vtol {

namespace {
constexpr std::size_t kPageBytes = 4096;

std::runtime_error failure(const std::string& what, const std::string& path) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}
}  // namespace

StateFile::StateFile(std::string path) : path_(std::move(path)) { reopen(); }

StateFile::~StateFile() {
  if (fd_ >= 0) ::close(fd_);
}

void StateFile::reopen() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw failure("open", path_);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw failure("stat", path_);
  written_bytes_ = static_cast<std::size_t>(st.st_size);
}

void StateFile::write(const std::string& text) {
  const std::size_t length = std::max(text.size(), written_bytes_);
  if (length > kPageBytes) {
    // Beyond one page a kill could leave half a version: replace the file whole.
    const std::string temporary = path_ + ".tmp";
    {
      std::ofstream out(temporary, std::ios::trunc);
      out << text;
      if (!out) throw std::runtime_error("cannot write " + temporary);
    }
    std::error_code error;
    std::filesystem::rename(temporary, path_, error);
    if (error) throw std::runtime_error("cannot replace " + path_ + ": " + error.message());
    reopen();
    return;
  }
  std::string padded = text;
  padded.resize(length, ' ');  // blanks after the last line: the same YAML
  const ssize_t n = ::pwrite(fd_, padded.data(), padded.size(), 0);
  if (n != static_cast<ssize_t>(padded.size())) throw failure("write", path_);
  written_bytes_ = length;
}

}  // namespace vtol
