// The content hash of ninatune's provenance and stage stamps: 64-bit FNV-1a over the bytes,
// as 16 lowercase hex digits. It identifies a file's contents (problem_hash, plant_hash,
// gains_hash, the inputs and outputs of a `run` stage); it is not a cryptographic hash.
// Thread safety: pure function.
#pragma once

#include <string>

namespace ninatune::core {

std::string HashText(const std::string& text);

}  // namespace ninatune::core
