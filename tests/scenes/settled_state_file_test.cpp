// The settled-state file: every number reads back as the same double, and a file that is not a
// settled state of this body is refused with file, line, key and what is allowed.
#include "scenes/settled_state_file.h"

#include <doctest/doctest.h>

#include <charconv>
#include <cstring>
#include <random>

#include "body/hanavan_design.h"
#include "scenes/builtin_subjects.h"
#include "scenes/input_error.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

const engine::Articulation& p50() { return test::p50_articulation(); }

// Returns a settled state of p50 whose numbers use all 53 bits of their mantissas.
scenes::SettledStateFile random_state() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  scenes::SettledStateFile f;
  f.scene = "frontal_belted";
  f.settle_key = "0123456789abcdef";
  engine::SettledState& s = f.state;
  s.settle_steps = 6000;
  s.kinetic_energy_J = 0.084888123456789;
  auto unit = [&] { return Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized().eval(); };
  auto v3 = [&] { return Eigen::Vector3d(u(rng), u(rng), 1e-7 * u(rng)); };
  s.world.p_W_base_m = v3();
  s.world.q_base_W_xyzw = unit();
  s.world.w_W_base_rad_s = v3();
  s.world.v_W_base_mps = v3();
  const std::size_t n = p50().links.size();
  s.world.q_joint_xyzw.assign(n, Eigen::Vector4d(0, 0, 0, 1));
  s.world.qdot_rad_s.assign(n, Eigen::Vector3d::Zero());
  s.world.angles_rad.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k < n; ++k) {
    s.world.q_joint_xyzw[k] = unit();
    s.world.qdot_rad_s[k] = v3();
    s.world.angles_rad[k] = v3();
  }
  // -0.0 too: it must come back with its sign (written as "-0", it would read as the integer 0).
  s.elements.push_back({"contacts", {1, 0, 0.001, -0.05, 3, 4, 1.0 / 3, 2, 1e-300, -0.0}});
  scenes::SeatedStart seated;
  seated.p_W_base_m = v3();
  for (Eigen::Vector3d& a : seated.joint_angles_rad) a = v3();
  f.seated = seated;
  f.scene = "frontal \"belted\" \\ v2";  // quotes and a backslash must be escaped
  return f;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// Returns the file's text as format 1 wrote it: the elements' words as TOML numbers (shortest
// round trip, always with a point or an exponent so that they read as floats).
std::string with_word_numbers(std::string text, const scenes::SettledStateFile& f) {
  text = replaced(text, "occsim settled state 2", "occsim settled state 1");
  for (const engine::ElementState& e : f.state.elements) {
    std::string numbers = "words = [";
    for (std::size_t i = 0; i < e.words.size(); ++i) {
      char digits[32];
      std::string number(digits, std::to_chars(digits, digits + 32, e.words[i]).ptr);
      if (number.find_first_of(".e") == std::string::npos) number += ".0";
      numbers += (i ? ", " : "") + number;
    }
    const std::size_t at = text.find("word_count = ");
    text.replace(at, text.find('\n', text.find("words_packed = ", at)) - at, numbers + "]");
  }
  return text;
}

