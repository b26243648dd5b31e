// A component's state kept across a restart of its process (a file in the run's state/
// directory, deploy/component.sh), rewritten as often as every control step. The file stays
// open and each version is one write at offset 0, padded with blanks to the longest one
// before it: a write of at most a page at a page boundary either happens whole or not at
// all when the process is killed (the kernel checks for the fatal signal between pages), so
// a reader finds the previous version or the new one. Replacing the file instead (a
// temporary renamed over it) cost ~75 us per version on this machine's ext4, 1.5 us this
// way. A longer text falls back to the temporary and the rename.
#pragma once

#include <cstddef>
#include <string>

namespace vtol {

class StateFile {
 public:
  // Creates or opens `path`; std::runtime_error naming the file when it cannot.
  explicit StateFile(std::string path);
  ~StateFile();
  StateFile(const StateFile&) = delete;
  StateFile& operator=(const StateFile&) = delete;

  // Replaces the content with `text`; std::runtime_error naming the file when it cannot.
  void write(const std::string& text);
  const std::string& path() const { return path_; }

 private:
  void reopen();

  std::string path_;
  int fd_ = -1;
  std::size_t written_bytes_ = 0;  // the file's length: the longest version so far
};

}  // namespace vtol
