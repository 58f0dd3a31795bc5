// One request line of `ninatune evaluate --stdin` (the ask/tell boundary of the tuner,
// DESIGN.md section 7): a JSON object
//
//   {"gains": {"load_1.K": 4.89, "load_1+load_2.B": 455.7, ...}}
//
// naming each free variable of the problem (`ninatune tune --print-space`) with its value in
// the gain's own units (not log10). Numbers are read as JSON numbers (nlohmann-json, which
// rounds correctly, so the shortest round-trip decimal of a double reads back as that
// double). Keys other than "gains" are errors (a typo must not pass as a default), and so is
// a value that is not a finite number.
//
// Thread safety: a pure function.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ninatune::io {

// The (name, value) pairs in the order of the line. Throws core::InputError naming `source`
// and `line_number` (the stream and the line) and what is wrong; a name given twice is an
// error too.
std::vector<std::pair<std::string, double>> ParseGainsRequest(const std::string& line,
                                                              const std::string& source,
                                                              int line_number);

}  // namespace ninatune::io
