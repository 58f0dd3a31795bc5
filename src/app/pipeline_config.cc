#include "src/app/pipeline_config.h"

#include <fmt/format.h>

#include <string_view>

#include "src/io/yaml_reader.h"

namespace ninatune::app {
namespace {

// The files a list names, each resolved against the pipeline file's directory and checked
// now (io::ReferencedFile), so that a missing one is an error at its line before any stage.
std::vector<std::string> ExistingFiles(const io::YamlNode& node, std::string_view what) {
  std::vector<std::string> paths;
  for (const io::YamlNode& e : node.Elements()) paths.push_back(io::ReferencedFile(e, what));
  return paths;
}

}  // namespace

PipelineConfig LoadPipelineConfig(const std::string& path) {
  const io::YamlNode root = io::YamlNode::LoadFile(path);
  root.ExpectKeys({"pipeline"});
  const io::YamlNode p = root.Get("pipeline");
  p.ExpectKeys({"identify", "tune", "verify", "export"});
  PipelineConfig c;
  c.source = path;

  const io::YamlNode id = p.Get("identify");
  id.ExpectKeys({"model", "logs", "validate", "spec", "method", "gear_ratio"});
  if (id.Has("model")) c.model = id.Get("model").AsChoice({"rig", "rigid_axis"});
  c.logs = ExistingFiles(id.Get("logs"), "a rig log (CSV)");
  if (c.logs.empty()) id.Get("logs").Fail("expected at least one estimation log");
  if (id.Has("validate")) c.validation_logs = ExistingFiles(id.Get("validate"), "a rig log (CSV)");
  if (id.Has("spec")) c.spec = io::ReferencedFile(id.Get("spec"), "an experiment spec (YAML)");
  if (id.Has("method")) c.method = id.Get("method").AsChoice({"output_error", "equation_error"});
  c.gear_ratio = id.FindDouble("gear_ratio", io::NumberRule::Positive());

  const io::YamlNode tune = p.Get("tune");
  tune.ExpectKeys({"problem", "max_evals", "seed"});
  c.tune_problem = io::ReferencedFile(tune.Get("problem"), "a tuning problem (YAML)");
  if (tune.Has("max_evals")) c.max_evals = tune.Get("max_evals").AsInt(1);
  if (tune.Has("seed")) c.seed = tune.Get("seed").AsUint64();

  if (const auto v = p.Find("verify")) {
    v->ExpectKeys({"problem", "sample_time"});
    if (v->Has("problem")) c.verify_problem = io::ReferencedFile(v->Get("problem"), "a tuning problem (YAML)");
    c.sample_time = v->FindDouble("sample_time", io::NumberRule::Positive());
  }

  c.export_formats = {tuners::ExportFormat::kYaml};
  if (const auto e = p.Find("export")) {
    e->ExpectKeys({"formats"});
    if (e->Has("formats")) {
      c.export_formats.clear();
      for (const io::YamlNode& f : e->Get("formats").Elements()) {
        const auto format =
            static_cast<tuners::ExportFormat>(f.AsChoiceIndex(tuners::kExportFormatNames));
        for (const tuners::ExportFormat seen : c.export_formats) {
          if (seen == format) {
            f.Fail(fmt::format("the format '{}' is listed twice", tuners::ExportFormatName(format)));
          }
        }
        c.export_formats.push_back(format);
      }
      if (c.export_formats.empty()) e->Get("formats").Fail("expected at least one format");
    }
  }
  return c;
}

}  // namespace ninatune::app
