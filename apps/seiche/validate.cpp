// `seiche validate [NAME...] [--quick]`: runs the registered validation cases, each at three or
// more resolutions, and writes report.md, the raw CSVs (data/), the figures (plots/, made by
// validation/plot.py with /usr/bin/python3) and checks.csv into the report folder.

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

#include "seiche/core/isa.hpp"
#include "commands.hpp"
#include "seiche/core/config.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"

namespace seiche::app {

namespace fs = std::filesystem;
using namespace seiche::validation;

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) return line.substr(c + 2);
    }
  return "unknown CPU";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p);
  out << s;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string csv_field(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

}  // namespace

int validate(const ValidateOptions& o) {
  const auto all = registered_cases();
  if (o.list) {
    for (const auto& c : all) fmt::print("{:<20} {}\n", c.name, c.title);
    return 0;
  }
  std::vector<CaseEntry> selected;
  if (o.names.empty()) {
    selected = all;
  } else {
    for (const auto& n : o.names) {
      auto it = std::find_if(all.begin(), all.end(), [&](const CaseEntry& c) { return c.name == n; });
      if (it == all.end()) {
        std::string names;
        for (const auto& c : all) names += " " + c.name;
        fmt::print(stderr, "seiche validate: no case '{}'; the cases are:{}\n", n, names);
        return 2;
      }
      selected.push_back(*it);
    }
  }

  Context ctx;
  ctx.root = fs::absolute(o.root.empty() ? fs::path(SEICHE_VALIDATION_DIR) : fs::path(o.root));
  if (!fs::exists(ctx.root / "cases") || !fs::exists(ctx.root / "data")) {
    fmt::print(stderr, "seiche validate: {} has no cases/ and data/ folders (use --root)\n", ctx.root.string());
    return 2;
  }
  ctx.report_dir = fs::absolute(o.output.empty() ? ctx.root / "report" : fs::path(o.output));
  ctx.quick = o.quick;
  ctx.threads = o.threads;
  ctx.formulations = o.formulations;
  ctx.level_budget_seconds = 60 * o.level_budget_minutes;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  fs::remove_all(ctx.report_dir / "plots");
  fs::remove_all(ctx.report_dir / "data");
  fs::create_directories(ctx.report_dir / "plots");
  fs::create_directories(ctx.report_dir / "data");
  fmt::print("seiche validate: {} case(s), {} run, {} thread(s) -> {}\n", selected.size(), o.quick ? "quick" : "full",
             omp_get_max_threads(), ctx.report_dir.string());
  std::fflush(stdout);

  const std::string preamble_head = fmt::format(
      "# Seiche validation report\n\n"
      "Made by `{}` (Seiche {}, {} precision, built for {}) on {}, {} OpenMP thread(s), {}. {} run.\n\n"
      "Reference data: `validation/data/` (each file names its source in its header). Formulas: "
      "`validation/data/analytical_solutions.md`. Case files: `validation/cases/`; the keys each formulation changes in them: "
      "`validation/formulations/`; comparison modules: "
      "`src/seiche/validation/cases/`. Raw CSVs of this run: `data/`.\n\n"
      "Error norms over N samples, relative to the reference scale named per case: L1 = sum|e|/N, "
      "L2 = sqrt(sum e^2/N), Linf = max|e|. Observed order between successive levels: p = ln(E_coarse/E_fine)/ln r. "
      "Grid convergence index of a scalar f over the three finest levels (Roache 1994): p = ln((f3 - f2)/(f2 - f1))/ln r, "
      "GCI_fine = 1.25 |(f2 - f1)/f1| / (r^p - 1), with the asymptotic-range ratio GCI_23/(r^p GCI_12) (1 in the "
      "asymptotic range).\n",
      o.command_line, SEICHE_VERSION, precision_name, compiled_isa(), utc_now(), omp_get_max_threads(), cpu_model(),
      o.quick ? "Quick (coarse resolutions only)" : "Full");

  std::vector<CaseReport> reports;
  Stopwatch total;
  auto write_report = [&](const std::string& extra) {
    const std::string pre = preamble_head + fmt::format("\nTotal wall time: {}.\n", fmt_secs(total.seconds())) + extra;
    write_text(ctx.report_dir / "report.md", render_report(reports, pre, o.quick));
    write_text(ctx.report_dir / "plots.json", figures_json(reports));
    std::string csv = "case,check,kind,criterion,measured,pass\n";
    for (const auto& r : reports)
      for (const auto& c : r.checks)
        csv += fmt::format("{},{},{},{},{},{}\n", r.name, csv_field(c.what),
                           c.kind == CheckKind::Threshold ? "threshold" : "sanity", csv_field(c.criterion),
                           csv_field(c.value), c.pass ? 1 : 0);
    write_text(ctx.report_dir / "checks.csv", csv);
  };

  for (const auto& entry : selected) {
    CaseReport rep;
    rep.name = entry.name;
    rep.title = entry.title;
    fmt::print("== {} ({})\n", entry.title, entry.name);
    std::fflush(stdout);
    Stopwatch sw;
    try {
      entry.run(ctx, rep);
    } catch (const std::exception& e) {
      rep.error = e.what();
      fmt::print(stderr, "[{}] error: {}\n", entry.name, e.what());
    }
    rep.wall_seconds = sw.seconds();
    if (rep.checks.empty() && rep.error.empty() && !o.formulations.empty()) {
      // --formulation named no part of this case (dbc is the Lobovsky dam break's alone): say so.
      std::string names;
      for (const auto& f : o.formulations) names += (names.empty() ? "" : " ") + f;
      const std::string why = fmt::format("This case has no part among `--formulation {}`: nothing of it was run.", names);
      rep.text(why + "\n");
      fmt::print(stderr, "[{}] {}\n", entry.name, why);
    }
    int missed = 0, failed = 0;
    for (const auto& c : rep.checks) {
      if (c.pass) continue;
      (c.kind == CheckKind::Threshold ? missed : failed)++;
    }
    fmt::print("== {}: {} check(s), {} sanity failure(s), {} threshold(s) not met{}, {}\n", entry.name,
               rep.checks.size(), failed, missed, o.quick ? " (not judged in a quick run)" : "",
               fmt_secs(rep.wall_seconds));
    std::fflush(stdout);
    reports.push_back(std::move(rep));
    write_report("");
  }

  // Figures.
  std::string plot_note;
  if (o.plots) {
    const fs::path script = ctx.root / "plot.py";
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}'", script.string(), ctx.report_dir.string());
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      plot_note = fmt::format("\n**The figures could not be made** (`{}` exited with {}).\n", cmd, rc);
      fmt::print(stderr, "seiche validate: plotting failed ({}): {}\n", rc, cmd);
    }
  } else {
    plot_note = "\nFigures were not made (--no-plots).\n";
  }
  write_report(plot_note);

  bool sanity_failed = false, threshold_missed = false;
  for (const auto& r : reports) {
    sanity_failed = sanity_failed || r.sanity_failed();
    for (const auto& c : r.checks) threshold_missed = threshold_missed || (c.kind == CheckKind::Threshold && !c.pass);
  }
  fmt::print("Report: {} ({}).\n", (ctx.report_dir / "report.md").string(), fmt_secs(total.seconds()));
  if (sanity_failed) {
    fmt::print(stderr, "seiche validate: a sanity check failed or a case did not complete (see the report)\n");
    return 1;
  }
  if (!plot_note.empty() && o.plots) return 1;
  if (o.strict && !o.quick && threshold_missed) {
    fmt::print(stderr, "seiche validate: thresholds missed (--strict)\n");
    return 1;
  }
  return 0;
}

}  // namespace seiche::app
