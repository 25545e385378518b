// scn report: results folder → report.html (and, with --vtk, a VTK series for ParaView).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/report/report.hpp"
#include "scn/report/model_json.hpp"

namespace scn::cli {

int report(const ReportOptions& o, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (report::is_sweep_folder(o.dir)) {
      report::SweepPageOptions so;
      so.rows = o.rows;
      so.cols = o.cols;
      so.title = fs::path(o.dir).filename().string();
      const report::Json sweep = report::read_sweep(o.dir);
      const std::string html = report::sweep_page_html(sweep, so);
      const std::string path = o.output.empty() ? (fs::path(o.dir) / "report.html").string() : o.output;
      std::ofstream f(path, std::ios::binary);
      if (!f || !(f << html)) {
        err << "scn report: error: cannot write '" << path << "'\n";
        return 1;
      }
      out << path << ": the operability page of " << sweep["cases"].size() << " cases\n";
      return 0;
    }
    if (!o.rows.empty() || !o.cols.empty()) {
      err << "scn report: error: --rows and --cols are for a sweep folder; " << o.dir << " has no sweep.json\n";
      return 1;
    }
    report::Results r = report::read_results(o.dir);
    if (!r.model.is_object() && !o.scenario.empty()) {
      const auto plugins = load_plugins(o.plugin_path);
      print_report(plugins->report, err);
      dsl::LoadOptions lo;
      lo.manifests = &plugins->manifests;
      const dsl::LoadResult loaded = dsl::load_file(o.scenario, lo);
      for (const auto& d : loaded.diagnostics.all()) err << dsl::format_text(loaded.sources, d);
      if (loaded.unreadable || loaded.diagnostics.error_count() > 0) {
        err << "scn report: " << o.scenario << ": cannot take the model from it (see `scn lint " << o.scenario << "`)\n";
        return 1;
      }
      r.model = report::Json::parse(runtime::model_json(runtime::describe_model(loaded.doc)));
    }
    if (!r.model.is_object()) {
      err << "scn report: warning: " << o.dir << " has no model.json: bodies are drawn as markers, wires and "
          << "trigger edges are left out (give --scenario FILE)\n";
    }
    report::PageOptions po;
    po.assets_dir = report::find_assets();
    const std::string html = report::page_html(r, po);
    const std::string path = o.output.empty() ? (fs::path(o.dir) / "report.html").string() : o.output;
    {
      std::ofstream f(path, std::ios::binary);
      if (!f || !(f << html)) {
        err << "scn report: error: cannot write '" << path << "'\n";
        return 1;
      }
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << path << ": " << html.size() / 1024 << " KiB, " << r.series.rows() << " samples, " << secs << " s\n";
    if (!o.vtk_dir.empty()) {
      const report::VtkSummary v = report::write_vtk(r, o.vtk_dir, o.vtk_frames);
      out << v.pvd << ": " << v.frames << " frames (open it in ParaView)\n";
    }
  } catch (const report::ReportError& e) {
    err << "scn report: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "scn report: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace scn::cli
