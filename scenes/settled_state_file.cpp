#include "scenes/settled_state_file.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scenes/packed_words.h"
#include "scenes/text_file.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {
namespace {

// Format 2 keeps the elements' words packed (scenes/packed_words.h; written since), format 1 as
// arrays of numbers (read still).
constexpr std::string_view kFormat = "occsim settled state 2";
constexpr std::string_view kFormatWithArrays = "occsim settled state 1";
// A stored quaternion is one Bullet normalized: its norm is 1 to round-off.
constexpr double kUnitTolerance = 1e-9;
const Range kAnyNumber{-1e300, 1e300, ""};

// Returns x in the fewest digits that read back as the same double, always as a TOML float:
// "-0" would read back as the integer 0 and lose the sign of -0.0.
std::string exact(double x) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x).ptr;
  std::string text(buffer.data(), end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

// Returns s as a TOML basic string: in double quotes, with quotes, backslashes and control
// characters escaped.
std::string quoted(const std::string& s) {
  std::string text = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      text += '\\';
      text += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(c));
      text += escape;
    } else {
      text += c;
    }
  }
  return text + "\"";
}

template <class V>
std::string array_text(const V& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + exact(v[i]);
  return text + "]";
}

bool hex_key(const std::string& k) {
  return k.size() == 16 && k.find_first_not_of("0123456789abcdef") == std::string::npos;
}

class Parser {
 public:
  Parser(std::string source, const engine::Articulation& a) : in_(std::move(source)), a_(a) {}

  SettledStateFile parse(const toml::table& root) {
    in_.check_keys(root, "",
                   {"format", "scene", "settle_key", "settle_steps", "kinetic_energy_J", "base",
                    "joints", "elements", "seated"});
    if (const std::string format = in_.text(root, "", "format", "");
        format != kFormat && format != kFormatWithArrays)
      in_.error(root.get("format"), "format",
                "\"" + format + "\" is not a settled-state file (allowed: \"" +
                    std::string(kFormat) + "\", \"" + std::string(kFormatWithArrays) + "\")");
    SettledStateFile f;
    f.scene = in_.text(root, "", "scene", "");
    f.settle_key = in_.text(root, "", "settle_key", "");
    if (!hex_key(f.settle_key))
      in_.error(root.get("settle_key"), "settle_key",
                "\"" + f.settle_key + "\" is not a settle key (allowed: 16 hex digits)");
    engine::SettledState& s = f.state;
    s.settle_steps = in_.integer(root, "", "settle_steps", 0, {0, 1e9, "steps"});
    s.kinetic_energy_J = in_.number(root, "", "kinetic_energy_J", 0, {0, 1e12, "J"});
    const toml::table& base = in_.table(root, "", "base");
    in_.check_keys(base, "base", {"p_W_m", "q_base_W_xyzw", "w_W_rad_s", "v_W_mps"});
    s.world.p_W_base_m = vector<3>(base, "base", "p_W_m");
    s.world.q_base_W_xyzw = quaternion(base, "base", "q_base_W_xyzw");
    s.world.w_W_base_rad_s = vector<3>(base, "base", "w_W_rad_s");
    s.world.v_W_base_mps = vector<3>(base, "base", "v_W_mps");
    read_joints(in_.table(root, "", "joints"), s.world);
    read_elements(root, s);
    if (root.get("seated") != nullptr) f.seated = read_seated(in_.table(root, "", "seated"));
    in_.throw_if_any();
    return f;
  }