TEST_CASE("a settled state written and read back has every number bit for bit") {
  const scenes::SettledStateFile f = random_state();
  const std::string text = scenes::settled_state_toml(f, p50());
  const scenes::SettledStateFile g = scenes::parse_settled_state(text, "state.toml", p50());
  CHECK(g.scene == f.scene);
  CHECK(g.settle_key == f.settle_key);
  CHECK(g.state.settle_steps == 6000);
  CHECK(same_bits(g.state.kinetic_energy_J, f.state.kinetic_energy_J));
  for (int i = 0; i < 4; ++i)
    CHECK(same_bits(g.state.world.q_base_W_xyzw[i], f.state.world.q_base_W_xyzw[i]));
  for (std::size_t k = 1; k < p50().links.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      CHECK(same_bits(g.state.world.qdot_rad_s[k][i], f.state.world.qdot_rad_s[k][i]));
      CHECK(same_bits(g.state.world.angles_rad[k][i], f.state.world.angles_rad[k][i]));
    }
  REQUIRE(g.state.elements.size() == 1);
  CHECK(g.state.elements[0].kind == "contacts");
  REQUIRE(g.state.elements[0].words.size() == f.state.elements[0].words.size());
  for (std::size_t i = 0; i < f.state.elements[0].words.size(); ++i)
    CHECK(same_bits(g.state.elements[0].words[i], f.state.elements[0].words[i]));
  // Where seating put the occupant, which a run from the file assembles from.
  REQUIRE(g.seated);
  for (int i = 0; i < 3; ++i) CHECK(same_bits(g.seated->p_W_base_m[i], f.seated->p_W_base_m[i]));
  for (std::size_t k = 1; k < p50().links.size(); ++k) {
    const int j = body::index_of(*p50().links[k].joint);
    for (int i = 0; i < 3; ++i)
      CHECK(same_bits(g.seated->joint_angles_rad[j][i], f.seated->joint_angles_rad[j][i]));
  }
  // Written again, the same text: the file is a fixed point.
  CHECK(scenes::settled_state_toml(g, p50()) == text);
  // A file without [seated] (written before it existed) still reads: the run seats anew.
  const std::string old_file = text.substr(0, text.find("\n[seated]")) + "\n";
  CHECK_FALSE(scenes::parse_settled_state(old_file, "old.toml", p50()).seated);
}

TEST_CASE("a settled-state file of format 1, its words as numbers, still reads bit for bit") {
  const scenes::SettledStateFile f = random_state();
  const std::string old_file = with_word_numbers(scenes::settled_state_toml(f, p50()), f);
  REQUIRE(old_file.find("words = [1.0, 0.0, 0.001, -0.05,") != std::string::npos);
  const scenes::SettledStateFile g = scenes::parse_settled_state(old_file, "old.toml", p50());
  REQUIRE(g.state.elements.size() == 1);
  REQUIRE(g.state.elements[0].words.size() == f.state.elements[0].words.size());
  for (std::size_t i = 0; i < f.state.elements[0].words.size(); ++i)
    CHECK(same_bits(g.state.elements[0].words[i], f.state.elements[0].words[i]));
}

TEST_CASE("a settled-state file that is not one of this body is refused with its line") {
  const std::string good = scenes::settled_state_toml(random_state(), p50());
  struct Bad {
    std::string text;
    std::string message;
  };
  const std::string q_line = good.substr(good.find("q_base_W_xyzw"));
  const std::vector<Bad> bad = {
      {replaced(good, "occsim settled state 2", "occsim settled state 0"),
       "s.toml:3: format: \"occsim settled state 0\" is not a settled-state file (allowed: "
       "\"occsim settled state 2\", \"occsim settled state 1\")"},
      {replaced(good, "0123456789abcdef", "0123"),
       "s.toml:5: settle_key: \"0123\" is not a settle key (allowed: 16 hex digits)"},
      {replaced(good, q_line.substr(0, q_line.find('\n')), "q_base_W_xyzw = [0, 0, 0, 2]"),
       "s.toml:11: base.q_base_W_xyzw: has norm 2 (allowed: a unit quaternion x, y, z, w, norm "
       "1 within 1e-9)"},
      {replaced(good, "[joints.neck]", "[joints.nape]"),
       "s.toml:15: joints.neck: is missing (allowed: every joint of the body)\n"
       "s.toml:20: joints.nape: unknown joint (allowed: the body's joints, e.g. lumbar, neck)"},
      {replaced(good, "settle_steps = 6000", "settle_steps = -1"),
       "s.toml:6: settle_steps: -1 is not an integer in the allowed range (allowed: 0 to "
       "1000000000 steps)"},
      {replaced(with_word_numbers(good, random_state()), "words = [1.0,", "words = [nan,"),
       "s.toml:87: elements.1.words: element 1 = nan is not a number in the allowed range "
       "(allowed: -1e+300 to 1e+300)"},
      {replaced(good, "word_count = 10", "word_count = 11"),
       "s.toml:88: elements.1.words_packed: is not 11 packed words (allowed: base64 of a zlib "
       "stream of their little-endian IEEE-754 bits, as occsim settle writes it)"},
      {replaced(good, "word_count = 10\n", ""),
       "s.toml:85: elements.1.word_count: is missing (allowed: the number of words packed)"},
      {replaced(good, "words_packed = ", "words = [1.0]\nwords_packed = "),
       "s.toml:88: elements.1.words: given with words_packed (allowed: one of them)"},
      {replaced(good, "kind = \"contacts\"", "kin = \"contacts\""),
       "s.toml:85: elements.1.kind: is missing (allowed: e.g. \"contacts\")\n"
       "s.toml:86: elements.1.kin: unknown key (allowed: kind, word_count, words_packed, words; "
       "did you mean kind?)"},
      {"format = \"occsim settled state 1\"\n[base\n",
       "s.toml:2: syntax: Error while parsing table header: expected ']', saw '\\n' (allowed: "
       "TOML 1.0)"},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.message);
    CHECK_THROWS_WITH_AS(scenes::parse_settled_state(b.text, "s.toml", p50()), b.message.c_str(),
                         scenes::InputError);
  }
}

