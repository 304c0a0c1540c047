// Sweep scheduling that settles each distinct settled state once: a case whose settle key
// (app/settle_key.h) has no cache entry yet starts alone for that key, and the other cases of
// the key wait until it has finished (and cached its state); cases of other keys run meanwhile.
// With the settle cache off, nothing waits. The scene each case was read as is kept for the case
// to run from, until it ends.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

#include "app/run_command.h"
#include "app/sweep_plan.h"

namespace occsim::app {

class SettleGroups {
 public:
  explicit SettleGroups(std::string scene_path) : scene_path_(std::move(scene_path)) {}
  // Returns true if case `index` may start now; if it will settle, its key is settling until
  // finished(index).
  bool may_start(const SweepCase& c, std::size_t index);
  // Records that case `index` ended.
  void finished(std::size_t index);
  // Returns the scene of case `index` with its settle key, as may_start read it (null with the
  // settle cache off, or for a case whose scene cannot be read: it fails on its own).
  const ReadScene* read(std::size_t index) const;

 private:
  // Returns the case's settle key ("" when it does not settle, cannot be read or there is no
  // cache), computed once.
  const std::string& key_of(const SweepCase& c, std::size_t index);

  std::string scene_path_;
  std::map<std::size_t, std::string> keys_;
  std::map<std::size_t, ReadScene> read_;        // the cases keys_ holds whose scene was read
  std::map<std::size_t, std::string> settling_;  // running case -> the key it is settling
};

}  // namespace occsim::app
