#include "tuners/outcome_codec.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace ninatune::tuners {
namespace {

template <typename T>
void Put(const T& value, std::vector<std::uint8_t>* bytes) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t at = bytes->size();
  bytes->resize(at + sizeof(T));
  std::memcpy(bytes->data() + at, &value, sizeof(T));
}

template <typename T>
T Get(const std::vector<std::uint8_t>& bytes, std::size_t* offset) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (bytes.size() < *offset || bytes.size() - *offset < sizeof(T)) {
    throw std::runtime_error("outcome transfer: truncated message");
  }
  T value;
  std::memcpy(&value, bytes.data() + *offset, sizeof(T));
  *offset += sizeof(T);
  return value;
}

void PutDoubles(const std::vector<double>& values, std::vector<std::uint8_t>* bytes) {
  Put<std::uint64_t>(values.size(), bytes);
  for (const double v : values) Put(v, bytes);
}

std::vector<double> GetDoubles(const std::vector<std::uint8_t>& bytes, std::size_t* offset) {
  const auto n = Get<std::uint64_t>(bytes, offset);
  if (n > (bytes.size() - *offset) / sizeof(double)) {
    throw std::runtime_error("outcome transfer: bad vector length");
  }
  std::vector<double> values(n);
  for (double& v : values) v = Get<double>(bytes, offset);
  return values;
}

}  // namespace

void EncodeOutcome(const ScenarioOutcome& o, std::vector<std::uint8_t>* bytes) {
  Put<std::int32_t>(static_cast<std::int32_t>(o.status), bytes);
  Put<std::uint8_t>(o.cancelled ? 1 : 0, bytes);
  Put(o.end_time, bytes);
  Put(o.cost, bytes);
  Put<std::uint64_t>(o.bounds.size(), bytes);
  for (const NonlinearityBounds& b : o.bounds) {
    Put(b.steady, bytes);
    Put(b.alternating, bytes);
  }
  PutDoubles(o.max_abs_xi_steady, bytes);
  PutDoubles(o.max_abs_error_deg, bytes);
  Put(o.wall_seconds, bytes);
  for (const SolverCounterField& field : kSolverCounterFields) {
    Put<std::int64_t>(o.counters.*field.member, bytes);
  }
}

ScenarioOutcome DecodeOutcome(const std::vector<std::uint8_t>& bytes, std::size_t* offset) {
  ScenarioOutcome o;
  const auto status = Get<std::int32_t>(bytes, offset);
  if (status < 0 || status > static_cast<std::int32_t>(simulation::SimulationStatus::kBudgetExceeded)) {
    throw std::runtime_error("outcome transfer: bad status");
  }
  o.status = static_cast<simulation::SimulationStatus>(status);
  o.cancelled = Get<std::uint8_t>(bytes, offset) != 0;
  o.end_time = Get<double>(bytes, offset);
  o.cost = Get<double>(bytes, offset);
  const auto n = Get<std::uint64_t>(bytes, offset);
  if (n > (bytes.size() - *offset) / (2 * sizeof(double))) {
    throw std::runtime_error("outcome transfer: bad bounds length");
  }
  o.bounds.resize(n);
  for (NonlinearityBounds& b : o.bounds) {
    b.steady = Get<double>(bytes, offset);
    b.alternating = Get<double>(bytes, offset);
  }
  o.max_abs_xi_steady = GetDoubles(bytes, offset);
  o.max_abs_error_deg = GetDoubles(bytes, offset);
  o.wall_seconds = Get<double>(bytes, offset);
  for (const SolverCounterField& field : kSolverCounterFields) {
    o.counters.*field.member = static_cast<long>(Get<std::int64_t>(bytes, offset));
  }
  return o;
}

void EncodeText(const std::string& text, std::vector<std::uint8_t>* bytes) {
  Put<std::uint64_t>(text.size(), bytes);
  bytes->insert(bytes->end(), text.begin(), text.end());
}

std::string DecodeText(const std::vector<std::uint8_t>& bytes, std::size_t* offset) {
  const auto n = Get<std::uint64_t>(bytes, offset);
  if (n > bytes.size() - *offset) throw std::runtime_error("outcome transfer: bad text length");
  std::string text(bytes.begin() + static_cast<std::ptrdiff_t>(*offset),
                   bytes.begin() + static_cast<std::ptrdiff_t>(*offset + n));
  *offset += n;
  return text;
}

}  // namespace ninatune::tuners