 private:
  // Returns the array of N numbers at key (required).
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const toml::table& t, const std::string& prefix,
                                     std::string_view key) {
    Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();
    const std::string k = dotted(prefix, key);
    if (t.get(key) == nullptr) {
      in_.error(&t, k, "is missing (allowed: " + std::to_string(N) + " numbers)");
      return v;
    }
    const std::vector<double> x = in_.numbers(t, prefix, key, {}, kAnyNumber);
    if (x.size() != static_cast<std::size_t>(N)) {
      if (in_.diagnostics().empty() || in_.diagnostics().back().key != k)
        in_.error(t.get(key), k,
                  "has " + std::to_string(x.size()) + " numbers (allowed: " + std::to_string(N) +
                      ")");
      return v;
    }
    for (int i = 0; i < N; ++i) v[i] = x[i];
    return v;
  }

  Eigen::Vector4d quaternion(const toml::table& t, const std::string& prefix,
                             std::string_view key) {
    Eigen::Vector4d q = vector<4>(t, prefix, key);
    if (t.get(key) != nullptr && std::abs(q.norm() - 1) > kUnitTolerance) {
      in_.error(t.get(key), dotted(prefix, key),
                "has norm " + number_text(q.norm()) +
                    " (allowed: a unit quaternion x, y, z, w, norm 1 within 1e-9)");
      q = {0, 0, 0, 1};
    }
    return q;
  }

  void read_joints(const toml::table& joints, engine::WorldSnapshot& w) {
    const std::size_t n = a_.links.size();
    w.q_joint_xyzw.assign(n, Eigen::Vector4d(0, 0, 0, 1));
    w.qdot_rad_s.assign(n, Eigen::Vector3d::Zero());
    w.angles_rad.assign(n, Eigen::Vector3d::Zero());
    w.slide_P_m.assign(n, Eigen::Vector3d::Zero());
    w.slide_rate_P_mps.assign(n, Eigen::Vector3d::Zero());
    for (const auto& [name, node] : joints) {
      const std::string key = "joints." + std::string(name.str());
      const std::optional<body::Joint> j = body::joint_named(name.str());
      const int k = j ? a_.link_of(*j) : -1;
      if (k < 0) {
        in_.error(&node, key, "unknown joint (allowed: the body's joints, e.g. lumbar, neck)");
        continue;
      }
      const toml::table* t = node.as_table();
      if (t == nullptr) {
        in_.error(&node, key, "is not a table (allowed: [joints.NAME] with q_xyzw, ...)");
        continue;
      }
      // A sliding joint's slide and its rate; a joint that does not slide has none.
      const bool slides = a_.links[k].slides_at_all();
      if (slides)
        in_.check_keys(*t, key,
                       {"q_xyzw", "qdot_rad_s", "angles_rad", "slide_P_m", "slide_rate_P_mps"});
      else
        in_.check_keys(*t, key, {"q_xyzw", "qdot_rad_s", "angles_rad"});
      w.q_joint_xyzw[k] = quaternion(*t, key, "q_xyzw");
      w.qdot_rad_s[k] = vector<3>(*t, key, "qdot_rad_s");
      w.angles_rad[k] = vector<3>(*t, key, "angles_rad");
      if (slides) {
        w.slide_P_m[k] = vector<3>(*t, key, "slide_P_m");
        w.slide_rate_P_mps[k] = vector<3>(*t, key, "slide_rate_P_mps");
      }
    }
    for (std::size_t k = 1; k < n; ++k) {
      const std::string name(body::name_of(*a_.links[k].joint));
      if (joints.get(name) == nullptr)
        in_.error(&joints, "joints." + name, "is missing (allowed: every joint of the body)");
    }
  }

  SeatedStart read_seated(const toml::table& t) {
    in_.check_keys(t, "seated", {"p_W_base_m", "joint_angles_rad"});
    SeatedStart seated;
    seated.p_W_base_m = vector<3>(t, "seated", "p_W_base_m");
    const toml::table& angles = in_.table(t, "seated", "joint_angles_rad");
    for (std::size_t k = 1; k < a_.links.size(); ++k) {
      const body::Joint j = *a_.links[k].joint;
      seated.joint_angles_rad[body::index_of(j)] =
          vector<3>(angles, "seated.joint_angles_rad", std::string(body::name_of(j)));
    }
    for (const auto& [name, node] : angles)
      if (const std::optional<body::Joint> j = body::joint_named(name.str());
          !j || a_.link_of(*j) < 0)
        in_.error(&node, "seated.joint_angles_rad." + std::string(name.str()),
                  "unknown joint (allowed: the body's joints, e.g. lumbar, neck)");
    return seated;
  }

  // Returns the words of an element written packed (format 2), none where they are not.
  std::vector<double> packed_words_of(const toml::table& t, const std::string& prefix) {
    if (t.get("words") != nullptr)
      in_.error(t.get("words"), prefix + ".words",
                "given with words_packed (allowed: one of them)");
    const int count = in_.integer(t, prefix, "word_count", -1, {0, 1e8, "words"});
    if (count < 0) {
      if (t.get("word_count") == nullptr)
        in_.error(&t, prefix + ".word_count", "is missing (allowed: the number of words packed)");
      return {};
    }
    std::optional<std::vector<double>> words =
        unpacked_words(in_.text(t, prefix, "words_packed", ""), static_cast<std::size_t>(count));
    if (!words)
      in_.error(t.get("words_packed"), prefix + ".words_packed",
                "is not " + std::to_string(count) +
                    " packed words (allowed: base64 of a zlib stream of their little-endian "
                    "IEEE-754 bits, as occsim settle writes it)");
    return words ? std::move(*words) : std::vector<double>();
  }

  void read_elements(const toml::table& root, engine::SettledState& s) {
    const toml::array* elements = in_.tables(root.get("elements"), "elements");
    if (elements == nullptr) return;
    for (std::size_t i = 0; i < elements->size(); ++i) {
      const toml::table& t = *elements->get(i)->as_table();
      const std::string prefix = "elements." + std::to_string(i + 1);
      in_.check_keys(t, prefix, {"kind", "word_count", "words_packed", "words"});
      engine::ElementState e;
      e.kind = in_.text(t, prefix, "kind", "");
      if (e.kind.empty())
        in_.error(&t, prefix + ".kind", "is missing (allowed: e.g. \"contacts\")");
      e.words = t.get("words_packed") != nullptr ? packed_words_of(t, prefix)
                                                 : in_.numbers(t, prefix, "words", {}, kAnyNumber);
      s.elements.push_back(std::move(e));
    }
  }

  TomlReader in_;
  const engine::Articulation& a_;
};

}  // namespace

