#include "tuners/plant_sampling.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "src/core/input_error.h"
#include "src/io/yaml_reader.h"
#include "tuners/split_mix64.h"

namespace ninatune::tuners {
namespace {

constexpr int kMaxDrawsPerSample = 100;
// A pivot at or below this fraction of its diagonal entry is a direction without spread.
constexpr double kPivotTolerance = 1e-12;

// Lower Cholesky factor of a positive semidefinite matrix; zero pivots give zero columns.
std::vector<std::vector<double>> SemidefiniteCholesky(const std::vector<std::vector<double>>& a) {
  const std::size_t n = a.size();
  std::vector<std::vector<double>> l(n, std::vector<double>(n, 0.0));
  for (std::size_t j = 0; j < n; ++j) {
    double pivot = a[j][j];
    for (std::size_t k = 0; k < j; ++k) pivot -= l[j][k] * l[j][k];
    if (!(pivot > kPivotTolerance * a[j][j])) continue;  // column j stays zero
    l[j][j] = std::sqrt(pivot);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = a[i][j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  return l;
}

std::vector<double> NominalParameters(const models::FlexiblePlant& plant) {
  return std::visit(
      [](const auto& model) {
        const auto& p = model.parameters();
        std::vector<double> values(p.Size());
        p.ToArray(values.data());
        return values;
      },
      plant);
}

// The validity problems of `values` as parameters of `nominal`'s model (empty: physical);
// a rig's g_load below 0 is one unless `signed_gravity`.
std::vector<std::string> Problems(const models::FlexiblePlant& nominal,
                                  const std::vector<double>& values, bool signed_gravity) {
  if (std::holds_alternative<models::TwoLinkFlexibleArm<double>>(nominal)) {
    return models::ValidityProblems(models::TwoLinkParameters<double>::FromArray(values.data()));
  }
  const auto p = models::RigParameters<double>::FromArray(values.data());
  std::vector<std::string> problems = models::ValidityProblems(p);
  if (!signed_gravity && p.g_load < 0.0) {
    problems.push_back(fmt::format("g_load must be >= 0 (the plant file's gravity_sign is not "
                                   "`any`), found {}",
                                   p.g_load));
  }
  return problems;
}

// Whether the file's rig may have g_load < 0: its nominal value is, or identify fitted it with
// `gravity_sign: any` (the file's identification.gravity_sign).
bool SignedGravity(const io::PlantFile& file, const models::FlexiblePlant& nominal,
                   const std::string& plant_path) {
  const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&nominal);
  if (rig == nullptr) return false;
  if (rig->parameters().g_load < 0.0) return true;
  if (file.identification_yaml.empty()) return false;
  const io::YamlNode doc = io::YamlNode::Parse(file.identification_yaml, plant_path);
  const auto sign = doc.Find("gravity_sign");
  return sign && sign->AsString() == "any";
}

}  // namespace

std::uint64_t SampleStreamSeed(std::uint64_t seed, std::uint64_t index) {
  SplitMix64 by_seed{seed};
  SplitMix64 by_index{by_seed.Next() ^ (index * 0xD1B54A32D192ED03ULL)};
  return by_index.Next();
}

PlantSampler::PlantSampler(const io::PlantFile& file, const std::string& plant_path,
                           std::uint64_t seed)
    : nominal_(io::FlexiblePlantOrThrow(file, plant_path)),
      plant_path_(plant_path),
      seed_(seed),
      names_(io::PlantParameterNames(file.model)),
      mean_(NominalParameters(nominal_)),
      signed_gravity_(SignedGravity(file, nominal_, plant_path)) {
  if (file.covariance.empty()) {
    throw core::InputError(plant_path, 0, "plant.covariance",
                           "plants drawn from the covariance were requested, but the plant file "
                           "has no covariance (identify writes it with the fit)");
  }
  if (file.covariance.size() > mean_.size()) {
    throw core::InputError(plant_path, 0, "plant.covariance",
                           fmt::format("expected at most {} rows (one per parameter), found {}",
                                       mean_.size(), file.covariance.size()));
  }
  cholesky_ = SemidefiniteCholesky(file.covariance);
}

std::vector<double> PlantSampler::Parameters(int index) const {
  SplitMix64 rng{SampleStreamSeed(seed_, static_cast<std::uint64_t>(index))};
  const std::size_t n = cholesky_.size();
  std::vector<std::string> last_problems;
  std::vector<double> z(n);
  for (int draw = 0; draw < kMaxDrawsPerSample; ++draw) {
    for (double& v : z) v = rng.Normal();
    std::vector<double> values = mean_;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k <= i; ++k) values[i] += cholesky_[i][k] * z[k];
    }
    last_problems = Problems(nominal_, values, signed_gravity_);
    if (last_problems.empty()) return values;
  }
  throw core::InputError(
      plant_path_, 0, "plant.covariance",
      fmt::format("sample {} (seed {}): {} draws in a row gave unphysical parameters (last: {}); "
                  "the covariance is too wide for the model",
                  index, seed_, kMaxDrawsPerSample, last_problems.front()));
}

models::FlexiblePlant PlantSampler::Plant(int index) const {
  const std::vector<double> values = Parameters(index);
  if (const auto* arm = std::get_if<models::TwoLinkFlexibleArm<double>>(&nominal_)) {
    return models::TwoLinkFlexibleArm<double>(
        models::TwoLinkParameters<double>::FromArray(values.data()), arm->link_inertia());
  }
  const auto& rig = std::get<models::FlexibleJointRig<double>>(nominal_);
  return models::FlexibleJointRig<double>(models::RigParameters<double>::FromArray(values.data()),
                                          rig.constants());
}

std::vector<models::FlexiblePlant> SamplePlants(const io::PlantFile& file, int count,
                                                std::uint64_t seed,
                                                const std::string& plant_path) {
  const PlantSampler sampler(file, plant_path, seed);
  std::vector<models::FlexiblePlant> plants;
  plants.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) plants.push_back(sampler.Plant(i));
  return plants;
}

}  // namespace ninatune::tuners
