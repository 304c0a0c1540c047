#include "app/body_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <variant>

#include "app/number_format.h"
#include "body/units.h"

namespace occsim::app {
namespace {

using body::Segment;
using Json = nlohmann::ordered_json;

// Returns printf-formatted text.
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

// Returns the solid's shape parameters as (name, metres) pairs.
std::vector<std::pair<std::string, double>> shape_parameters(const body::Solid& solid) {
  if (const auto* e = std::get_if<body::Ellipsoid>(&solid))
    return {{"semi_axis_x_m", e->semi_axis_x_m},
            {"semi_axis_y_m", e->semi_axis_y_m},
            {"semi_axis_z_m", e->semi_axis_z_m}};
  if (const auto* c = std::get_if<body::EllipticalCylinder>(&solid))
    return {{"semi_axis_x_m", c->semi_axis_x_m},
            {"semi_axis_y_m", c->semi_axis_y_m},
            {"length_m", c->length_m}};
  if (const auto* s = std::get_if<body::Sphere>(&solid)) return {{"radius_m", s->radius_m}};
  const auto& f = std::get<body::Frustum>(solid);
  return {{"proximal_radius_m", f.proximal_radius_m},
          {"distal_radius_m", f.distal_radius_m},
          {"length_m", f.length_m}};
}

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json matrix_json(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(vector_json(m.row(r).transpose()));
  return rows;
}

// Hanavan's report quantities of one segment (his master-tape output), in his units.
struct HanavanRow {
  double weight_lb, sl_in, r_in, rr_in, y_in, sixx, siyy, sizz;  // inertia in slug*in^2
};
HanavanRow hanavan_row(const body::SegmentModel& s) {
  using namespace body::units;
  const body::HanavanDimensions d = body::hanavan_dimensions(s.solid);
  return {pounds_from_kilograms(s.mass_kg),
          inches_from_metres(d.sl_m),
          inches_from_metres(d.r_m),
          inches_from_metres(d.rr_m),
          inches_from_metres(s.com_from_proximal_end_m),
          slug_in2_from_kg_m2(s.principal_inertia_kg_m2.x()),
          slug_in2_from_kg_m2(s.principal_inertia_kg_m2.y()),
          slug_in2_from_kg_m2(s.principal_inertia_kg_m2.z())};
}

void write_text(const BodyReport& r, std::ostream& out) {
  out << "Subject " << r.subject_name << ", posture " << r.posture.name << " ("
      << r.posture.description << ")\n"
      << "Body frame B: origin at the top of the head, x forward, y right, z down (SAE J211).\n"
      << "Segment frames: origin at the centre of mass, axes on the principal axes, z along the "
         "long axis.\n\n";
  out << format("%-12s %-20s %9s %9s %9s %9s %10s %10s %10s %6s  %s\n", "segment", "solid",
                "mass_kg", "com_x_m", "com_y_m", "com_z_m", "Ixx_kg_m2", "Iyy_kg_m2", "Izz_kg_m2",
                "SG", "shape_m");
  for (const body::SegmentModel& s : r.model.segments) {
    const Eigen::Vector3d& p = r.pose[body::index_of(s.segment)].p_BScm_m;
    const Eigen::Vector3d& i = s.principal_inertia_kg_m2;
    std::string shape;
    for (const auto& [name, value] : shape_parameters(s.solid))
      shape += format("%s%s=%.4f", shape.empty() ? "" : " ",
                      name.substr(0, name.size() - 2).c_str(), value);
    out << format("%-12s %-20s %9.4f %9.4f %9.4f %9.4f %10.6f %10.6f %10.6f %6.3f  %s\n",
                  std::string(body::name_of(s.segment)).c_str(),
                  std::string(body::kind_name(s.solid)).c_str(), s.mass_kg, p.x(), p.y(), p.z(),
                  i.x(), i.y(), i.z(), s.specific_gravity, shape.c_str());
  }
  if (r.hanavan_units) {
    out << "\nIn Hanavan's units (weight lb, lengths in, inertia slug*in^2; Y from the top end)\n"
        << format("%-12s %9s %8s %8s %8s %8s %10s %10s %10s\n", "segment", "SW_lb", "SL_in", "R_in",
                  "RR_in", "Y_in", "SIXX", "SIYY", "SIZZ");
    for (const body::SegmentModel& s : r.model.segments) {
      const HanavanRow h = hanavan_row(s);
      out << format("%-12s %9.3f %8.3f %8.3f %8.3f %8.3f %10.4f %10.4f %10.4f\n",
                    std::string(body::name_of(s.segment)).c_str(), h.weight_lb, h.sl_in, h.r_in,
                    h.rr_in, h.y_in, h.sixx, h.siyy, h.sizz);
    }
  }
  out << "\n"
      << format("%-12s %-12s %-12s %27s %27s\n", "joint", "parent", "child",
                "pivot_in_parent_m (x y z)", "pivot_in_child_m (x y z)");
  for (const body::JointModel& j : r.model.joints) {
    const Eigen::Vector3d& a = j.pivot_in_parent_m;
    const Eigen::Vector3d& b = j.pivot_in_child_m;
    out << format(
        "%-12s %-12s %-12s %9.4f%9.4f%9.4f %9.4f%9.4f%9.4f\n",
        std::string(body::name_of(j.joint)).c_str(), std::string(body::name_of(j.parent)).c_str(),
        std::string(body::name_of(j.child)).c_str(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  }
  const body::MassProperties& w = r.whole_body;
  out << "\nWhole body\n"
      << format("  mass_kg %.4f\n", w.mass_kg)
      << format("  centre of mass in B (m): %.5f %.5f %.5f\n", w.p_BCm_m.x(), w.p_BCm_m.y(),
                w.p_BCm_m.z())
      << "  inertia tensor about the centre of mass, B axes (kg*m^2):\n";
  for (int row = 0; row < 3; ++row)
    out << format("    %10.5f %10.5f %10.5f\n", w.I_BCm_B_kg_m2(row, 0), w.I_BCm_B_kg_m2(row, 1),
                  w.I_BCm_B_kg_m2(row, 2));
  out << "  principal moments (kg*m^2) and their unit axes in B:\n";
  for (int k = 0; k < 3; ++k)
    out << format("    %10.5f  axis %8.5f %8.5f %8.5f\n", w.principal_moments_kg_m2(k),
                  w.principal_axes_B(0, k), w.principal_axes_B(1, k), w.principal_axes_B(2, k));
  if (r.table_iv) {
    const body::TableIvEntry& t = *r.table_iv;
    out << "\nTable IV view (X from the back plane, Z from the top of the head; in, slug*ft^2, "
           "deg)\n"
        << "  X " << fixed(t.x_in, 2) << "  Z " << fixed(t.z_in, 1) << "  IXX "
        << fixed(t.ixx_slug_ft2, 2) << "  IYY " << fixed(t.iyy_slug_ft2, 2) << "  IZZ "
        << fixed(t.izz_slug_ft2, 2) << "  IXZ " << fixed(t.ixz_slug_ft2, 2) << "  THETA "
        << fixed(t.theta_deg, 1) << "  principal IXX " << fixed(t.pixx_slug_ft2, 2) << "  IYY "
        << fixed(t.piyy_slug_ft2, 2) << "  IZZ " << fixed(t.pizz_slug_ft2, 2) << '\n';
  }
}

Json table_iv_json(const body::TableIvEntry& t) {
  return Json{{"x_in", t.x_in},
              {"z_in", t.z_in},
              {"ixx", t.ixx_slug_ft2},
              {"iyy", t.iyy_slug_ft2},
              {"izz", t.izz_slug_ft2},
              {"ixz", t.ixz_slug_ft2},
              {"theta_deg", t.theta_deg},
              {"pixx", t.pixx_slug_ft2},
              {"piyy", t.piyy_slug_ft2},
              {"pizz", t.pizz_slug_ft2},
              {"units", "in, slug*ft^2, deg"}};
}

void write_json(const BodyReport& r, std::ostream& out) {
  Json segments = Json::array();
  for (const body::SegmentModel& s : r.model.segments) {
    const body::SegmentPose& p = r.pose[body::index_of(s.segment)];
    Json shape{{"kind", body::kind_name(s.solid)}};
    for (const auto& [name, value] : shape_parameters(s.solid)) shape[name] = value;
    Json seg{{"name", body::name_of(s.segment)},
             {"hanavan_number", body::hanavan_number(s.segment)},
             {"solid", shape},
             {"mass_kg", s.mass_kg},
             {"principal_inertia_kg_m2", vector_json(s.principal_inertia_kg_m2)},
             {"specific_gravity", s.specific_gravity},
             {"com_from_proximal_end_m", s.com_from_proximal_end_m},
             {"p_B_com_m", vector_json(p.p_BScm_m)},
             {"R_BS", matrix_json(p.R_BS)}};
    if (r.hanavan_units) {
      const HanavanRow h = hanavan_row(s);
      seg["hanavan"] =
          Json{{"SW_lb", h.weight_lb},    {"SL_in", h.sl_in},       {"R_in", h.r_in},
               {"RR_in", h.rr_in},        {"Y_in", h.y_in},         {"SIXX_slug_in2", h.sixx},
               {"SIYY_slug_in2", h.siyy}, {"SIZZ_slug_in2", h.sizz}};
    }
    segments.push_back(seg);
  }
  Json joints = Json::array();
  for (const body::JointModel& j : r.model.joints)
    joints.push_back({{"name", body::name_of(j.joint)},
                      {"parent", body::name_of(j.parent)},
                      {"child", body::name_of(j.child)},
                      {"pivot_in_parent_m", vector_json(j.pivot_in_parent_m)},
                      {"pivot_in_child_m", vector_json(j.pivot_in_child_m)}});
  const body::MassProperties& w = r.whole_body;
  Json whole{{"mass_kg", w.mass_kg},
             {"p_B_com_m", vector_json(w.p_BCm_m)},
             {"inertia_about_com_B_kg_m2", matrix_json(w.I_BCm_B_kg_m2)},
             {"principal_moments_kg_m2", vector_json(w.principal_moments_kg_m2)},
             {"principal_axes_B_columns", matrix_json(w.principal_axes_B)}};
  if (r.table_iv) whole["table_iv"] = table_iv_json(*r.table_iv);
  Json doc{{"subject", r.subject_name},
           {"posture", {{"name", r.posture.name}, {"description", r.posture.description}}},
           {"frame", "B: origin at the top of the head, x forward, y right, z down"},
           {"segments", segments},
           {"joints", joints},
           {"whole_body", whole}};
  out << doc.dump(2) << '\n';
}

void write_csv(const BodyReport& r, std::ostream& out) {
  out << "segment,solid,mass_kg,p_B_com_x_m,p_B_com_y_m,p_B_com_z_m,ixx_kg_m2,iyy_kg_m2,"
         "izz_kg_m2,specific_gravity";
  if (r.hanavan_units)
    out << ",sw_lb,sl_in,r_in,rr_in,y_in,sixx_slug_in2,siyy_slug_in2,sizz_slug_in2";
  out << '\n';
  for (const body::SegmentModel& s : r.model.segments) {
    const Eigen::Vector3d& p = r.pose[body::index_of(s.segment)].p_BScm_m;
    const Eigen::Vector3d& i = s.principal_inertia_kg_m2;
    out << format("%s,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g",
                  std::string(body::name_of(s.segment)).c_str(),
                  std::string(body::kind_name(s.solid)).c_str(), s.mass_kg, p.x(), p.y(), p.z(),
                  i.x(), i.y(), i.z(), s.specific_gravity);
    if (r.hanavan_units) {
      const HanavanRow h = hanavan_row(s);
      out << format(",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", h.weight_lb, h.sl_in, h.r_in,
                    h.rr_in, h.y_in, h.sixx, h.siyy, h.sizz);
    }
    out << '\n';
  }
  // The whole body: centre of mass in B and the inertia tensor's diagonal about it, B axes.
  const body::MassProperties& w = r.whole_body;
  out << format("whole_body,,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", w.mass_kg, w.p_BCm_m.x(),
                w.p_BCm_m.y(), w.p_BCm_m.z(), w.I_BCm_B_kg_m2(0, 0), w.I_BCm_B_kg_m2(1, 1),
                w.I_BCm_B_kg_m2(2, 2));
  if (r.hanavan_units) out << ",,,,,,,,";
  out << '\n';
}

}  // namespace

BodyReport make_body_report(std::string subject_name, body::BodyModel model, body::Posture posture,
                            bool hanavan_units) {
  BodyReport r{
      std::move(subject_name), std::move(model), std::move(posture), {}, {}, {}, hanavan_units};
  r.pose = body::hanavan_pose(r.model, r.posture);
  r.whole_body = body::whole_body_mass_properties(r.model, r.pose);
  // Table IV's single principal angle applies to x-z symmetric postures only.
  if (body::is_symmetric_about_xz_plane(r.whole_body))
    r.table_iv = body::table_iv_entry(r.model, r.whole_body);
  return r;
}

void write_body_report(const BodyReport& report, BodyFormat format, std::ostream& out) {
  switch (format) {
    case BodyFormat::text:
      return write_text(report, out);
    case BodyFormat::json:
      return write_json(report, out);
    case BodyFormat::csv:
      return write_csv(report, out);
  }
}

}  // namespace occsim::app
