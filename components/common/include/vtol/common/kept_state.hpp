// The state a component keeps for its next process, one shape for the controller, the
// allocator and the identifier: read back at construction when the run's file exists,
// handed over once at the first step when it is of this run, rewritten after that
// (StateFile). `State` has the plant time it was kept at, `time_s`.
#pragma once

#include <filesystem>
#include <system_error>
#include <optional>
#include <string>
#include <utility>

#include "vtol/common/config.hpp"
#include "vtol/common/errors.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/state_file.hpp"

namespace vtol {

template <typename State>
class KeptState {
 public:
  // An empty path keeps nothing. parse(const ConfigNode&) -> State (ConfigError on a bad
  // file). An empty file is a process killed before its first version: nothing kept. A file
  // that does not parse is not worth a component that cannot start (every restart would
  // die on it): the error is logged at the first step and the component starts without it.
  template <typename Parse>
  KeptState(std::string path, Parse&& parse) : path_(std::move(path)) {
    if (path_.empty()) return;
    std::error_code error;
    if (std::filesystem::file_size(path_, error) > 0 && !error) {
      try {
        restarted_from_ = parse(ConfigNode::load_file(path_));
      } catch (const ConfigError& e) {
        unreadable_ = e.what();
      }
    }
    file_.emplace(path_);
  }

  // At the first step, at plant time `time_s`: what the previous process kept, once. Nothing
  // when there was none, when it did not parse, or when it is of a later plant time (an
  // earlier run's file); the last two are logged with what the component does `instead`.
  std::optional<State> take(double time_s, const Log& log, const std::string& instead) {
    std::optional<State> state = std::move(restarted_from_);
    restarted_from_.reset();
    if (!unreadable_.empty()) {
      log.error("kept state unreadable, " + unreadable_ + "; " + instead);
      unreadable_.clear();
    }
    if (state && state->time_s > time_s) {
      log.warn(path_ + " is of t=" + std::to_string(state->time_s) + " s, after this first step at " + std::to_string(time_s) +
               " s: an earlier run's; " + instead);
      return std::nullopt;
    }
    return state;
  }

  bool enabled() const { return file_.has_value(); }
  void write(const std::string& text) {
    if (file_) file_->write(text);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::optional<StateFile> file_;
  std::optional<State> restarted_from_;
  std::string unreadable_;  // the parse error of the file found at construction
};

}  // namespace vtol
