// The one YAML writer of ninatune's files (DESIGN.md section 9): the gains file, the plant
// file and its identification block, the stability and provenance blocks, the exports. Every
// one builds an io::JsonValue document from its field table (the same value type as the JSON
// writer, src/io/json_value.h) and FormatYaml turns it into text, so the spelling rules live
// here once:
//
//   io::JsonValue::Object fields = {{"type", "nina"},
//                                   {"sample_time", io::JsonValue(0.001).Comment("s")},
//                                   {"inverse_map", io::JsonValue(Object{...}).Flow()}};
//   io::FormatYaml(io::JsonValue(Object{{"controller", std::move(fields)}}));
//   // controller:
//   //   type: nina
//   //   sample_time: 0.001  # s
//   //   inverse_map: {k_s: 927, k_d: 1.54}
//
// Layout: the root is a block map; a map or list is written in block style (one entry a line,
// nested 2 spaces, list items `- ` nested under their key) unless marked Flow() or empty
// (`{}`, `[]`); inside a flow value everything is flow. A Comment() follows its value after
// two spaces (`key: value  # comment`), or the key of a block map or list (`key:  # comment`);
// a line break in a comment is written as a space.
// Scalars: null, true/false, integers as integers, a double as io::FormatDouble's shortest text
// that reads back bit for bit (`.inf`, `-.inf`, `.nan` for non-finite values), or
// io::FormatReal's when marked Real(); a string plain when it reads back as the same string
// in its place (block or flow), else quoted (io::QuoteYamlString), and always quoted when
// marked Quoted(); bytes that are not UTF-8 (in strings, keys and comments) are written as
// U+FFFD, as FormatJson writes them, so that the file is YAML. A CarriedYaml block is nested as written (io::IndentYaml).
// Thread safety: pure functions.
#pragma once

#include <string>
#include <string_view>

#include "src/io/json_value.h"

namespace ninatune::io {

// `text` as a single-quoted YAML scalar ('it''s'), or double-quoted with escapes when it holds a
// line break or another control character ("new\nline.csv"); reads back as the same bytes.
std::string QuoteYamlString(std::string_view text);

// The document as YAML text ending in a newline. `document` must be an object;
// core::InvariantError otherwise, or for a comment inside a flow value.
std::string FormatYaml(const JsonValue& document);

// Where a scalar stands: in a block, or inside a flow map or list (where , [ ] { } end it).
enum class YamlContext { kBlock, kFlow };

// True when `text` can be written as a plain scalar and read back as the same string in
// `context`.
bool IsPlainYamlScalar(std::string_view text, YamlContext context);

}  // namespace ninatune::io
