// `snbv_sil compare`: S-NBV against the two baselines (and its yaw-choice ablation) on the
// same missions and seeds.
//
// Every (mission, planner, seed) is one child process `snbv_sil mission ... --out
// DIR/<mission>/<planner>/seed<k>`, J of them at a time. A run that fails (no summary) is
// reported and left out of the figures. The aggregation reads each run's summary.json and
// writes DIR/runs.csv (one line per run) and DIR/report.md; tools/plot_compare.py draws
// the time curves (the paper's Figure 3 shape) from the runs' timeseries.csv.

#include "compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "plots.hpp"
#include "process.hpp"
#include "snbv/sim_hil/bootstrap.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/version/cli.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kExitCollided = 3;  // `snbv_sil mission`: ran to the end, but the vehicle collided

// ---------------------------------------------------------------------------------------
// The paper's own figures (semantic_nbv_paper.tex, §4.3): Table 2 (directivity, mean ± std,
// measured "during the acquisition stage"), the text's final ROI reconstruction progress (the
// end of its Fig. 3 a/d, the normalised ROI reconstruction volume) and average ROI-to-full
// (volume) ratio. NaN: the paper gives none.
struct PaperFigures {
  const char* setting;         // the paper's name of the setting
  double directivity_mean[3];  // S-NBV, RH-NBV, Frontier
  double directivity_std[3];
  double final_roi_volume[3];  // fraction
  double mean_roi_to_full_volume[3];
  double upper_bin_fraction[3];  // share of the views in [0.5, 1] (the paper gives S-NBV's)
};
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
struct PaperEntry {
  const char* mission;
  PaperFigures figures;
};
constexpr PaperEntry kPaper[] = {
    {"collapsed_room",
     {"Collapsed Room",
      {0.90516, 0.44037, 0.02282},
      {0.04, 0.20, 0.34},
      {0.9903, 0.9786, 0.9858},
      {0.3268, 0.2174, 0.2228},
      {0.90, kNone, kNone}}},
    {"kitchen_dining",
     {"Kit & Din Room",
      {0.76042, 0.13461, 0.45207},
      {0.02, 0.15, 0.40},
      {0.9631, 0.9312, 0.9227},
      {0.5046, 0.2333, 0.3586},
      {0.83871, kNone, kNone}}},
    {"kitchen_dining_multi",
     {"K&D Multi-Obj",
      {0.64037, 0.10375, 0.12442},
      {0.2, 0.14, 0.26},
      {kNone, kNone, kNone},
      {kNone, kNone, kNone},
      {kNone, kNone, kNone}}},
};

const PaperFigures* paperFor(const std::string& mission) {
  for (const auto& e : kPaper) {
    if (mission == e.mission) return &e.figures;
  }
  return nullptr;
}

// The planner labels compare accepts (the mission file's names), how the report calls them
// and their column in the paper's figures (−1: the paper has none).
struct PlannerLabel {
  const char* name;
  const char* display;
  int paper_column;
};
constexpr PlannerLabel kPlanners[] = {{"snbv", "S-NBV", 0},
                                      {"snbv_random_yaw", "S-NBV random yaw", -1},
                                      {"rhnbv", "RH-NBV", 1},
                                      {"frontier", "Frontier", 2}};
constexpr const char* kBaselines[] = {"rhnbv", "frontier"};  // the paper's claims are against these
constexpr const char* kAblation = "snbv_random_yaw";

const PlannerLabel* plannerLabel(const std::string& planner) {
  for (const auto& p : kPlanners) {
    if (planner == p.name) return &p;
  }
  return nullptr;
}

int paperColumn(const std::string& planner) {
  const PlannerLabel* p = plannerLabel(planner);
  return p ? p->paper_column : -1;
}

const char* displayName(const std::string& planner) {
  const PlannerLabel* p = plannerLabel(planner);
  return p ? p->display : planner.c_str();
}

// summary.json, as snbv::sim::readSummaryJson reads it.
using JsonObject = snbv::sim::SummaryFields;

