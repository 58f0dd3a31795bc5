// The plant file (DESIGN.md section 9): written by `identify`, read by `simulate`, `tune`,
// `verify`.
//
//   plant:
//     model: flexible_joint_rig      # or two_link_flexible_arm, rigid_axis
//     gear_ratio: 50                 # rig only, required (eta, > 0)
//     coulomb_velocity: 0.05         # rig and rigid_axis, optional (v_c of tanh(v / v_c), > 0)
//     link_inertia: point_mass       # two_link_flexible_arm only, optional: point_mass (the
//                                    # default) or uniform_rod (I_i = m_i l_i^2 / 12)
//     parameters: {J_load: 1.09, b_load: 0, ...}   # every parameter of the model, no defaults
//     uncertainty: {J_load: 0.004}   # optional, 1-sigma (>= 0), any subset of the parameters
//     covariance: [[...], ...]       # optional, n x n in parameter order, symmetric, diag >= 0
//     identification: {...}         # optional map, carried through verbatim (not interpreted)
//     rejected: ['validation_rejected: ...']  # only in identify's <out>.rejected.yaml
//
// `rejected` (written first, before `model`) marks a plant that `identify` rejected (a free-run
// fit below min_fit_percent, a residual RMS above max_residual_rms): its faults, one string
// each. It is kept for inspection (identify's <out>.rejected.yaml, run's
// identify/plant.rejected.yaml) and is no result, so reading it is refused, whatever the key's
// value (core::InputError at the key; every command that reads a plant file reads it here).
// A rejected plant is also refused by its identification block's count of validation_rejected
// faults (identification.numerical_outcomes.faults.validation_rejected > 0, which no result
// has), so that one written before the key existed is refused too; deleting the key and
// setting that count to 0 is the deliberate way to use the plant anyway.
//
// Parameter names and order are the models' Fields() tables (two_link_flexible_arm.h,
// flexible_joint_rig.h, rigid_axis.h); the same table drives reading and writing, so
// ParsePlantFile(FormatPlantFile(p)) == p bit for bit (for p.rejected empty). Every parameter
// must be given (a plant file is a measurement, so a silent default would be a lie); values
// must pass models::ValidityProblems (rigid axis: M > 0, F_v >= 0, F_c >= 0, offset any).
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include "src/models/plant.h"
#include "src/models/rigid_axis.h"

namespace ninatune::io {

using PlantModel = std::variant<models::TwoLinkFlexibleArm<double>,
                                models::FlexibleJointRig<double>, models::RigidAxis<double>>;

struct PlantFile {
  PlantModel model;
  std::map<std::string, double> uncertainty;    // 1-sigma, keyed by parameter name
  std::vector<std::vector<double>> covariance;  // empty, or n x n in parameter order
  std::string identification_yaml;              // the `identification` map as YAML; "" if absent
  std::vector<std::string> rejected;            // identify's faults; empty for a result
};

// "two_link_flexible_arm", "flexible_joint_rig" or "rigid_axis".
std::string PlantModelName(const PlantModel& model);
// The model's parameter names in packing order.
std::vector<std::string> PlantParameterNames(const PlantModel& model);

// Reads and validates a plant file. Throws core::InputError naming file, line and key (also
// for a rejected plant, at `plant.rejected`).
PlantFile LoadPlantFile(const std::string& path);
// Same, from text; `source_name` stands for the file name in messages.
PlantFile ParsePlantFile(const std::string& text, const std::string& source_name);

// The file's text. Numbers are written as the shortest decimal that reads back exactly.
std::string FormatPlantFile(const PlantFile& plant);
// FormatPlantFile, written atomically (io/atomic_file.h).
void WritePlantFile(const std::string& path, const PlantFile& plant);

// The simulatable plant; a rigid_axis (no joint flexibility, no NINA cascade) is an
// InputError naming `file` and the key `plant.model`.
class YamlNode;
// A `coulomb_velocity` value (a plant file's, a spec's identification.constants), refused at
// its line and key unless a number in the range of models::CoulombVelocityProblem (a NaN or
// a word too: the message gives the range).
double ReadCoulombVelocity(const YamlNode& node);

models::FlexiblePlant FlexiblePlantOrThrow(const PlantFile& plant, const std::string& file);

}  // namespace ninatune::io