std::string settled_state_toml(const SettledStateFile& f, const engine::Articulation& a) {
  const engine::SettledState& s = f.state;
  std::ostringstream out;
  out << "# The occupant of scene " << quoted(f.scene) << " as settling left it at t = 0, exactly\n"
      << "# (occsim settle). A run starts from it with occupant.initial_state = \"FILE\".\n"
      << "format = \"" << kFormat << "\"\n"
      << "scene = " << quoted(f.scene) << '\n'
      << "settle_key = " << quoted(f.settle_key) << '\n'
      << "settle_steps = " << s.settle_steps << '\n'
      << "kinetic_energy_J = " << exact(s.kinetic_energy_J) << "\n\n"
      << "[base]  # " << body::name_of(a.links[0].segment) << "\n"
      << "p_W_m = " << array_text(s.world.p_W_base_m) << '\n'
      << "q_base_W_xyzw = " << array_text(s.world.q_base_W_xyzw) << '\n'
      << "w_W_rad_s = " << array_text(s.world.w_W_base_rad_s) << '\n'
      << "v_W_mps = " << array_text(s.world.v_W_base_mps) << '\n';
  for (std::size_t k = 1; k < a.links.size(); ++k)
    out << "\n[joints." << body::name_of(*a.links[k].joint) << "]\n"
        << "q_xyzw = " << array_text(s.world.q_joint_xyzw[k]) << '\n'
        << "qdot_rad_s = " << array_text(s.world.qdot_rad_s[k]) << '\n'
        << "angles_rad = " << array_text(s.world.angles_rad[k]) << '\n'
        << (a.links[k].slides_at_all()
                ? "slide_P_m = " + array_text(s.world.slide_P_m[k]) +
                      "\nslide_rate_P_mps = " + array_text(s.world.slide_rate_P_mps[k]) + "\n"
                : std::string());
  for (const engine::ElementState& e : s.elements)
    out << "\n[[elements]]\nkind = " << quoted(e.kind) << "\nword_count = " << e.words.size()
        << "\nwords_packed = \"" << packed_words(e.words) << "\"\n";
  if (f.seated) {
    out << "\n[seated]  # where seating put the occupant: base position, anatomical angles\n"
        << "p_W_base_m = " << array_text(f.seated->p_W_base_m) << '\n'
        << "\n[seated.joint_angles_rad]\n";
    for (std::size_t k = 1; k < a.links.size(); ++k)
      out << body::name_of(*a.links[k].joint) << " = "
          << array_text(f.seated->joint_angles_rad[body::index_of(*a.links[k].joint)]) << '\n';
  }
  return out.str();
}

SettledStateFile parse_settled_state(std::string_view toml_text, const std::string& source,
                                     const engine::Articulation& a) {
  return Parser(source, a).parse(parse_toml(toml_text, source));
}

SettledStateFile read_settled_state_file(const std::string& path, const engine::Articulation& a) {
  return parse_settled_state(read_input_file(path, "a settled-state file (occsim settle)"), path,
                             a);
}

}  // namespace occsim::scenes
