#include "app/validate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "app/comparison_files.h"
#include "app/exit_codes.h"
#include "app/number_format.h"
#include "app/passive_moment_check.h"
#include "app/plot.h"
#include "app/run_directory.h"
#include "app/validation.h"
#include "io/output_file.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"

namespace occsim::app {
namespace {

namespace fs = std::filesystem;

std::string number(double v) { return significant(v, 4); }

// The table validate.csv holds and report.md shows, one row per judged item.
struct Row {
  std::string case_name, kind, item, value, reference, score, verdict;
};

std::string csv_of(const std::vector<Row>& rows) {
  std::string table = "case,kind,item,value,reference,score,verdict\n";
  for (const Row& r : rows)
    table += r.case_name + "," + r.kind + "," + r.item + "," + r.value + "," + r.reference + "," +
             r.score + "," + r.verdict + "\n";
  return table;
}

std::string markdown_of(const std::vector<Row>& rows) {
  std::string table =
      "| case | kind | item | occsim | published | score | verdict |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    table += "| " + r.case_name + " | " + r.kind + " | " + r.item + " | " + r.value + " | " +
             r.reference + " | " + r.score + " | " + r.verdict + " |\n";
  return table;
}

// Returns an onset's verdict: "inside" within kOnsetToleranceDeg of the published angle, "near"
// within twice that, "outside", "missing" where either curve never reaches the onset moment.
// 10 degrees: about one to two standard deviations of adults' ranges of motion at these joints,
// the spread the published fit stands for.
constexpr double kOnsetToleranceDeg = 10;
std::string onset_verdict(double occsim_deg, double published_deg) {
  return verdict_of_widths(std::abs(occsim_deg - published_deg) / kOnsetToleranceDeg);
}

// Returns the report's image line for the plots a kind makes in `dir` (relative to `out`), or
// nothing when they were not drawn.
std::string images(const fs::path& out, const fs::path& dir,
                   const std::vector<std::string>& names) {
  std::string md;
  for (const std::string& n : names)
    if (fs::exists(dir / "plots" / n))
      md += "![" + n + "](" + fs::relative(dir / "plots" / n, out).generic_string() + ")\n";
  return md.empty() ? md : md + "\n";
}

// A piece of the report's sections: text, or the images a plot kind makes in `dir` (put in once
// every plot has been drawn, only those drawn).
struct ReportPiece {
  std::string text;
  fs::path dir;
  std::vector<std::string> images;
};

// Returns a piece of text of the report.
ReportPiece text_piece(std::string text) { return {std::move(text), {}, {}}; }

// Writes DIR/regions.csv (each region with the run's point) and DIR/region_curves.csv (the run's
// y against x, every 10th sample), which make_plots("regions") draws.
void write_regions(const fs::path& dir, const std::vector<CaseResult::JudgedRegion>& regions) {
  std::string table = "x_channel,y_channel,x_lo,x_hi,y_lo,y_hi,x_at,y_at,verdict\n";
  std::string curves = "x_channel,y_channel,x,y\n";
  for (const CaseResult::JudgedRegion& j : regions) {
    const PublishedRegion& g = j.region;
    table += g.x_channel + "," + g.y_channel + "," + number(g.x_lo) + "," + number(g.x_hi) + "," +
             number(g.y_lo) + "," + number(g.y_hi) + "," + number(j.x_at) + "," + number(j.y_at) +
             "," + region_verdict(g, j.x_at, j.y_at) + "\n";
    for (std::size_t i = 0; i < j.x.size(); i += 10)
      curves +=
          g.x_channel + "," + g.y_channel + "," + number(j.x[i]) + "," + number(j.y[i]) + "\n";
  }
  io::create_folders(dir);
  io::write_file((dir / "regions.csv").string(), table);
  io::write_file((dir / "region_curves.csv").string(), curves);
}

// Returns whether --case `choice` names the case: its name equals or starts with it.
bool names_case(const std::string& choice, const ValidationCase& c) {
  return c.name.rfind(choice, 0) == 0;
}

// Returns the cases whose names equal or start with one of `chosen` (all of them if it is empty);
// throws scenes::InputError for a choice that matches none.
std::vector<ValidationCase> chosen_cases(std::vector<ValidationCase> all,
                                         const std::vector<std::string>& chosen) {
  if (chosen.empty()) return all;
  std::string names;
  for (const ValidationCase& c : all) names += (names.empty() ? "" : ", ") + c.name;
  for (const std::string& choice : chosen)
    if (std::none_of(all.begin(), all.end(),
                     [&](const ValidationCase& c) { return names_case(choice, c); }))
      throw scenes::InputError({{"command line", 0, "--case",
                                 "\"" + choice + "\" names no validation case (allowed: " + names +
                                     ", or the start of one)"}});
  std::vector<ValidationCase> kept;
  for (ValidationCase& c : all)
    if (std::any_of(chosen.begin(), chosen.end(),
                    [&](const std::string& choice) { return names_case(choice, c); }))
      kept.push_back(std::move(c));
  return kept;
}

}  // namespace

int validate_run(const ValidateOptions& o, std::ostream& out, std::ostream& err) {
  if (!fs::is_directory(fs::path(o.root) / "scenes" / "validation"))
    throw scenes::InputError({{"command line", 0, "--root",
                               "\"" + o.root +
                                   "\" has no scenes/validation (allowed: occsim's source tree, "
                                   "where the validation cases and their data are)"}});
  const std::vector<ValidationCase> cases = chosen_cases(validation_cases(o.root), o.cases);
  // Written whole or not at all: into a temporary folder that replaces OUT once complete.
  RunDirectory folder(o.out_dir);
  const fs::path out_dir = folder.temporary_path();
  std::vector<Row> rows;
  std::vector<ReportPiece> sections;
  bool plots_failed = false;
  // Each case's plots are drawn by Python on the other core while the next cases simulate on
  // this one, up to kPlotsAtOnce at a time; all are collected before the report is written.
  constexpr std::size_t kPlotsAtOnce = 3;
  std::deque<PlotsInProgress> plotting;
  const auto collect_oldest = [&] {
    if (plotting.front().finish(err) == PlotOutcome::failed) plots_failed = true;
    plotting.pop_front();
  };
  const auto plot = [&](const std::string& kind, const fs::path& dir) {
    if (!o.plot) return;
    if (plotting.size() >= kPlotsAtOnce) collect_oldest();
    plotting.emplace_back(kind, dir.string());
  };
  std::map<std::string, CaseResult> results;
  // Every published band with the run's value, for one plot of them all (plot kind "bands").
  std::string bands = "case,key,value,mean,sd,verdict\n";
  char line[200];
  for (ValidationCase c : cases) {
    c.sets.insert(c.sets.end(), o.sets.begin(), o.sets.end());
    // Each case's section of the report: its kinematic sequence, then its plots.
    const fs::path dir = out_dir / c.name;
    std::vector<ReportPiece> section;
    if (o.plot) {
      io::create_folders(dir);
      section.push_back(
          text_piece("![" + c.name + ": kinematic sequence](" + c.name + "/sequence.png)\n\n"));
    }
    const CaseResult r = validate_case(c, err, o.plot ? (dir / "sequence.png").string() : "");
    out << c.name << "\n";
    std::vector<ComparedChannel> compared;
    std::vector<std::string> plots;
    for (const auto& [channel, rated] : r.curves) {
      std::snprintf(line, sizeof line, "  %-30s rating %.3f  %s\n", channel.c_str(),
                    rated.rating.overall, rated.rating.grade.c_str());
      out << line;
      rows.push_back(
          {c.name, "rating", channel, "", "", number(rated.rating.overall), rated.rating.grade});
      compared.push_back({channel, c.name, rated});
      plots.push_back("compare_" + channel + ".png");
    }
    if (!compared.empty()) {
      write_comparison(dir.string(), compared);
      plot("compare", dir);
      section.push_back({"", dir, plots});
    }
    for (const auto& [band, value] : r.bands) {
      const std::string verdict = band_verdict(band, value);
      std::snprintf(line, sizeof line, "  %-30s %8.3g  published %.3g +/- %.2g  %s\n",
                    band.key.c_str(), value, band.mean, band.sd, verdict.c_str());
      out << line;
      rows.push_back({c.name, "band", band.key, number(value),
                      number(band.mean) + " +/- " + number(band.sd), "", verdict});
      bands += c.name + "," + band.key + "," + number(value) + "," + number(band.mean) + "," +
               number(band.sd) + "," + verdict + "\n";
    }
    if (!r.regions.empty()) {
      write_regions(dir, r.regions);
      plot("regions", dir);
      std::vector<std::string> names;
      for (const CaseResult::JudgedRegion& j : r.regions)
        names.push_back("region_" + j.region.y_channel + "_vs_" + j.region.x_channel + ".png");
      section.push_back({"", dir, names});
    }
    if (!section.empty()) {
      sections.push_back(text_piece("## " + c.name + "\n\n"));
      sections.insert(sections.end(), section.begin(), section.end());
    }
    for (const CaseResult::JudgedRegion& j : r.regions) {
      const PublishedRegion& g = j.region;
      const std::string verdict = region_verdict(g, j.x_at, j.y_at);
      const std::string item = g.y_channel + " at peak " + g.x_channel;
      std::snprintf(line, sizeof line,
                    "  %-30s %8.4g at %.4g  published %.4g-%.4g at %.4g-%.4g  %s\n", item.c_str(),
                    j.y_at, j.x_at, g.y_lo, g.y_hi, g.x_lo, g.x_hi, verdict.c_str());
      out << line;
      rows.push_back(
          {c.name, "region", item, number(j.y_at) + " at " + number(j.x_at),
           number(g.y_lo) + "-" + number(g.y_hi) + " at " + number(g.x_lo) + "-" + number(g.x_hi),
           "", verdict});
    }
    results.emplace(c.name, r);
  }
  out << "trends\n";
  for (const PublishedTrend& t : validation_trends()) {
    if (!results.count(t.lower) || !results.count(t.higher)) continue;
    const double lower = summary_value(results.at(t.lower), t.key);
    const double higher = summary_value(results.at(t.higher), t.key);
    const std::string verdict = lower < higher ? "holds" : "fails";
    std::snprintf(line, sizeof line, "  %-30s %s %.3g < %s %.3g  %s\n", t.key.c_str(),
                  t.lower.c_str(), lower, t.higher.c_str(), higher, verdict.c_str());
    out << line;
    rows.push_back(
        {t.lower + " < " + t.higher, "trend", t.key, number(lower), number(higher), "", verdict});
  }
  const fs::path bands_dir = out_dir / "bands";
  io::create_folders(bands_dir);
  io::write_file((bands_dir / "bands.csv").string(), bands);
  plot("bands", bands_dir);
  sections.push_back(text_piece("## Published bands\n\n"));
  sections.push_back({"", bands_dir, {"bands.png"}});
  // The passive joint moments of the defaults (with the overrides) against Anderson's curves.
  out << "passive joint moments (onset at " << kOnsetMoment_Nm << " N m, deg)\n";
  const std::vector<PassiveMomentCurve> moments =
      passive_moment_curves(scenes::parse_scene("", "validate", o.sets).joints);
  const fs::path moments_dir = out_dir / "joint_moments";
  write_passive_moments(moments_dir.string(), moments);
  std::vector<std::string> moment_plots;
  for (const PassiveMomentCurve& m : moments) {
    for (int end = 0; end < 2; ++end) {
      const std::string item = m.joint + " " + m.axis + (end == 0 ? " low" : " high") + " onset";
      const double mine = m.occsim_onset_deg[end], theirs = m.published_onset_deg[end];
      const std::string verdict = onset_verdict(mine, theirs);
      std::snprintf(line, sizeof line, "  %-30s %8.1f  published %6.1f  %s\n", item.c_str(), mine,
                    theirs, verdict.c_str());
      out << line;
      rows.push_back(
          {"passive joint moments", "onset", item, number(mine), number(theirs), "", verdict});
    }
    moment_plots.push_back("joint_moment_" + m.joint + "_" + m.axis + ".png");
  }
  plot("joint_moments", moments_dir);
  sections.push_back(text_piece("## Passive joint moments\n\n"));
  sections.push_back({"", moments_dir, moment_plots});

  folder.write("validate.csv", csv_of(rows));
  while (!plotting.empty()) collect_oldest();
  std::string report_sections;
  for (const ReportPiece& piece : sections)
    report_sections += piece.images.empty() ? piece.text : images(out_dir, piece.dir, piece.images);
  std::string options;
  for (const std::string& s : o.sets) options += " --set " + s;
  for (const std::string& c : o.cases) options += " --case " + c;
  folder.write("report.md",
               "# occsim validate" + options + "\n\n" + "Verdicts and ISO/TS 18571 ratings of " +
                   (o.cases.empty() ? "every validation case" : "the validation cases chosen") +
                   " (docs/validation.md).\n\n" + markdown_of(rows) + "\n" + report_sections);
  folder.commit();
  out << (folder.final_path() / "validate.csv").string() << ": " << results.size() << " cases; "
      << (folder.final_path() / "report.md").string() << "\n";
  return plots_failed ? kExitNoPlots : kExitOk;
}

}  // namespace occsim::app
