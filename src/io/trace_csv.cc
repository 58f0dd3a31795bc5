#include "src/io/trace_csv.h"

#include <fmt/format.h>

#include <iterator>

#include "src/core/check.h"
#include "src/io/atomic_file.h"

namespace ninatune::io {
namespace {

using simulation::SubsystemTrace;
using simulation::Trace;

// One output column: its name and how to read row k.
struct Column {
  std::string name;
  const std::vector<double>* values = nullptr;
  const std::vector<unsigned char>* flags = nullptr;
};

// A column every trace has, or one that only some traces record (left out when empty).
enum class Presence { kRequired, kOptional };

void AddSeries(std::vector<Column>* columns, std::string name, const std::vector<double>& values,
               std::size_t rows, Presence presence) {
  if (values.empty() && presence == Presence::kOptional && rows > 0) return;
  NINATUNE_CHECK(values.size() == rows, fmt::format("trace column {} has {} values for {} times",
                                                    name, values.size(), rows));
  columns->push_back({std::move(name), &values, nullptr});
}

std::vector<Column> Columns(const Trace& trace) {
  const std::size_t rows = trace.time.size();
  std::vector<Column> columns;
  AddSeries(&columns, "t", trace.time, rows, Presence::kRequired);
  for (const SubsystemTrace& s : trace.subsystems) {
    const std::pair<const char*, const std::vector<double>*> series[] = {
        {"ref", &s.ref}, {"q", &s.q}, {"e", &s.e},        {"xi", &s.xi},
        {"tau", &s.tau}, {"F", &s.F}, {"F_hat", &s.F_hat}};
    for (const auto& [suffix, values] : series) {
      AddSeries(&columns, fmt::format("{}.{}", s.name, suffix), *values, rows, Presence::kRequired);
    }
  }
  for (const SubsystemTrace& s : trace.subsystems) {
    AddSeries(&columns, s.name + ".W_hat", s.W_hat, rows, Presence::kOptional);
    AddSeries(&columns, s.name + ".Fs_hat", s.Fs_hat, rows, Presence::kOptional);
    if (!s.saturated.empty() || rows == 0) {
      NINATUNE_CHECK(s.saturated.size() == rows,
                     fmt::format("trace column {}.saturated has {} values for {} times", s.name,
                                 s.saturated.size(), rows));
      columns.push_back({s.name + ".saturated", nullptr, &s.saturated});
    }
  }
  for (std::size_t j = 0; j < trace.elastic_torque.size(); ++j) {
    AddSeries(&columns, fmt::format("tau_e_{}", j + 1), trace.elastic_torque[j], rows, Presence::kOptional);
  }
  for (std::size_t j = 0; j < trace.disturbance.size(); ++j) {
    AddSeries(&columns, fmt::format("dist_{}", j + 1), trace.disturbance[j], rows, Presence::kOptional);
  }
  // The reference derivatives handed to the load-side law, so that a trace can be replayed
  // through an exported controller (tuners/c_controller_export.h).
  for (const SubsystemTrace& s : trace.subsystems) {
    if (s.motor_side || (s.ref_ddot.empty() && rows > 0)) continue;
    AddSeries(&columns, s.name + ".ref_dot", s.ref_dot, rows, Presence::kOptional);
    AddSeries(&columns, s.name + ".ref_ddot", s.ref_ddot, rows, Presence::kOptional);
  }
  return columns;
}

}  // namespace

std::vector<std::string> TraceColumnNames(const Trace& trace) {
  std::vector<std::string> names;
  for (const Column& c : Columns(trace)) names.push_back(c.name);
  return names;
}

std::string FormatTraceCsv(const Trace& trace) {
  const std::vector<Column> columns = Columns(trace);
  fmt::memory_buffer out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    fmt::format_to(std::back_inserter(out), "{}{}", c == 0 ? "" : ",", columns[c].name);
  }
  out.push_back('\n');
  for (std::size_t k = 0; k < trace.time.size(); ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) out.push_back(',');
      if (columns[c].values != nullptr) {
        fmt::format_to(std::back_inserter(out), "{}", (*columns[c].values)[k]);
      } else {
        out.push_back((*columns[c].flags)[k] != 0 ? '1' : '0');
      }
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

void WriteTraceCsv(const std::string& path, const Trace& trace) {
  WriteFileAtomically(path, FormatTraceCsv(trace));
}

NumericCsv ReadTraceCsv(const std::string& path) {
  return ReadNumericCsv(path, /*allow_non_finite=*/true);
}

}  // namespace ninatune::io
