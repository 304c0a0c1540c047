// Sweep scheduling that settles each distinct settled state once: a case whose settle key
// (app/settle_key.h) has no cache entry yet starts alone for that key, and the other cases of
// the key wait until it has finished (and cached its state); cases of other keys run meanwhile.
// With the settle cache off, nothing waits.
#pragma once

#include <cstddef>
#include <map>
#include <string>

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

 private:
  // Returns the case's settle key ("" when it does not settle, cannot be read or there is no
  // cache), computed once.
  const std::string& key_of(const SweepCase& c, std::size_t index);

  std::string scene_path_;
  std::map<std::size_t, std::string> keys_;
  std::map<std::size_t, std::string> settling_;  // running case -> the key it is settling
};

}  // namespace occsim::app
