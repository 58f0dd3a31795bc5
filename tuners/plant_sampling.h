// Plants drawn from the identified covariance of a plant file (DESIGN.md section 7): the
// covariance samples of a tuning problem's scenario set (`covariance_samples`) and the Monte
// Carlo verification of `ninatune verify --samples`.
//
// With p_0 the nominal parameters and Sigma the file's covariance (both in the model's
// parameter order, src/io/plant_file.h), sample i is
//
//   p_i = p_0 + L z_i,   Sigma = L L^T (lower Cholesky factor),   z_i ~ N(0, I)
//
// z_i comes from a SplitMix64 seeded by SampleStreamSeed(seed, i) and nothing else, so sample
// i depends only on (plant file, seed, i): the first 10 of 100 samples ARE the 10 samples,
// and a distributed run may draw any sample on any rank. A draw whose parameters are not
// physical (models::ValidityProblems: J_load <= 0, b_load < 0, ...) is replaced by the next
// draw of the same stream; the sample distribution is therefore the Gaussian truncated to
// physical parameters, not the Gaussian itself. A rig's g_load below 0 is physical (a link
// above its pivot's horizontal at q = 0) only where the file says so: its nominal g_load is
// negative, or its `identification.gravity_sign` is `any` (identify with `gravity_sign: any`);
// otherwise the draws stay truncated at g_load >= 0, as the fit that made the file was.
//
// Pitfalls: fitted covariances are often only positive semidefinite (a parameter held fixed,
// two parameters that only act as a sum). A Cholesky pivot at or below 1e-12 times its
// diagonal entry is taken as exactly zero (that direction has no spread); a zero covariance
// therefore reproduces the nominal plant bit for bit. Box-Muller uses std::log and std::cos:
// the same bits on one platform, possibly the last bit different on another libm.
//
// Bad input is core::InputError naming the plant file and `plant.covariance`: no covariance
// in the file, or a covariance so wide that 100 draws in a row are not physical.
//
// Thread safety: a PlantSampler is immutable after construction; Parameters and Plant may be
// called concurrently.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/io/plant_file.h"
#include "src/models/plant.h"

namespace ninatune::tuners {

// The seed of sample `index`'s generator: two SplitMix64 finalisations of (seed, index), so
// neighbouring indices and neighbouring seeds give unrelated streams.
std::uint64_t SampleStreamSeed(std::uint64_t seed, std::uint64_t index);

class PlantSampler {
 public:
  // `plant_path` names the file in messages. Throws core::InputError when the file has no
  // covariance, or its model is not simulatable (rigid_axis).
  PlantSampler(const io::PlantFile& file, const std::string& plant_path, std::uint64_t seed);

  // The parameters of sample `index` (>= 0), in the model's parameter order.
  std::vector<double> Parameters(int index) const;
  // Sample `index` as a plant (the nominal's constants: gear ratio, link inertia model).
  models::FlexiblePlant Plant(int index) const;

  const models::FlexiblePlant& nominal() const { return nominal_; }
  // Parameter names in packing order (the plant file's keys).
  const std::vector<std::string>& parameter_names() const { return names_; }

 private:
  models::FlexiblePlant nominal_;
  std::string plant_path_;
  std::uint64_t seed_;
  std::vector<std::string> names_;
  std::vector<double> mean_;
  bool signed_gravity_ = false;  // a rig whose g_load may be drawn below 0 (see above)
  std::vector<std::vector<double>> cholesky_;  // lower triangle, n x n (n <= parameters)
};

// Samples 0 .. count - 1 of PlantSampler(file, plant_path, seed).
std::vector<models::FlexiblePlant> SamplePlants(const io::PlantFile& file, int count,
                                                std::uint64_t seed,
                                                const std::string& plant_path);

}  // namespace ninatune::tuners