TEST_CASE("a sliding joint's slide is written and read back bit for bit, and only for it") {
  // The p50 with its neck sliding along the upper torso's z (engine/articulation.h).
  engine::Articulation sliding = p50();
  const int neck = sliding.link_of(body::Joint::neck);
  sliding.links[neck].slides = {false, false, true};
  scenes::SettledStateFile f = random_state();
  f.state.world.slide_P_m.assign(sliding.links.size(), Eigen::Vector3d::Zero());
  f.state.world.slide_rate_P_mps.assign(sliding.links.size(), Eigen::Vector3d::Zero());
  f.state.world.slide_P_m[neck].z() = 0.0012345678901234567;
  f.state.world.slide_rate_P_mps[neck].z() = -1.0 / 3;
  const std::string text = scenes::settled_state_toml(f, sliding);
  const scenes::SettledStateFile g = scenes::parse_settled_state(text, "s.toml", sliding);
  for (int i = 0; i < 3; ++i) {
    CHECK(same_bits(g.state.world.slide_P_m[neck][i], f.state.world.slide_P_m[neck][i]));
    CHECK(same_bits(g.state.world.slide_rate_P_mps[neck][i],
                    f.state.world.slide_rate_P_mps[neck][i]));
  }
  CHECK(scenes::settled_state_toml(g, sliding) == text);
  // Read for a body whose neck does not slide, and one whose neck slides, from a file without.
  CHECK_THROWS_WITH_AS(scenes::parse_settled_state(text, "s.toml", p50()),
                       doctest::Contains("joints.neck.slide_P_m: unknown key"), scenes::InputError);
  const std::string rigid = scenes::settled_state_toml(f, p50());
  CHECK_THROWS_WITH_AS(scenes::parse_settled_state(rigid, "s.toml", sliding),
                       doctest::Contains("joints.neck.slide_P_m: is missing (allowed: 3 numbers)"),
                       scenes::InputError);
}

TEST_CASE("a folder or an empty file is not a settled-state file") {
  const std::string dir = std::string(OCCSIM_SOURCE_DIR) + "/tests/bad_input/files/";
  CHECK_THROWS_WITH_AS(scenes::read_settled_state_file(dir + "a_folder", p50()),
                       (dir + "a_folder: file: is a folder (allowed: a settled-state file "
                              "(occsim settle))")
                           .c_str(),
                       scenes::InputError);
  CHECK_THROWS_WITH_AS(scenes::read_settled_state_file(dir + "empty.toml", p50()),
                       (dir + "empty.toml: file: is empty (allowed: a settled-state file "
                              "(occsim settle))")
                           .c_str(),
                       scenes::InputError);
}

}  // namespace
}  // namespace occsim
