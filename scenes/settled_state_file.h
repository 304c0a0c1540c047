// The settled-state file (occsim settle; occupant.initial_state): engine::SettledState as TOML,
// every number written so that reading it back gives the same double (shortest round trip; the
// elements' thousands of words packed, their bits compressed: scenes/packed_words.h), so a run
// started from the file goes on bit for bit as the run that settled.
//
//   format = "occsim settled state 2"
//   scene = "frontal_belted"            # the scene that settled
//   settle_key = "5c1f0e2a9b7d3c41"     # hash of everything settling depends on (app/settle_key)
//   settle_steps = 6000
//   kinetic_energy_J = 0.139
//   [base]                              # the lower torso, Bullet's base
//   p_W_m, q_base_W_xyzw, w_W_rad_s, v_W_mps
//   [joints.NAME]                       # every joint, by name
//   q_xyzw, qdot_rad_s, angles_rad
//   slide_P_m, slide_rate_P_mps         # a sliding joint's (engine/articulation.h) only
//   [[elements]]                        # the force elements that carry state, in order
//   kind = "contacts", word_count = 6432, words_packed = "eJz..."  # format 1's words = [...]
//                                                                   # is read too
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/articulation.h"
#include "engine/settled_state.h"
#include "scenes/seated_start.h"

namespace occsim::scenes {

// A settled state with what it was settled for.
struct SettledStateFile {
  std::string scene;       // the scene's name
  std::string settle_key;  // 16 hex digits
  engine::SettledState state;
  std::optional<SeatedStart> seated;  // where seating put the occupant (files since [seated])
};

// Returns the file's TOML text for an articulation's settled state.
std::string settled_state_toml(const SettledStateFile& f, const engine::Articulation& a);

// Returns the settled state in the TOML text (`source` names it in messages) for the
// articulation; throws InputError "SOURCE:LINE: key: problem" for anything else.
SettledStateFile parse_settled_state(std::string_view toml_text, const std::string& source,
                                     const engine::Articulation& a);

// Returns the settled state in the file at path (see parse_settled_state).
SettledStateFile read_settled_state_file(const std::string& path, const engine::Articulation& a);

}  // namespace occsim::scenes
