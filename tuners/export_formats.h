// Export of a gains file to a controller configuration (DESIGN.md section 8):
//
//   yaml       ninatune's own gains file (section 9), with the export provenance block
//   json       {"provenance": {...}, "stability": {...}, "controller": {...}}
//   c-header   a `static const` struct plus a static inline accessor; compiles with
//              -Wall -Werror as C99 and as C++ (the accessor keeps the constant "used", so C's
//              -Wunused-const-variable stays quiet); doubles as 17 significant digits
//   ros2       ros2_control-style parameters YAML: <node>: {ros__parameters: {...}}
//
// Every format carries a provenance block (the gains file's own, plus what export adds: the
// source file and its hash, the format, the Theorem-2 verdict it exported under) and writes
// every double so that it reads back to the same bits (tested per format).
// Thread safety: pure functions.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "src/io/gains_file.h"
#include "src/io/json_value.h"

namespace ninatune::tuners {

enum class ExportFormat { kYaml, kJson, kCHeader, kRos2 };
// The one table of the formats' names, in enum order: `export --format` and its help, the
// pipeline's `export.formats`, the messages and the provenance blocks all spell them from here.
inline constexpr std::array<std::string_view, 4> kExportFormatNames = {"yaml", "json",
                                                                      "c-header", "ros2"};
// The controller itself as C99 (tuners/c_controller_export.h): two files in a directory, so
// not an ExportFormat, but `export --format` takes it after the file formats.
inline constexpr std::string_view kCControllerFormatName = "c-controller";

std::string_view ExportFormatName(ExportFormat format);
// `names` as a list for a message or a help text: "yaml, json, c-header or ros2".
std::string ChoiceList(std::span<const std::string_view> names);

// One of kExportFormatNames; throws core::InputError (key --format) for anything else.
ExportFormat ParseExportFormat(const std::string& name);

struct ExportInfo {
  std::string source_path;       // the gains file exported
  std::string source_hash;       // HashText of its contents
  std::string toolkit_version;
  std::string verification;      // e.g. "stability block: holds" or "forced"
};

// InputError (exit 2, naming `controller.type` in `source`) unless `format` can hold the
// gains' controller: json, c-header and ros2 hold NINA gains only, yaml any controller.
void RequireExportable(const io::GainsFile& gains, ExportFormat format, const std::string& source);

std::string FormatExport(const io::GainsFile& gains, ExportFormat format, const ExportInfo& info);

// The provenance block of an exported file: what export adds, then the gains file's own
// provenance under `tuning:`. `format` names the export format.
io::JsonValue ExportProvenance(const io::GainsFile& gains, const ExportInfo& info,
                               std::string_view format);
// The same as YAML text (io::FormatYaml).
std::string ExportProvenanceYaml(const io::GainsFile& gains, const ExportInfo& info,
                                 std::string_view format);

// A YAML text as the lines of a C block comment (" *   <line>\n"; "*/" and "/*" are broken up).
std::string CComment(const std::string& yaml);

}  // namespace ninatune::tuners