// ---------------------------------------------------------------------------------------
struct Run {
  std::string mission;       // name (file stem)
  std::string mission_path;  // file
  std::string planner;
  int seed = 0;
  fs::path dir;
  int exit_code = -1;
  double wall_s = 0.0;
  bool ok = false;      // summary.json read
  std::string problem;  // why not ok, or what went wrong
  JsonObject summary;
};

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNone;
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {  // population std over seeds, as the figures' bands
  if (v.size() < 2) return v.empty() ? kNone : 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

double meanOf(const JsonObject& o, const char* key) {
  const auto it = o.find(key);
  return it == o.end() ? kNone : mean(it->second.numbers);
}

// Mean of a per-target list over the targets that have a value (≥ 0; −1 is "never").
double meanOfMeasured(const JsonObject& o, const char* key) {
  const auto it = o.find(key);
  if (it == o.end()) return kNone;
  std::vector<double> v;
  for (const double x : it->second.numbers) {
    if (x >= 0.0) v.push_back(x);
  }
  return mean(v);
}

// Share of a directivity histogram's values in [0.5, 1]; NaN when it is empty.
double upperBinOf(const JsonObject& o, const std::string& key) {
  const auto h = o.find(key);
  if (h == o.end() || h->second.numbers.size() != 4) return kNone;
  const auto& n = h->second.numbers;
  const double total = n[0] + n[1] + n[2] + n[3];
  return total > 0.0 ? n[3] / total : kNone;
}

void pushIfMeasured(std::vector<double>* v, double x) {
  if (!std::isnan(x)) v->push_back(x);
}

std::string fmt(double v, int digits = 3) {
  if (std::isnan(v)) return "—";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string pm(const std::vector<double>& v, int digits = 3) {
  if (v.empty()) return "no data";
  return fmt(mean(v), digits) + " ± " + fmt(stddev(v), digits);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string quoteArg(const std::string& a) {
  if (a.find_first_of(" \t'\"$\\") == std::string::npos && !a.empty()) return a;
  std::string q = "'";
  for (const char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void printHelp() {
  std::printf(
      "Usage: snbv_sil compare [--missions a,b,c] [--planners snbv,snbv_random_yaw,rhnbv,frontier] [--seeds "
      "N]\n"
      "                        [--jobs J] [--duration S] [--out DIR] [--missions-dir DIR] [--no-plots]\n"
      "                        [--write-jobs FILE | --collect]\n"
      "\n"
      "Flies every mission with every planner and seeds 1..N (the same seeds for every planner),\n"
      "J runs at a time as child processes of `snbv_sil mission`, each into\n"
      "DIR/<mission>/<planner>/seed<k>/, then writes DIR/runs.csv, DIR/report.md and the\n"
      "figures DIR/fig3_<mission>.png (tools/plot_compare.py). A failed run is reported and left out.\n"
      "\n"
      "  --missions LIST     mission names in --missions-dir or YAML files\n"
      "                      (default collapsed_room,kitchen_dining,kitchen_dining_multi)\n"
      "  --planners LIST     default snbv,snbv_random_yaw,rhnbv,frontier (snbv_random_yaw: S-NBV with\n"
      "                      planning.yaw.choose off, the ablation of its yaw choice; no paper numbers)\n"
      "  --seeds N           seeds 1..N (default 5)\n"
      "  --jobs J            runs at a time (default: the available cores)\n"
      "  --duration S        override every mission's simulated duration [s] (quick runs)\n"
      "  --out DIR           default results/compare\n"
      "  --missions-dir DIR  default config/missions\n"
      "  --no-plots          no figures (neither per run nor of the comparison)\n"
      "  --write-jobs FILE   run nothing: write one shell line per run to FILE for GNU parallel\n"
      "                      (`parallel < FILE`; --sshlogin spreads them over hosts that share DIR and\n"
      "                      have this binary at the same path); each run leaves DIR/.../exit_status\n"
      "  --collect           run nothing: read the finished runs of the same flags from DIR (a run\n"
      "                      without exit_status is reported failed) and write the same report\n"
      "\n"
      "The report gives each difference of S-NBV against a baseline with its 90 %% bootstrap interval over\n"
      "the seeds; a claim of being ahead holds only when the interval excludes 0.\n"
      "\n"
      "Exit status: 0 every run succeeded, 1 some run failed (the report says which), 64 bad command "
      "line.\n");
}

int usage(const std::string& what) {
  return snbv::cli::usage("snbv_sil compare", what);
}

// ---------------------------------------------------------------------------------------
// The report.

struct Cell {  // one (mission, planner): the values over its successful seeds
  // Directivity (eq. 9): views after the pursued target's first detection, every view, and
  // the flown camera axis at 1 Hz after that detection; share of views in [0.5, 1].
  std::vector<double> directivity_detected, directivity, path_directivity, upper_bin_detected, upper_bin;
  std::vector<double> final_volume, final_coverage, final_progress;  // at the end, per run
  std::vector<double> volume_60s, coverage_60s;                      // 60 s after first detection
  std::vector<double> mean_ratio_surface, mean_ratio_volume;         // ROI-to-full, mean of the 1 Hz samples
  std::size_t runs = 0, ok = 0, found_all = 0, collisions = 0, limit_runs = 0;
  std::vector<std::vector<double>> detection;  // per target: times of the seeds that found it
  std::vector<double> first_detection;         // target 1's (the first pursued) detection times
};

// A directivity key's mean, or NaN when the run has no value counted in it.
double directivityOf(const JsonObject& s, const std::string& prefix) {
  return meanOf(s, (prefix + "_count").c_str()) > 0.0 ? meanOf(s, (prefix + "_mean").c_str()) : kNone;
}

void addDetections(const JsonObject& s, Cell* c) {
  const auto d = s.find("time_to_detection_s");
  if (d == s.end()) return;
  if (c->detection.size() < d->second.numbers.size()) c->detection.resize(d->second.numbers.size());
  bool all = !d->second.numbers.empty();
  for (std::size_t k = 0; k < d->second.numbers.size(); ++k) {
    const double t = d->second.numbers[k];
    if (t >= 0.0) c->detection[k].push_back(t);
    all = all && t >= 0.0;
  }
  c->found_all += all ? 1u : 0u;
}

Cell cellOf(const std::vector<Run>& runs, const std::string& mission, const std::string& planner) {
  Cell c;
  for (const Run& r : runs) {
    if (r.mission != mission || r.planner != planner) continue;
    ++c.runs;
    if (!r.ok) continue;
    ++c.ok;
    const JsonObject& s = r.summary;
    pushIfMeasured(&c.directivity_detected, directivityOf(s, "directivity_from_detection"));
    pushIfMeasured(&c.directivity, directivityOf(s, "directivity"));
    pushIfMeasured(&c.path_directivity, directivityOf(s, "path_directivity"));
    pushIfMeasured(&c.upper_bin_detected, upperBinOf(s, "directivity_from_detection_histogram"));
    pushIfMeasured(&c.upper_bin, upperBinOf(s, "directivity_histogram"));
    pushIfMeasured(&c.final_volume, meanOf(s, "final_roi_volume"));
    pushIfMeasured(&c.final_coverage, meanOf(s, "final_roi_surface_coverage"));
    pushIfMeasured(&c.final_progress, meanOf(s, "final_roi_progress"));
    pushIfMeasured(&c.volume_60s, meanOfMeasured(s, "roi_volume_60s_after_detection"));
    pushIfMeasured(&c.coverage_60s, meanOfMeasured(s, "roi_surface_coverage_60s_after_detection"));
    pushIfMeasured(&c.mean_ratio_surface, meanOf(s, "mean_roi_to_full_surface"));
    pushIfMeasured(&c.mean_ratio_volume, meanOf(s, "mean_roi_to_full_volume"));
    c.collisions += static_cast<std::size_t>(meanOf(s, "collisions"));
    c.limit_runs += meanOf(s, "limits_exceeded") > 0.5 ? 1u : 0u;
    addDetections(s, &c);
  }
  if (!c.detection.empty()) c.first_detection = c.detection[0];
  return c;
}

using PaperRow = const double (PaperFigures::*)[3];

// A claim of the paper, checked as S-NBV's mean against each baseline's: "ahead" claims
// (`at_least` false) hold only where the 90 % bootstrap interval of the difference over the
// seeds lies wholly on S-NBV's side of 0, so a difference the seeds' spread could produce is
// not called a win; "at least" claims (`at_least` true) hold when S-NBV's mean is no worse.
// `lower_better`: smaller is better (times). `paper` (may be null) is the paper's own figure
// of it, `paper_note` says which.
struct ClaimSpec {
  const char* what;
  std::vector<double> Cell::*field;
  bool at_least;
  int digits;
  PaperRow paper;
  const char* paper_note;
  bool lower_better = false;
};

constexpr double kIntervalLevel = 0.9;  // of every difference's bootstrap interval in the report

// "Δ d (90 %: lo … hi)" of S-NBV's values against another planner's.
std::string differenceText(const snbv::sim::DifferenceInterval& d, int digits) {
  return "Δ " + fmt(d.difference, digits) + " (" + fmt(100.0 * kIntervalLevel, 0) +
         " %: " + fmt(d.low, digits) + " … " + fmt(d.high, digits) + ")";
}

struct Claim {
  std::string setting, what, ours, paper, verdict;
  bool holds = false, checked = false;
};

std::string paperClaimText(const PaperFigures* pf, const ClaimSpec& spec) {
  std::string t = spec.paper_note;
  if (pf == nullptr || spec.paper == nullptr) return t.empty() ? "—" : t;
  std::string numbers;
  for (const char* p : {"snbv", "rhnbv", "frontier"}) {
    const double v = (pf->*spec.paper)[paperColumn(p)];
    if (!std::isnan(v))
      numbers += std::string(numbers.empty() ? "" : ", ") + displayName(p) + " " + fmt(v, spec.digits);
  }
  if (numbers.empty()) return t.empty() ? "—" : t;
  return numbers + (t.empty() ? "" : " " + t);
}

Claim claimOf(const std::string& setting, const ClaimSpec& spec, const std::map<std::string, Cell>& cells) {
  Claim c;
  c.setting = setting;
  c.what = spec.what;
  c.paper = paperClaimText(paperFor(setting), spec);
  const auto s = cells.find("snbv");
  if (s == cells.end() || (s->second.*spec.field).empty()) {
    c.ours = "no S-NBV data";
    c.verdict = "not checked";
    return c;
  }
  const std::vector<double>& our_values = s->second.*spec.field;
  const double ours = mean(our_values);
  c.ours = "S-NBV " + fmt(ours, spec.digits);
  bool holds = true, ahead_on_means = true, any = false;
  std::string missing;
  for (const char* b : kBaselines) {
    const auto it = cells.find(b);
    if (it == cells.end() || (it->second.*spec.field).empty()) {
      c.ours += std::string(", ") + displayName(b) + " no data";
      missing += std::string(missing.empty() ? "" : ", ") + displayName(b);
      continue;
    }
    any = true;
    const std::vector<double>& their_values = it->second.*spec.field;
    const double theirs = mean(their_values);
    const auto d = snbv::sim::bootstrapDifference(our_values, their_values, kIntervalLevel);
    c.ours += std::string(", ") + displayName(b) + " " + fmt(theirs, spec.digits) + " [" +
              differenceText(d, spec.digits) + "]";
    // Signed so that > 0 is S-NBV's advantage.
    const double gain = spec.lower_better ? -d.difference : d.difference;
    const double worst = spec.lower_better ? -d.high : d.low;
    const bool ahead = spec.at_least ? gain >= 0.0 : gain > 0.0;
    ahead_on_means = ahead_on_means && ahead;
    holds = holds && ahead && (spec.at_least || worst > 0.0);
  }
  c.checked = any;
  c.holds = any && holds;
  c.verdict = !any             ? "not checked (no baseline data)"
              : holds          ? "**holds**"
              : ahead_on_means ? "**not shown**: ahead on the means, but an interval spans 0"
                               : "**does not hold**";
  if (any && !missing.empty()) c.verdict += " (not checked against " + missing + ")";
  return c;
}

// The claims on the paper's metric forms (issue 14), then the same claims on our earlier forms.
const std::vector<ClaimSpec>& claimSpecs() {
  static const std::vector<ClaimSpec> specs{
      {"S-NBV ahead of both baselines in directivity from first detection", &Cell::directivity_detected,
       false, 3, &PaperFigures::directivity_mean, "(Table 2, \"during the acquisition stage\")"},
      {"S-NBV ahead of both baselines in mean ROI-to-full ratio (surfaces)", &Cell::mean_ratio_surface, false,
       4, &PaperFigures::mean_roi_to_full_volume, "(the paper's ratio is of volumes)"},
      {"S-NBV's final normalised ROI volume at least the baselines'", &Cell::final_volume, true, 4,
       &PaperFigures::final_roi_volume, "(§4.3 text, end of Fig. 3 a/d)"},
      {"S-NBV's final ROI surface coverage at least the baselines'", &Cell::final_coverage, true, 4, nullptr,
       ""},
      {"S-NBV ahead of both baselines 60 s after first detection: normalised ROI volume", &Cell::volume_60s,
       false, 4, nullptr,
       "at 60 s of flight, not after detection: 7–40 % ahead of RH-NBV, 3–12 % of Frontier (§4.3 text)"},
      {"S-NBV ahead of both baselines 60 s after first detection: ROI surface coverage", &Cell::coverage_60s,
       false, 4, nullptr, ""},
      {"S-NBV's first detection of target 1 no later than the baselines' [s]", &Cell::first_detection, true,
       0, nullptr, "(the paper gives no times)", true},
  };
  return specs;
}

const std::vector<ClaimSpec>& earlierClaimSpecs() {
  static const std::vector<ClaimSpec> specs{
      {"S-NBV ahead of both baselines in mean directivity (all views)", &Cell::directivity, false, 3,
       &PaperFigures::directivity_mean, "(Table 2)"},
      {"S-NBV ahead of both baselines in mean ROI-to-full ratio (volume)", &Cell::mean_ratio_volume, false, 4,
       &PaperFigures::mean_roi_to_full_volume, "(§4.3 text)"},
      {"S-NBV's final ROI progress (OCCUPIED share of all ROI surface voxels) at least the baselines'",
       &Cell::final_progress, true, 4, nullptr, ""},
  };
  return specs;
}

struct ClaimTable {
  std::vector<Claim> claims;
  std::size_t checked = 0, held = 0;
};

ClaimTable checkClaims(const std::vector<Run>& runs, const std::vector<std::string>& missions,
                       const std::vector<std::string>& planners, const std::vector<ClaimSpec>& specs) {
  ClaimTable t;
  for (const auto& m : missions) {
    std::map<std::string, Cell> cells;
    for (const auto& p : planners) cells[p] = cellOf(runs, m, p);
    for (const auto& spec : specs) t.claims.push_back(claimOf(m, spec, cells));
  }
  for (const auto& c : t.claims) {
    t.checked += c.checked ? 1u : 0u;
    t.held += c.holds ? 1u : 0u;
  }
  return t;
}

void writeClaims(std::ostringstream& md, const ClaimTable& t) {
  md << "| setting | claim | ours (mean over seeds) | the paper | verdict |\n|---|---|---|---|---|\n";
  for (const auto& c : t.claims) {
    md << "| " << c.setting << " | " << c.what << " | " << c.ours << " | " << c.paper << " | " << c.verdict
       << " |\n";
  }
  md << "\n";
}

// One figure column of a table: its header and the cell's values (mean ± std over seeds).
struct Column {
  const char* label;
  std::vector<double> Cell::*field;
};

// A table with a row per (setting, planner): each column's mean ± std over the seeds (times
// `scale`), then the paper's figure of the planner when `paper` is given.
void writeTable(std::ostringstream& md, const std::vector<Run>& runs,
                const std::vector<std::string>& missions, const std::vector<std::string>& planners,
                const char* title, const char* note, const std::vector<Column>& columns, int digits,
                double scale, PaperRow paper, PaperRow paper_std) {
  md << "## " << title << "\n\n" << note << "\n\n| setting | planner |";
  for (const auto& c : columns) md << " " << c.label << " |";
  if (paper) md << " the paper |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < columns.size() + (paper ? 1u : 0u); ++i) md << "---|";
  md << "\n";
  for (const auto& m : missions) {
    const PaperFigures* pf = paperFor(m);
    for (const auto& p : planners) {
      const Cell cell = cellOf(runs, m, p);
      md << "| " << m << (pf ? std::string(" (") + pf->setting + ")" : std::string()) << " | "
         << displayName(p) << " |";
      for (const auto& c : columns) {
        std::vector<double> v = cell.*(c.field);
        for (double& x : v) x *= scale;
        md << " " << pm(v, digits) << " |";
      }
      if (!paper) {
        md << "\n";
        continue;
      }
      const int col = paperColumn(p);
      if (pf && col >= 0 && !std::isnan((pf->*paper)[col])) {
        md << " " << fmt(scale * (pf->*paper)[col], digits);
        if (paper_std) md << " ± " << fmt((pf->*paper_std)[col], 2);
        md << " |\n";
      } else {
        md << " — |\n";
      }
    }
  }
  md << "\n";
}

// S-NBV against its ablation (the yaw choice off), per setting: both means and their difference.
void writeAblation(std::ostringstream& md, const std::vector<Run>& runs,
                   const std::vector<std::string>& missions) {
  struct Row {
    const char* what;
    std::vector<double> Cell::*field;
    int digits;
    double scale;
  };
  const Row rows[] = {{"directivity from first detection", &Cell::directivity_detected, 3, 1.0},
                      {"directivity, all views", &Cell::directivity, 3, 1.0},
                      {"directivity along the path (1 Hz)", &Cell::path_directivity, 3, 1.0},
                      {"views in [0.5, 1] from first detection [%]", &Cell::upper_bin_detected, 1, 100.0},
                      {"final normalised ROI volume [%]", &Cell::final_volume, 2, 100.0},
                      {"final ROI surface coverage [%]", &Cell::final_coverage, 2, 100.0},
                      {"normalised ROI volume 60 s after detection [%]", &Cell::volume_60s, 2, 100.0},
                      {"ROI surface coverage 60 s after detection [%]", &Cell::coverage_60s, 2, 100.0},
                      {"mean ROI-to-full ratio (surfaces)", &Cell::mean_ratio_surface, 4, 1.0}};
  md << "## What the yaw choice alone does: S-NBV against " << displayName(kAblation) << "\n\n"
     << "`" << kAblation
     << "` is S-NBV with `planning.yaw.choose = false` (every tree node keeps its uniformly "
     << "random yaw), everything else the same: planner file, missions, seeds. Not a planner of the paper, "
        "so "
     << "no paper numbers and not part of the claims. Mean ± std over the seeds; difference of the means.\n\n"
     << "| setting | figure | S-NBV | " << displayName(kAblation) << " | S-NBV − " << displayName(kAblation)
     << " |\n|---|---|---|---|---|\n";
  for (const auto& m : missions) {
    const Cell a = cellOf(runs, m, "snbv");
    const Cell b = cellOf(runs, m, kAblation);
    const auto scaled = [](std::vector<double> v, double k) {
      for (double& x : v) x *= k;
      return v;
    };
    for (const Row& r : rows) {
      const auto va = scaled(a.*(r.field), r.scale), vb = scaled(b.*(r.field), r.scale);
      md << "| " << m << " | " << r.what << " | " << pm(va, r.digits) << " | " << pm(vb, r.digits) << " | "
         << (va.empty() || vb.empty() ? "—" : fmt(mean(va) - mean(vb), r.digits)) << " |\n";
    }
    const auto first = [](const Cell& c) {
      return c.detection.empty() ? std::vector<double>{} : c.detection[0];
    };
    const auto da = first(a), db = first(b);
    md << "| " << m << " | first detection of target 1 [s] (found/seeds) | " << pm(da, 0) << " (" << da.size()
       << "/" << a.ok << ") | " << pm(db, 0) << " (" << db.size() << "/" << b.ok << ") | "
       << (da.empty() || db.empty() ? "—" : fmt(mean(da) - mean(db), 0)) << " |\n";
  }
  md << "\n";
}

std::string writeReport(const std::vector<Run>& runs, const std::vector<std::string>& missions,
                        const std::vector<std::string>& planners, int seeds, const std::string& command,
                        const std::string& duration, double wall_s, bool have_figures, const fs::path& out) {
  std::ostringstream md;
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::size_t failed = 0;
  for (const Run& r : runs) failed += r.ok ? 0u : 1u;

  md << "# S-NBV against RH-NBV and Frontier on the SIL scenes\n\n";
  md << "Made by\n\n```\n" << command << "\n```\n\n";
  md << when << "; " << runs.size() << " runs (" << missions.size() << " missions × " << planners.size()
     << " planners × seeds 1.." << seeds << ", the same seeds for every planner), " << failed << " failed; "
     << (wall_s >= 0.0 ? fmt(wall_s / 60.0, 1) + " min wall. "
                       : std::string("collected from a campaign's finished runs (`--collect`). "))
     << (duration.empty()
             ? std::string("Each mission's own simulated duration.")
             : "Simulated duration overridden to " + duration + " s (a quick run, not the paper's).")
     << "\n\n";
  md << "Ours: mean ± std over the seeds of each run's figure (a multi-target mission's per-target figures "
        "are averaged over its targets first). The paper's: its Table 2 and the numbers in its §4.3 text, "
        "one "
        "run each, in Gazebo; they are printed beside ours for reference, not as our results. The metrics "
        "are "
        "defined in the README (\"Keys of summary.json\").\n\n";

  // Claims.
  std::string found_note;
  for (const auto& m : missions) {
    const Cell c = cellOf(runs, m, "snbv");
    found_note += std::string(found_note.empty() ? "" : ", ") + m + " " +
                  (std::find(planners.begin(), planners.end(), "snbv") != planners.end()
                       ? std::to_string(c.found_all) + "/" + std::to_string(c.ok)
                       : std::string("—"));
  }
  const ClaimTable claims = checkClaims(runs, missions, planners, claimSpecs());
  const ClaimTable earlier = checkClaims(runs, missions, planners, earlierClaimSpecs());
  md << "## The paper's claims on our scenes\n\n";
  md << "On the paper's metric forms, against RH-NBV and Frontier (the ablation is not a baseline), from the "
        "runs "
        "below, seeds 1.."
     << seeds << " of every planner: **" << claims.held << " of " << claims.checked
     << "** checked claims hold. Each difference Δ (S-NBV − baseline, of the means over the seeds) comes "
        "with its "
        "90 % percentile bootstrap interval (10,000 resamples of each side's seeds); a claim that S-NBV is "
        "*ahead* holds only when every such interval lies on S-NBV's side of 0, and is \"not shown\" when it "
        "is "
        "ahead on the means alone. Claims of *at least* (no later) hold when S-NBV's mean is no worse. Each "
        "planner's \"60 s after first "
     << "detection\" is 60 s after its own first detection of the target (the final value when the planner "
        "ended the mission earlier; runs that never got there are left out).\n\n";
  md << "Runs in which S-NBV found every target: " << found_note
     << " (where it found none, the claims compare search-only flights).\n\n";
  writeClaims(md, claims);
  md << "The same claims on our earlier forms: **" << earlier.held << " of " << earlier.checked
     << "** hold.\n\n";
  writeClaims(md, earlier);

  writeTable(
      md, runs, missions, planners, "Table 2 shape: average perspective directivity",
      "Eq. 9 against the pursued target's ground truth; each run's mean over the views selected after that "
      "target's first detection (the paper measures \"during the acquisition stage\"; its Table 2 is "
      "printed beside this column), over all its selected views, and over the flown camera axis at 1 Hz "
      "after the detection.",
      {{"from first detection", &Cell::directivity_detected},
       {"all views", &Cell::directivity},
       {"path, 1 Hz", &Cell::path_directivity}},
      3, 1.0, &PaperFigures::directivity_mean, &PaperFigures::directivity_std);
  writeTable(
      md, runs, missions, planners, "Views with directivity in [0.5, 1] [%]",
      "Share of each run's selected views; the paper reports S-NBV's over its whole manoeuvre (90 % in "
      "Collapsed Room, 83.871 % in Kitchen and Dining).",
      {{"from first detection", &Cell::upper_bin_detected}, {"all views", &Cell::upper_bin}}, 1, 100.0,
      &PaperFigures::upper_bin_fraction, nullptr);
  writeTable(
      md, runs, missions, planners, "Final normalised ROI reconstruction volume [%]",
      "Observed (FREE or OCCUPIED) voxels of the ROI over the ROI's voxels, at the end (the paper's Fig. 3 "
      "a/d/g; its final values from the §4.3 text). The paper does not give the multi-object figures as "
      "numbers.",
      {{"normalised ROI volume", &Cell::final_volume}}, 2, 100.0, &PaperFigures::final_roi_volume, nullptr);
  writeTable(
      md, runs, missions, planners, "Final ROI surface coverage and ROI progress [%]",
      "Surface coverage: OCCUPIED voxels among the ROI's ground-truth surface voxels that a level camera "
      "somewhere in the flight volume could see at all (5 m, the depth camera's vertical field of view), "
      "over those. Progress (our earlier form): OCCUPIED share of all the ROI's ground-truth surface voxels. "
      "The paper has neither.",
      {{"surface coverage", &Cell::final_coverage}, {"ROI progress", &Cell::final_progress}}, 2, 100.0,
      nullptr, nullptr);
  writeTable(
      md, runs, missions, planners, "60 s after first detection [%]",
      "Normalised ROI volume and ROI surface coverage 60 s after the planner's own first detection of the "
      "target (the final value when the planner ended the mission earlier).",
      {{"normalised ROI volume", &Cell::volume_60s}, {"surface coverage", &Cell::coverage_60s}}, 2, 100.0,
      nullptr, nullptr);
  writeTable(
      md, runs, missions, planners, "Mean ROI-to-full reconstruction ratio",
      "Averaged over the mission's 1 Hz samples. Surfaces: OCCUPIED voxels in the ROI over OCCUPIED voxels "
      "in the map. Volume: observed voxels in the ROI over observed voxels in the map, the paper's form; "
      "its sentence lists RH-NBV and Frontier as \"0.2174, 0.2333 and 0.2228, 0.3586, respectively\", read "
      "here as RH-NBV (Collapsed Room, Kitchen) = 0.2174, 0.2333 and Frontier = 0.2228, 0.3586.",
      {{"surfaces", &Cell::mean_ratio_surface}, {"volume", &Cell::mean_ratio_volume}}, 4, 1.0,
      &PaperFigures::mean_roi_to_full_volume, nullptr);

  if (std::find(planners.begin(), planners.end(), "snbv") != planners.end() &&
      std::find(planners.begin(), planners.end(), kAblation) != planners.end()) {
    writeAblation(md, runs, missions);
  }

  // Detection, safety.
  md << "## Time to first detection and safety\n\nDetection: the map holds ≥ 5 confident OCCUPIED voxels of "
        "the target's class in its ROI; mean ± std over the seeds that found it (found/seeds), per target in "
        "order. Collisions: events summed over the seeds; limits: runs whose flown state exceeded a Table 1 "
        "limit.\n\n";
  md << "| setting | planner | runs ok | found all targets | first detection [s] | collisions | limit "
        "violations |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& m : missions) {
    for (const auto& p : planners) {
      const Cell c = cellOf(runs, m, p);
      std::string det;
      for (std::size_t k = 0; k < c.detection.size(); ++k) {
        det += (k ? " / " : "") + (c.detection[k].empty() ? std::string("never") : pm(c.detection[k], 0)) +
               " (" + std::to_string(c.detection[k].size()) + "/" + std::to_string(c.ok) + ")";
      }
      md << "| " << m << " | " << displayName(p) << " | " << c.ok << "/" << c.runs << " | " << c.found_all
         << "/" << c.ok << " | " << (det.empty() ? "—" : det) << " | " << c.collisions << " | "
         << c.limit_runs << " |\n";
    }
  }
  md << "\n";

  md << "## Figures (the paper's Figure 3 shape)\n\n";
  if (have_figures) {
    md << "Normalised ROI volume and ROI-to-full volume ratio over time, one curve per planner (mean over "
          "seeds, band ± std), and the directivity distribution of all views, per setting:\n\n";
    for (const auto& m : missions) {
      if (fs::exists(out / ("fig3_" + m + ".png"))) md << "![" << m << "](fig3_" << m << ".png)\n\n";
    }
    if (fs::exists(out / "fig3.png")) md << "All settings in one figure: [fig3.png](fig3.png).\n\n";
    md << "Seed 1 of every planner over the floor plan (the paper's Figure 2 shape):";
    for (const auto& m : missions) {
      const std::string f = "trajectories_" + m + ".png";
      if (fs::exists(out / f)) md << " [" << m << "](" << f << ")";
    }
    md << ".\n\n";
  } else {
    md << "Not drawn (no python3 with matplotlib, or --no-plots).\n\n";
  }

  md << "## Runs\n\n| mission | planner | seed | status | wall [s] | folder |\n|---|---|---|---|---|---|\n";
  for (const Run& r : runs) {
    md << "| " << r.mission << " | " << displayName(r.planner) << " | " << r.seed << " | "
       << (r.ok ? (r.exit_code == 0 ? std::string("ok") : "ok, " + r.problem) : "**failed**: " + r.problem)
       << " | " << fmt(r.wall_s, 0) << " | " << fs::relative(r.dir, out).string() << " |\n";
  }
  return md.str();
}

// One line per run: what ran, and its figures of the report (means over a run's targets;
// empty when the run has none), for tools/plot_compare.py and any other analysis.
void writeRunsCsv(const std::vector<Run>& runs, const fs::path& out_dir) {
  struct Figure {
    const char* column;
    double (*of)(const JsonObject&);
  };
  static const Figure figures[] = {
      {"directivity_from_detection_mean",
       [](const JsonObject& s) { return directivityOf(s, "directivity_from_detection"); }},
      {"directivity_mean", [](const JsonObject& s) { return directivityOf(s, "directivity"); }},
      {"path_directivity_mean", [](const JsonObject& s) { return directivityOf(s, "path_directivity"); }},
      {"final_roi_volume", [](const JsonObject& s) { return meanOf(s, "final_roi_volume"); }},
      {"final_roi_surface_coverage",
       [](const JsonObject& s) { return meanOf(s, "final_roi_surface_coverage"); }},
      {"final_roi_progress", [](const JsonObject& s) { return meanOf(s, "final_roi_progress"); }},
      {"roi_volume_60s_after_detection",
       [](const JsonObject& s) { return meanOfMeasured(s, "roi_volume_60s_after_detection"); }},
      {"roi_surface_coverage_60s_after_detection",
       [](const JsonObject& s) { return meanOfMeasured(s, "roi_surface_coverage_60s_after_detection"); }},
      {"mean_roi_to_full_surface", [](const JsonObject& s) { return meanOf(s, "mean_roi_to_full_surface"); }},
      {"mean_roi_to_full_volume", [](const JsonObject& s) { return meanOf(s, "mean_roi_to_full_volume"); }},
      {"time_to_detection_s", [](const JsonObject& s) { return meanOfMeasured(s, "time_to_detection_s"); }},
  };
  std::ofstream csv(out_dir / "runs.csv");
  csv << "mission,planner,seed,ok,exit_code,wall_s,dir";
  for (const auto& f : figures) csv << "," << f.column;
  csv << "\n";
  for (const Run& r : runs) {
    csv << r.mission << "," << r.planner << "," << r.seed << "," << (r.ok ? 1 : 0) << "," << r.exit_code
        << "," << fmt(r.wall_s, 1) << "," << fs::relative(r.dir, out_dir).string();
    for (const auto& f : figures) {
      const double v = r.ok ? f.of(r.summary) : kNone;
      csv << ",";
      if (!std::isnan(v)) csv << fmt(v, 6);
    }
    csv << "\n";
  }
}

// A finished run's record in its folder: "<exit code> <wall ms>", written by compare's own
// loop and by each line of a job list (--write-jobs), and read back by --collect.
constexpr const char* kExitStatusFile = "exit_status";

void writeExitStatus(const Run& r) {
  std::ofstream(r.dir / kExitStatusFile) << r.exit_code << " " << std::llround(r.wall_s * 1000.0) << "\n";
}

// The mission command line of a run, as compare starts it and a job list spells it.
std::vector<std::string> missionArgs(const std::string& self, const Run& r, const std::string& duration,
                                     bool plots) {
  std::vector<std::string> args{self,        "mission",     "--mission", r.mission_path,
                                "--planner", r.planner,     "--seed",    std::to_string(r.seed),
                                "--out",     r.dir.string()};
  if (!duration.empty()) {
    args.push_back("--duration");
    args.push_back(duration);
  }
  if (!plots) args.push_back("--no-plots");
  return args;
}

// A run that ended with `code` after `wall_s`: its summary read, or why not.
void finishRun(Run* r, int code, double wall_s) {
  r->exit_code = code;
  r->wall_s = wall_s;
  std::ifstream in(r->dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = (code == 0 || code == kExitCollided) ? snbv::sim::readSummaryJson(text.str()) : std::nullopt;
  if (parsed) {
    r->ok = true;
    r->summary = std::move(*parsed);
    if (code == kExitCollided) r->problem = "collided";
  } else {
    r->problem = code != 0 && code != kExitCollided
                     ? "exit " + std::to_string(code) + ", see " + (r->dir / "run.log").string()
                     : "no readable summary.json";
  }
}

// One shell line per run for GNU parallel (`parallel < FILE`, with `--sshlogin` for other
// hosts that share the results folder and have the binary at the same path): absolute paths,
// the run's folder made afresh, its log and its exit status written into it.
bool writeJobList(const std::string& file, const std::string& self, const std::vector<Run>& runs,
                  const std::string& duration, bool plots) {
  std::ofstream out(file);
  for (const Run& r : runs) {
    const std::string dir = quoteArg(r.dir.string());
    std::string cmd;
    for (const auto& a : missionArgs(self, r, duration, plots)) cmd += (cmd.empty() ? "" : " ") + quoteArg(a);
    out << "rm -rf " << dir << " && mkdir -p " << dir << " && s=$(date +%s%N) && { " << cmd << " > "
        << quoteArg((r.dir / "run.log").string())
        << " 2>&1; rc=$?; e=$(date +%s%N); echo \"$rc $(((e - s) / 1000000))\" > "
        << quoteArg((r.dir / kExitStatusFile).string()) << "; exit $rc; }\n";
  }
  out.flush();
  return static_cast<bool>(out);
}

// --collect: a run's exit status and summary from its folder; a run without a status has not
// finished (or never ran) and is reported failed.
void collectRun(Run* r) {
  std::ifstream in(r->dir / kExitStatusFile);
  long long code = -1, wall_ms = -1;
  if (!(in >> code >> wall_ms) || wall_ms < 0) {
    r->problem =
        "no " + std::string(kExitStatusFile) + " in " + r->dir.string() + ": not run or not finished";
    return;
  }
  finishRun(r, static_cast<int>(code), static_cast<double>(wall_ms) / 1000.0);
}

// Every run as a child process, `jobs` at a time; returns the wall time [s].
double runChildren(const std::string& self, std::vector<Run>* runs, std::size_t missions,
                   std::size_t planners, int seeds, int jobs, const std::string& duration, bool plots,
                   const std::string& out_dir) {
  std::printf("compare: %zu runs (%zu missions x %zu planners x %d seeds), %d at a time, into %s/\n",
              runs->size(), missions, planners, seeds, jobs, out_dir.c_str());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> running;
  std::vector<std::chrono::steady_clock::time_point> started(runs->size());
  std::size_t next = 0, finished = 0;
  while (next < runs->size() || !running.empty()) {
    while (next < runs->size() && static_cast<int>(running.size()) < jobs) {
      Run& r = (*runs)[next];
      std::error_code ec;
      fs::remove_all(r.dir, ec);
      fs::create_directories(r.dir, ec);
      std::string error;
      const pid_t pid =
          spawnChild(missionArgs(self, r, duration, plots), (r.dir / "run.log").string(), &error);
      started[next] = std::chrono::steady_clock::now();
      if (pid < 0) {
        r.problem = "not started: " + error;
        ++finished;
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) continue;
    int code = -1;
    const pid_t done = waitChild(-1, &code);
    const auto it = running.find(done);
    if (done < 0 || it == running.end()) break;
    const std::size_t index = it->second;
    Run& r = (*runs)[index];
    running.erase(it);
    finishRun(&r, code,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started[index]).count());
    writeExitStatus(r);
    ++finished;
    std::printf("  [%zu/%zu] %-22s %-15s seed %d: %s (%.0f s wall)\n", finished, runs->size(),
                r.mission.c_str(), r.planner.c_str(), r.seed,
                r.ok ? (code == 0 ? "ok" : "ok, collided") : ("FAILED: " + r.problem).c_str(), r.wall_s);
    std::fflush(stdout);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int compareCommand(int argc, char** argv) {
  std::vector<std::string> missions{"collapsed_room", "kitchen_dining", "kitchen_dining_multi"};
  std::vector<std::string> planners{"snbv", "snbv_random_yaw", "rhnbv", "frontier"};
  int seeds = 5;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string duration;
  std::string out_dir = "results/compare";
  std::string missions_dir = "config/missions";
  std::string command = "snbv_sil compare";
  for (int i = 2; i < argc; ++i) command += " " + quoteArg(argv[i]);

  std::string missions_list, planners_list, jobs_file;
  bool no_plots = false, collect = false;
  CLI::App app{"S-NBV against the baselines", "snbv_sil compare"};
  app.add_option("--missions", missions_list);
  app.add_option("--planners", planners_list);
  app.add_option("--seeds", seeds)->check(CLI::Range(1, 1000));
  app.add_option("--jobs", jobs)->check(CLI::Range(1, 1000));
  app.add_option("--duration", duration)->check(snbv::cli::finiteIn(0.0, 1e9, "s"));
  app.add_option("--out", out_dir);
  app.add_option("--missions-dir", missions_dir);
  app.add_flag("--no-plots", no_plots);
  auto* write_jobs_opt = app.add_option("--write-jobs", jobs_file);
  app.add_flag("--collect", collect)->excludes(write_jobs_opt);
  if (const auto status = snbv::cli::parse(app, argc - 1, argv + 1, printHelp)) return *status;
  if (app.count("--missions") > 0) missions = splitList(missions_list);
  if (app.count("--planners") > 0) planners = splitList(planners_list);
  const bool plots = !no_plots;
  if (missions.empty() || planners.empty()) return usage("empty --missions or --planners");
  for (const auto& p : planners) {
    if (plannerLabel(p) == nullptr) {
      return usage("unknown planner '" + p + "' (snbv, snbv_random_yaw, rhnbv, frontier)");
    }
  }

  // Runs, missions resolved and checked first (a typo fails now, not after an hour).
  const std::string self = selfExecutable(argv[0]);
  std::vector<Run> runs;
  for (const auto& m : missions) {
    const bool is_file = m.find('/') != std::string::npos || m.ends_with(".yaml");
    const fs::path path = fs::absolute(is_file ? fs::path(m) : fs::path(missions_dir) / (m + ".yaml"));
    const std::string name = path.stem().string();
    std::string error;
    const pid_t pid =
        spawnChild({self, "mission", "--check", "--mission", path.string()}, "/dev/null", &error);
    int code = -1;
    if (pid < 0 || waitChild(pid, &code) < 0 || code != 0) {
      std::fprintf(stderr,
                   "snbv_sil compare: mission '%s' (%s) does not validate; run `snbv_sil mission --check "
                   "--mission %s` to see why\n",
                   m.c_str(), path.c_str(), path.c_str());
      return 2;
    }
    for (const auto& p : planners) {
      for (int k = 1; k <= seeds; ++k) {
        Run r;
        r.mission = name;
        r.mission_path = path.string();
        r.planner = p;
        r.seed = k;
        r.dir = fs::absolute(fs::path(out_dir) / name / p / ("seed" + std::to_string(k)));
        runs.push_back(r);
      }
    }
  }
  std::vector<std::string> mission_names;
  for (const Run& r : runs) {
    if (std::find(mission_names.begin(), mission_names.end(), r.mission) == mission_names.end()) {
      mission_names.push_back(r.mission);
    }
  }

  if (!jobs_file.empty()) {
    if (!writeJobList(jobs_file, self, runs, duration, plots)) {
      std::fprintf(stderr, "snbv_sil compare: cannot write the job list %s\n", jobs_file.c_str());
      return 2;
    }
    std::printf(
        "compare: %zu jobs (%zu missions x %zu planners x %d seeds) written to %s\n"
        "run them with GNU parallel, e.g. `parallel --joblog %s/joblog < %s` (add --sshlogin for other "
        "hosts that share %s/), then collect them with the same flags and --collect\n",
        runs.size(), mission_names.size(), planners.size(), seeds, jobs_file.c_str(), out_dir.c_str(),
        jobs_file.c_str(), out_dir.c_str());
    return 0;
  }
  double wall_s = -1.0;  // collected campaigns have no wall time of their own
  if (collect) {
    for (Run& r : runs) collectRun(&r);
  } else {
    wall_s = runChildren(self, &runs, mission_names.size(), planners.size(), seeds, jobs, duration, plots,
                         out_dir);
  }

  writeRunsCsv(runs, fs::path(out_dir));
  bool figures = false;
  if (plots) {
    figures = runPlotScript("plot_compare.py", {out_dir}, (fs::path(out_dir) / "plots.log").string());
  }
  const std::string report = writeReport(runs, mission_names, planners, seeds, command, duration, wall_s,
                                         figures, fs::path(out_dir));
  std::ofstream(fs::path(out_dir) / "report.md") << report;

  std::size_t failed = 0;
  for (const Run& r : runs) failed += r.ok ? 0u : 1u;
  std::printf("\ncompare: %zu runs, %zu failed", runs.size(), failed);
  if (wall_s >= 0.0) std::printf(", %.1f min wall", wall_s / 60.0);
  std::printf("\n");
  // The claims' section, so the verdict shows without opening the report.
  const std::size_t a = report.find("## The paper's claims");
  const std::size_t b = report.find("## Table 2");
  if (a != std::string::npos && b != std::string::npos) std::printf("\n%s", report.substr(a, b - a).c_str());
  std::printf("report: %s/report.md%s\n", out_dir.c_str(),
              figures ? (", figures: " + out_dir + "/fig3*.png").c_str() : "");
  return failed == 0 ? 0 : 1;
}
